// Exact backward DP for the quantitative problem on an MDP (paper eq. for pi*, Appendix A
// recursion with |E| = 1): V_G(h, s) = 1 in G, else max_a E[V_G(h-1, s')]; V_J maximized among
// the V_G-maximizing actions.

#include <stdexcept>

#include "dtpp/core/error.hpp"
#include "dtpp/core/synthesis.hpp"

namespace dtpp {
namespace {

class MdpPolicy : public TaskPolicy {
 public:
  MdpPolicy(int horizon, int num_states, std::vector<bool> goal)
      : horizon_(horizon), num_states_(num_states), goal_(std::move(goal)) {
    const size_t n = static_cast<size_t>(horizon + 1) * num_states;
    reach_.assign(n, 0.0);
    value_.assign(n, 0.0);
    action_.assign(n, 0);
  }
  int horizon() const override { return horizon_; }
  bool isGoal(StateId s) const override { return goal_[s]; }
  PolicyValue evaluate(int steps_to_go, StateId s, const Belief&) const override {
    if (steps_to_go < 0 || steps_to_go > horizon_ || s < 0 || s >= num_states_)
      throw std::out_of_range("MdpPolicy::evaluate: steps_to_go or state out of range");
    const size_t i = at(steps_to_go, s);
    return {reach_[i], value_[i], action_[i]};
  }
  size_t at(int h, StateId s) const { return static_cast<size_t>(h) * num_states_ + s; }

  int horizon_, num_states_;
  std::vector<bool> goal_;
  std::vector<double> reach_, value_;
  std::vector<ActionId> action_;
};

// Flattened transitions for the inner loop: row (s, a) -> [begin, end) of (next, prob).
struct Csr {
  std::vector<int> begin;
  std::vector<int> next;
  std::vector<double> prob;
  std::vector<double> cost;
};

Csr flatten(const Momdp& m, const SynthesisOptions& options) {
  Csr c;
  const int na = m.numActions();
  c.begin.reserve(static_cast<size_t>(m.numStates()) * na + 1);
  for (StateId s = 0; s < m.numStates(); ++s)
    for (ActionId a = 0; a < na; ++a) {
      c.begin.push_back(static_cast<int>(c.next.size()));
      for (const Outcome& o : m.stateTransition(s, a, 0)) {
        c.next.push_back(o.index);
        c.prob.push_back(o.probability);
      }
      c.cost.push_back(stepCost(m, s, a, 0, options));
    }
  c.begin.push_back(static_cast<int>(c.next.size()));
  return c;
}

}  // namespace

TaskPolicyPtr synthesizeMdpPolicy(const Momdp& m, const std::vector<StateId>& goal, int horizon,
                                  const SynthesisOptions& options) {
  return synthesizeMdpPolicy(m, GoalSet::ofStates(m, goal), horizon, options);
}

TaskPolicyPtr synthesizeMdpPolicy(const Momdp& m, const GoalSet& goal, int horizon,
                                  const SynthesisOptions& options) {
  if (!m.isMdp()) throw ModelError("synthesizeMdpPolicy: model has |E| > 1");
  if (horizon < 0) throw ModelError("synthesizeMdpPolicy: negative horizon");
  if (goal.numStates() != m.numStates() || goal.numEnvs() != 1)
    throw ModelError("synthesizeMdpPolicy: goal set does not match the model");
  if (options.time_cost < 0.0) throw ModelError("synthesizeMdpPolicy: negative time cost");
  auto policy = std::make_shared<MdpPolicy>(horizon, m.numStates(), goal.alwaysMask());
  const Csr csr = flatten(m, options);
  // Under the time objective a state that cannot reach G still pays every step.
  const double missed_step =
      options.secondary == SecondaryObjective::kTime ? options.time_cost : 0.0;
  const std::vector<int> dist = goalDistance(m, policy->goal_);
  const int ns = m.numStates(), na = m.numActions();
  const ActionId idle = m.idleAction();
  std::vector<double> q_reach(na), q_value(na);
  for (StateId s = 0; s < ns; ++s) {
    policy->reach_[policy->at(0, s)] = policy->goal_[s] ? 1.0 : 0.0;
    policy->action_[policy->at(0, s)] = idle;
  }
  std::vector<char> is_goal(ns);
  for (StateId s = 0; s < ns; ++s) is_goal[s] = policy->goal_[s];
  const double tol = options.reach_tolerance;
  for (int h = 1; h <= horizon; ++h) {
    const double* prev_reach = &policy->reach_[policy->at(h - 1, 0)];
    const double* prev_value = &policy->value_[policy->at(h - 1, 0)];
    double* reach = &policy->reach_[policy->at(h, 0)];
    double* value = &policy->value_[policy->at(h, 0)];
    ActionId* action = &policy->action_[policy->at(h, 0)];
    for (StateId s = 0; s < ns; ++s) {
      action[s] = idle;
      if (is_goal[s]) {
        reach[s] = 1.0;
        continue;
      }
      if (dist[s] > h) {  // G out of reach in h steps: (0, -h c, IDLE), as a backup gives
        value[s] = -h * missed_step;
        continue;
      }
      double best_reach = -1.0;
      for (ActionId a = 0; a < na; ++a) {
        const int row = s * na + a;
        double r = 0.0, v = -csr.cost[row];
        for (int k = csr.begin[row]; k < csr.begin[row + 1]; ++k) {
          r += csr.prob[k] * prev_reach[csr.next[k]];
          v += csr.prob[k] * prev_value[csr.next[k]];
        }
        q_reach[a] = r;
        q_value[a] = v;
        if (r > best_reach) best_reach = r;
      }
      // Lexicographic: V_G within tol of the best, then the largest V_J, then the lowest action.
      int best = -1;
      for (ActionId a = 0; a < na; ++a)
        if (q_reach[a] >= best_reach - tol && (best < 0 || q_value[a] > q_value[best])) best = a;
      reach[s] = q_reach[best];
      value[s] = q_value[best];
      action[s] = best;
    }
  }
  return policy;
}

}  // namespace dtpp
