// First-step recourse (LocalResolutionOptions::first_step_recourse) against brute force, and the
// make-room manoeuvre of the paper's Segway scenario under a model with move failures.

#include <gtest/gtest.h>

#include <random>

#include "dtpp/core/grid_world.hpp"
#include "dtpp/core/local/local_resolver.hpp"
#include "local_test_support.hpp"

namespace dtpp {
namespace {

using test::BruteForce;

// V(a_0) for every first joint action, from scratch: step-0 reward plus, for every joint outcome
// o, the brute-force open-loop optimum of the remaining T - 1 steps from o.
struct RecourseTruth {
  std::vector<ActionId> chosen;  ///< In input order.
  double value = 0.0;
};

RecourseTruth bruteForceRecourse(const Momdp& m, const std::vector<LocalRobot>& robots,
                                 const Belief& b, int horizon, double tol) {
  const int n = static_cast<int>(robots.size()), na = m.numActions();
  std::vector<int> by_id(n);
  for (int i = 0; i < n; ++i) by_id[i] = i;
  std::sort(by_id.begin(), by_id.end(), [&](int l, int r) { return robots[l].id < robots[r].id; });
  double constant = 0.0;
  for (const LocalRobot& r : robots)
    if (r.policy && r.steps_to_go == 0) {
      const PolicyValue v = r.policy->evaluate(0, r.state, b);
      constant += v.value_cost + r.delta_reward * v.reach_probability;
    }
  // Successor distributions under the fixed belief.
  auto successors = [&](StateId s, ActionId a) {
    std::vector<double> p(m.numStates(), 0.0);
    for (EnvId e = 0; e < m.numEnvs(); ++e)
      for (const Outcome& o : m.stateTransition(s, a, e)) p[o.index] += b[e] * o.probability;
    return p;
  };
  std::vector<std::pair<std::vector<ActionId>, double>> candidates;
  long total = 1;
  for (int i = 0; i < n; ++i) total *= na;
  for (long code = 0; code < total; ++code) {
    std::vector<ActionId> a0(n);
    long c = code;
    for (int d = n - 1; d >= 0; --d) {
      a0[by_id[d]] = static_cast<ActionId>(c % na);
      c /= na;
    }
    // Step-0 feasibility: a one-step plan under the same collision rule.
    if (!BruteForce(m, robots, b, 1, false).evaluate({a0}).feasible) continue;
    double value = constant;
    std::vector<std::vector<double>> succ(n);
    for (int i = 0; i < n; ++i) {
      for (EnvId e = 0; e < m.numEnvs(); ++e)
        value -= b[e] * m.expectedCost(robots[i].state, a0[i], e);
      succ[i] = successors(robots[i].state, a0[i]);
    }
    // Every joint outcome.
    std::vector<StateId> o(n, 0);
    std::function<void(int, double)> visit = [&](int i, double p) {
      if (i == n) {
        if (p == 0.0) return;
        std::vector<LocalRobot> sub = robots;
        for (int j = 0; j < n; ++j) {
          sub[j].state = o[j];
          if (sub[j].policy && sub[j].steps_to_go == 0) sub[j].policy = nullptr;
          if (sub[j].policy) --sub[j].steps_to_go;
        }
        value += p * BruteForce(m, sub, b, horizon - 1, false).solve(tol).value;
        return;
      }
      for (StateId s = 0; s < m.numStates(); ++s)
        if (succ[i][s] > 0.0) {
          o[i] = s;
          visit(i + 1, p * succ[i][s]);
        }
    };
    visit(0, 1.0);
    candidates.emplace_back(a0, value);
  }
  double top = -1e300;
  for (const auto& c : candidates) top = std::max(top, c.second);
  RecourseTruth t;
  for (const auto& c : candidates)
    if (c.second >= top - tol * std::max(1.0, std::abs(top))) {
      t.chosen = c.first;
      t.value = c.second;
      break;
    }
  return t;
}

TEST(FirstStepRecourse, MatchesBruteForce) {
  std::mt19937_64 rng(31);
  int used = 0, improved = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const bool grid = trial % 3 == 0;
    GridModelParams params;
    const std::vector<CellKind> kinds(9, CellKind::kFree);
    const GridWorld world(3, 3, kinds, std::vector<bool>(9, false), std::vector<double>(9, 0.5));
    const Momdp m = grid ? buildGridMomdp(world, params)
                         : test::randomMomdp(5 + trial % 4, 1 + trial % 2, 3, rng);
    const int n = 2 + trial % 2;
    LocalResolutionOptions opt;
    opt.lookahead = n == 2 ? 2 + trial % 2 : 2;
    opt.first_step_recourse = true;
    const Belief b = test::randomBelief(m.numEnvs(), rng, false);
    std::vector<int> states(m.numStates());
    for (int s = 0; s < m.numStates(); ++s) states[s] = s;
    std::shuffle(states.begin(), states.end(), rng);
    std::vector<LocalRobot> robots;
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int i = 0; i < n; ++i) {
      LocalRobot r{10 - i, states[i], nullptr, 0, 0.0};
      if (u(rng) < 0.85) {
        r.policy = test::randomPolicy(opt.lookahead + 2, m.numStates(), m.numEnvs(), 2, rng);
        r.steps_to_go = static_cast<int>(u(rng) * (opt.lookahead + 2.99));
        r.delta_reward = 20.0 * u(rng);
      }
      robots.push_back(r);
    }
    SCOPED_TRACE("trial " + std::to_string(trial));
    const LocalResolver solver(m);
    const LocalResolutionResult res = solver.resolve(robots, b, opt);
    const RecourseTruth truth = bruteForceRecourse(m, robots, b, opt.lookahead, opt.tie_tolerance);
    const BruteForce open(m, robots, b, opt.lookahead, false);
    const auto open_best = open.solve(opt.tie_tolerance);
    EXPECT_EQ(res.status, LocalResolutionStatus::kOptimal);
    EXPECT_GE(truth.value, open_best.value - 1e-9);  // recourse never loses
    EXPECT_GE(res.value, res.idle_value);
    if (res.stats.used_recourse) {
      ++used;
      EXPECT_EQ(res.actions, truth.chosen);
      EXPECT_NEAR(res.value, truth.value, 1e-9 * std::max(1.0, std::abs(truth.value)));
    } else {
      // Only when recourse adds nothing: then the open-loop first action is as good.
      EXPECT_NEAR(truth.value, open_best.value, 1e-9 * std::max(1.0, std::abs(truth.value)));
      EXPECT_EQ(res.plan, open_best.plan);
    }
    if (truth.value > open_best.value + 1e-6) ++improved;
    // The first action is collision-free under every outcome.
    EXPECT_TRUE(BruteForce(m, robots, b, 1, false).evaluate({res.actions}).feasible);
  }
  EXPECT_GT(used, 30);
  EXPECT_GT(improved, 10);  // the cases exercise real recourse
}

// Corridor 0..4 with the goal region {3, 4} at its dead end, move failures 0.1. Robot 1 is in the
// region at 3, robot 2 at 2 must be in the region within 2 steps (dR = 8 each).
struct MakeRoom {
  GridWorld world{5, 1, std::vector<CellKind>(5, CellKind::kFree), std::vector<bool>(5, false),
                  std::vector<double>(5, 0.5)};
  Momdp model = buildGridMomdp(world, GridModelParams{});
  TaskPolicyPtr policy() const {
    std::vector<bool> goal = {false, false, false, true, true};
    auto p = std::make_shared<test::TablePolicy>(6, 5, 1, goal);
    for (int h = 0; h <= 6; ++h)
      for (int s = 0; s < 3; ++s)
        p->set(h, s, 0, 3 - s <= h ? 1.0 - std::pow(0.1, h - (3 - s) + 1) : 0.0,
               -std::min(3 - s, h));
    return p;
  }
};

TEST(FirstStepRecourse, RobotAtGoalMakesRoomUnderMoveFailures) {
  const MakeRoom c;
  const LocalResolver solver(c.model);
  std::vector<LocalRobot> robots = {{1, 3, c.policy(), 2, 8.0}, {2, 2, c.policy(), 2, 8.0}};
  LocalResolutionOptions opt;
  opt.lookahead = 2;
  opt.first_step_recourse = false;
  // Open loop (the paper's problem): robot 2 can never be sure that 3 is free, so nobody moves.
  const auto open = solver.resolve(robots, Belief::Ones(1), opt);
  EXPECT_EQ(open.actions, (std::vector<ActionId>{grid_action::kIdle, grid_action::kIdle}));
  EXPECT_NEAR(open.value, 8.0, 1e-12);
  // With recourse robot 1 moves on; robot 2 enters once 3 is free:
  // V = -1 + 0.9 (8 + 8 * 0.9 - 1) + 0.1 * 8 = 12.58.
  opt.first_step_recourse = true;
  const auto rec = solver.resolve(robots, Belief::Ones(1), opt);
  EXPECT_TRUE(rec.stats.used_recourse);
  EXPECT_EQ(rec.actions, (std::vector<ActionId>{grid_action::kEast, grid_action::kIdle}));
  EXPECT_NEAR(rec.value, 12.58, 1e-9);
  EXPECT_EQ(rec.plan[1][1], grid_action::kEast);  // the re-plan after robot 1 has moved
}

TEST(FirstStepRecourse, MakeRoomInClosedLoop) {
  // Receding horizon with deterministic execution (the paper's execution model): robot 2 ends
  // in the region with recourse, and never without it.
  const MakeRoom c;
  const LocalResolver solver(c.model);
  for (bool recourse : {false, true}) {
    std::vector<LocalRobot> robots = {{1, 3, c.policy(), 3, 8.0}, {2, 2, c.policy(), 3, 8.0}};
    LocalResolutionOptions opt;
    opt.lookahead = 2;
    opt.first_step_recourse = recourse;
    for (int t = 0; t < 3; ++t) {
      const auto r = solver.resolve(robots, Belief::Ones(1), opt);
      for (int i = 0; i < 2; ++i) {
        const Distribution& d = c.model.stateTransition(robots[i].state, r.actions[i], 0);
        robots[i].state = d[0].index;  // the successful outcome comes first
        --robots[i].steps_to_go;
      }
      ASSERT_NE(robots[0].state, robots[1].state);
    }
    EXPECT_EQ(robots[0].state, recourse ? 4 : 3);
    EXPECT_EQ(robots[1].state, recourse ? 3 : 2);
  }
}

}  // namespace
}  // namespace dtpp
