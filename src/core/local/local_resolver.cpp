#include "dtpp/core/local/local_resolver.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <stdexcept>
#include <string>

#include "dtpp/core/error.hpp"
#include "first_step_recourse.hpp"
#include "local_space.hpp"
#include "open_loop.hpp"
#include "robot_tree.hpp"

namespace dtpp {
namespace {

constexpr int kMaxLookahead = 6;

void fail(const std::string& what) {
  throw std::invalid_argument("LocalResolver::resolve: " + what);
}

void validate(const Momdp& m, const std::vector<LocalRobot>& robots, const Belief& b,
              const LocalResolutionOptions& o) {
  if (o.lookahead < 1 || o.lookahead > kMaxLookahead)
    fail("lookahead " + std::to_string(o.lookahead) + " outside [1, " +
         std::to_string(kMaxLookahead) + "]");
  if (o.node_budget < 0) fail("negative node_budget " + std::to_string(o.node_budget));
  if (!(o.tie_tolerance >= 0.0) || !std::isfinite(o.tie_tolerance))
    fail("tie_tolerance " + std::to_string(o.tie_tolerance) + " is not a finite value >= 0");
  if (o.fallback_passes < 0) fail("negative fallback_passes");
  if (b.size() != m.numEnvs())
    fail("belief size " + std::to_string(b.size()) + " != |E| " + std::to_string(m.numEnvs()));
  double sum = 0.0;
  for (EnvId e = 0; e < m.numEnvs(); ++e) {
    if (!(b[e] >= 0.0) || !std::isfinite(b[e]))
      fail("belief entry " + std::to_string(e) + " = " + std::to_string(b[e]));
    sum += b[e];
  }
  if (std::abs(sum - 1.0) > 1e-6) fail("belief sums to " + std::to_string(sum));
  if (robots.empty()) fail("empty component");
  for (size_t i = 0; i < robots.size(); ++i) {
    const LocalRobot& r = robots[i];
    const std::string who = "robot " + std::to_string(r.id);
    if (r.state < 0 || r.state >= m.numStates())
      fail(who + ": state " + std::to_string(r.state) + " out of range");
    if (r.policy) {
      if (r.steps_to_go < 0 || r.steps_to_go > r.policy->horizon())
        fail(who + ": steps_to_go " + std::to_string(r.steps_to_go) + " outside [0, " +
             std::to_string(r.policy->horizon()) + "]");
      if (!std::isfinite(r.delta_reward))
        fail(who + ": delta_reward " + std::to_string(r.delta_reward) + " is not finite");
    }
    for (size_t j = 0; j < i; ++j) {
      if (robots[j].id == r.id) fail("duplicate robot id " + std::to_string(r.id));
      if (robots[j].state == r.state)  // states are reported by peers (issue 13)
        throw ProtocolViolation("LocalResolver::resolve: robots " + std::to_string(robots[j].id) +
                                " and " + std::to_string(r.id) + " share state " +
                                std::to_string(r.state));
    }
  }
}

// Tie-breaking order: the robots' indices sorted by id.
std::vector<int> idOrder(const std::vector<LocalRobot>& robots) {
  std::vector<int> sorted(robots.size());
  std::iota(sorted.begin(), sorted.end(), 0);
  std::sort(sorted.begin(), sorted.end(),
            [&](int l, int r) { return robots[l].id < robots[r].id; });
  return sorted;
}

// The plan (step-major, in id order) back in the caller's robot order.
void setPlan(const std::vector<ActionId>& plan, const std::vector<int>& sorted, int horizon,
             LocalResolutionResult& result) {
  const int n = static_cast<int>(sorted.size());
  result.plan.assign(horizon, std::vector<ActionId>(n));
  for (int k = 0; k < horizon; ++k)
    for (int r = 0; r < n; ++r) result.plan[k][sorted[r]] = plan[static_cast<size_t>(k) * n + r];
  result.actions = result.plan[0];
}

// What the first-step recourse pass needs from resolve().
struct RecourseContext {
  const detail::LocalSpace& space;
  const std::vector<int>& terminal_depth;
  const std::vector<std::function<double(int)>>& terminal;
  int horizon;
  ActionId idle;
  double constant;
};

// Replaces the open-loop plan by the first-step recourse plan when that is at least as good
// (up to the tie tolerance) and never below all-IDLE.
void applyRecourse(const RecourseContext& c, const LocalResolutionOptions& options,
                   const std::vector<detail::RobotTree>& trees,
                   const std::vector<const detail::RobotTree*>& tree_ptrs,
                   const detail::OpenLoopSolution& open, long& steps, std::vector<ActionId>& plan,
                   double& value, LocalResolutionResult& result) {
  const int n = static_cast<int>(trees.size());
  // Recourse only changes anything when some first action has more than one outcome.
  bool branching = false;
  for (const auto& t : trees)
    for (ActionId a = 0; a < t.num_actions; ++a)
      branching = branching || t.dist_begin[t.child[a] + 1] - t.dist_begin[t.child[a]] > 1;
  if (!branching) return;
  {
    // Sub-trees rooted at step-0 successors, one step shorter (std::map keeps references).
    std::map<std::pair<int, int>, detail::RobotTree> subtrees;
    auto subtree = [&](int r, int x) -> const detail::RobotTree& {
      auto it = subtrees.find({r, x});
      if (it == subtrees.end()) {
        const int depth = c.terminal_depth[r] >= 1 ? c.terminal_depth[r] - 1 : -1;
        it =
            subtrees
                .emplace(std::make_pair(r, x), detail::buildRobotTree(c.space, x, c.horizon - 1,
                                                                      depth, c.terminal[r], c.idle))
                .first;
        result.stats.robot_tree_nodes += it->second.numNodes();
      }
      return it->second;
    };
    detail::RecourseSettings rs;
    rs.tie_tolerance = options.tie_tolerance;
    rs.fallback_passes = options.fallback_passes;
    rs.constant = c.constant;
    const detail::RecourseSolution rec = detail::solveFirstStepRecourse(
        tree_ptrs, c.horizon, subtree, open.value, rs, steps, options.node_budget);
    result.stats.recourse_outcomes = rec.outcomes;
    // Accepted when it is as good as the open-loop optimum up to the tie tolerance and never
    // below all-IDLE (exactly), so that the guarantees of the open-loop result carry over.
    const double tol = options.tie_tolerance * std::max(1.0, std::abs(open.value + c.constant));
    if (rec.valid && rec.value >= open.value - tol && rec.value >= open.idle_value) {
      for (int r = 0; r < n; ++r) {
        plan[r] = rec.first[r];
        for (int k = 1; k < c.horizon; ++k)
          plan[static_cast<size_t>(k) * n + r] =
              rec.continuation.empty() ? c.idle
                                       : rec.continuation[static_cast<size_t>(k - 1) * n + r];
      }
      value = rec.value;
      result.stats.used_recourse = true;
      result.stats.used_fallback_plan = false;
    }
    if (!rec.complete) result.status = LocalResolutionStatus::kBudgetExhausted;
  }
}

}  // namespace

LocalResolver::LocalResolver(const Momdp& m) : model_(m), adjacency_(m) {
  const ActionId idle = m.idleAction();
  for (StateId s = 0; s < m.numStates(); ++s)
    for (EnvId e = 0; e < m.numEnvs(); ++e)
      for (const Outcome& o : m.stateTransition(s, idle, e))
        if (o.probability > 0.0 && o.index != s)
          throw ModelError("LocalResolver: IDLE moves state " + std::to_string(s) + " to " +
                           std::to_string(o.index) + " under environment " + std::to_string(e));
}

LocalResolutionResult LocalResolver::resolve(const std::vector<LocalRobot>& robots,
                                             const Belief& belief,
                                             const LocalResolutionOptions& options) const {
  validate(model_, robots, belief, options);
  const int n = static_cast<int>(robots.size());
  const int horizon = options.lookahead;

  const std::vector<int> sorted = idOrder(robots);
  std::vector<StateId> starts;
  for (int i : sorted) starts.push_back(robots[i].state);

  const detail::LocalSpace space =
      detail::buildLocalSpace(model_, starts, belief, horizon, options.collisions_under_all_envs);

  // Terminal rewards V_J + dR V_G per robot and local state, evaluated once.
  std::vector<int> terminal_depth(n, -1), terminal_steps(n, 0);
  std::vector<std::vector<double>> cache(
      n, std::vector<double>(space.size(), std::numeric_limits<double>::quiet_NaN()));
  std::vector<std::function<double(int)>> terminal(n);
  for (int r = 0; r < n; ++r) {
    const LocalRobot& robot = robots[sorted[r]];
    if (robot.policy) {
      terminal_depth[r] = std::min(horizon, robot.steps_to_go);
      terminal_steps[r] = robot.steps_to_go - terminal_depth[r];
    }
    terminal[r] = [&, r](int x) {
      double& c = cache[r][x];
      if (std::isnan(c)) {
        const LocalRobot& rb = robots[sorted[r]];
        const PolicyValue v = rb.policy->evaluate(terminal_steps[r], space.global[x], belief);
        c = v.value_cost + rb.delta_reward * v.reach_probability;
      }
      return c;
    };
  }

  std::vector<detail::RobotTree> trees;
  trees.reserve(n);
  for (int r = 0; r < n; ++r)
    trees.push_back(detail::buildRobotTree(space, r, horizon, terminal_depth[r], terminal[r],
                                           model_.idleAction()));
  std::vector<const detail::RobotTree*> tree_ptrs;
  LocalResolutionResult result;
  double constant = 0.0;
  for (const auto& t : trees) {
    tree_ptrs.push_back(&t);
    constant += t.root_terminal;
    result.stats.robot_tree_nodes += t.numNodes();
  }

  detail::OpenLoopSettings settings;
  settings.tie_tolerance = options.tie_tolerance;
  settings.fallback_passes = options.fallback_passes;
  settings.constant = constant;
  long steps = 0;
  const detail::OpenLoopSolution open =
      detail::solveOpenLoop(tree_ptrs, horizon, settings, steps, options.node_budget);

  result.status = !open.optimal  ? LocalResolutionStatus::kBudgetExhausted
                  : open.ordered ? LocalResolutionStatus::kOptimal
                                 : LocalResolutionStatus::kOptimalUnordered;
  result.stats.open_loop_optimal = open.optimal;
  result.stats.used_fallback_plan = open.from_fallback;
  result.stats.fallback_steps = open.fallback_steps;
  result.stats.joint_nodes = open.joint_nodes;
  std::vector<ActionId> plan = open.plan;
  double value = open.value;

  if (options.first_step_recourse && horizon >= 2 && open.optimal) {
    const RecourseContext ctx{space,   terminal_depth,      terminal,
                              horizon, model_.idleAction(), constant};
    applyRecourse(ctx, options, trees, tree_ptrs, open, steps, plan, value, result);
  }
  result.stats.search_steps = steps;

  result.value = value + constant;
  result.idle_value = open.idle_value + constant;
  setPlan(plan, sorted, horizon, result);
  return result;
}

}  // namespace dtpp
