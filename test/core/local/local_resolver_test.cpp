// Local resolution against brute force over every joint action sequence, plus the behaviours the
// paper describes (Section IV and the Segway scenario of Section V).

#include "dtpp/core/local/local_resolver.hpp"

#include <gtest/gtest.h>

#include <random>

#include "dtpp/core/error.hpp"
#include "dtpp/core/grid_world.hpp"
#include "local_test_support.hpp"

namespace dtpp {
namespace {

using test::BruteForce;

constexpr double kTol = 1e-9;

// Checks the solver against brute force on one instance; returns the solver's result.
LocalResolutionResult expectMatchesBruteForce(const Momdp& m, const std::vector<LocalRobot>& robots,
                                              const Belief& b, LocalResolutionOptions opt) {
  opt.first_step_recourse = false;  // the paper's open-loop problem, which brute force solves
  const LocalResolver solver(m);
  const LocalResolutionResult r = solver.resolve(robots, b, opt);
  const BruteForce brute(m, robots, b, opt.lookahead, opt.collisions_under_all_envs);
  const BruteForce::Optimum best = brute.solve(opt.tie_tolerance);
  EXPECT_GT(best.feasible_plans, 0);
  EXPECT_EQ(r.status, LocalResolutionStatus::kOptimal);
  EXPECT_NEAR(r.value, best.value, 1e-9 * std::max(1.0, std::abs(best.value)));
  EXPECT_EQ(r.plan, best.plan);
  const test::PlanEvaluation ev = brute.evaluate(r.plan);
  EXPECT_TRUE(ev.feasible);
  EXPECT_NEAR(ev.value, r.value, 1e-9 * std::max(1.0, std::abs(r.value)));
  EXPECT_GE(r.value, r.idle_value);
  return r;
}

std::vector<LocalRobot> randomRobots(int n, const Momdp& m, int horizon, std::mt19937_64& rng) {
  std::vector<int> states(m.numStates());
  for (int s = 0; s < m.numStates(); ++s) states[s] = s;
  std::shuffle(states.begin(), states.end(), rng);
  std::uniform_int_distribution<int> id(0, 1000), togo(0, horizon + 2);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<LocalRobot> robots;
  std::vector<int> used_ids;
  for (int i = 0; i < n; ++i) {
    LocalRobot r;
    do r.id = id(rng);
    while (std::find(used_ids.begin(), used_ids.end(), r.id) != used_ids.end());
    used_ids.push_back(r.id);
    r.state = states[i];
    if (u(rng) < 0.8) {
      r.policy = test::randomPolicy(horizon + 2, m.numStates(), m.numEnvs(), 2, rng);
      r.steps_to_go = togo(rng);
      r.delta_reward = 20.0 * u(rng);
    }
    robots.push_back(r);
  }
  return robots;
}

TEST(LocalResolver, MatchesBruteForceOnRandomModels) {
  std::mt19937_64 rng(11);
  int cases = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const int ns = 5 + trial % 5, ne = 1 + trial % 3, na = 3 + trial % 2;
    const Momdp m = test::randomMomdp(ns, ne, na, rng);
    const int n = 2 + trial % 2;
    LocalResolutionOptions opt;
    opt.lookahead = n == 2 ? 1 + trial % 3 : 1 + trial % 2;
    opt.collisions_under_all_envs = trial % 4 == 3;
    const Belief b = test::randomBelief(ne, rng, true);
    const auto robots = randomRobots(n, m, opt.lookahead, rng);
    SCOPED_TRACE("trial " + std::to_string(trial));
    expectMatchesBruteForce(m, robots, b, opt);
    ++cases;
  }
  EXPECT_EQ(cases, 120);
}

GridWorld parseGrid(const std::vector<std::string>& rows) {
  // rows[0] is the top row; '#' obstacle, '?' uncertain, anything else free.
  const int h = static_cast<int>(rows.size()), w = static_cast<int>(rows[0].size());
  std::vector<CellKind> kinds(static_cast<size_t>(w) * h, CellKind::kFree);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const char c = rows[h - 1 - y][x];
      kinds[static_cast<size_t>(y) * w + x] = c == '#'   ? CellKind::kObstacle
                                              : c == '?' ? CellKind::kUncertain
                                                         : CellKind::kFree;
    }
  return GridWorld(w, h, kinds, std::vector<bool>(kinds.size(), false),
                   std::vector<double>(kinds.size(), 0.5));
}

TEST(LocalResolver, MatchesBruteForceOnGridModels) {
  const GridWorld world = parseGrid({"....", ".#?.", "....", "..?."});
  std::mt19937_64 rng(5);
  for (double failure : {0.0, 0.1}) {
    GridModelParams params;
    params.move_failure_probability = failure;
    const Momdp m = buildGridMomdp(world, params);
    for (int trial = 0; trial < 40; ++trial) {
      LocalResolutionOptions opt;
      const int n = 2 + trial % 2;
      opt.lookahead = n == 2 ? 1 + trial % 3 : 1 + trial % 2;
      const Belief b = test::randomBelief(m.numEnvs(), rng, trial % 2 == 0);
      const auto robots = randomRobots(n, m, opt.lookahead, rng);
      SCOPED_TRACE("failure " + std::to_string(failure) + " trial " + std::to_string(trial));
      expectMatchesBruteForce(m, robots, b, opt);
    }
  }
}

TEST(LocalResolver, FourRobotsMatchBruteForce) {
  const GridWorld world = parseGrid({"...", "...", "..."});
  GridModelParams params;
  const Momdp m = buildGridMomdp(world, params);
  std::mt19937_64 rng(17);
  for (int trial = 0; trial < 3; ++trial) {
    LocalResolutionOptions opt;
    opt.lookahead = 2;
    const auto robots = randomRobots(4, m, opt.lookahead, rng);
    SCOPED_TRACE("trial " + std::to_string(trial));
    expectMatchesBruteForce(m, robots, Belief::Ones(1), opt);
  }
}

// A 1 x 5 corridor; cells are states 0..4 from west to east.
struct Corridor {
  GridWorld world = parseGrid({"....."});
  Momdp model(double failure) const {
    GridModelParams p;
    p.move_failure_probability = failure;
    return buildGridMomdp(world, p);
  }
};

// A policy that reaches `goal` along a corridor: reach 1 if within h steps, else 0; value -d.
TaskPolicyPtr corridorPolicy(int goal_lo, int goal_hi, int ns, int horizon) {
  std::vector<bool> goal(ns, false);
  for (int s = goal_lo; s <= goal_hi; ++s) goal[s] = true;
  auto p = std::make_shared<test::TablePolicy>(horizon, ns, 1, goal);
  for (int h = 0; h <= horizon; ++h)
    for (int s = 0; s < ns; ++s) {
      const int d = s < goal_lo ? goal_lo - s : s > goal_hi ? s - goal_hi : 0;
      p->set(h, s, 0, d <= h ? 1.0 : 0.0, -std::min(d, h));
    }
  return p;
}

TEST(LocalResolver, NeverSwapsHeadOnUnderDeterministicModel) {
  // Robots at 1 and 2 want each other's cell. Without move failures the vertex check alone
  // would allow the exchange; the swap rule must forbid it.
  const Corridor c;
  const Momdp m = c.model(0.0);
  const LocalResolver solver(m);
  std::vector<LocalRobot> robots(2);
  robots[0] = {1, 1, corridorPolicy(2, 2, 5, 6), 1, 10.0};
  robots[1] = {2, 2, corridorPolicy(1, 1, 5, 6), 1, 10.0};
  LocalResolutionOptions opt;
  opt.lookahead = 1;
  const auto r = solver.resolve(robots, Belief::Ones(1), opt);
  EXPECT_FALSE(r.actions[0] == grid_action::kEast && r.actions[1] == grid_action::kWest);
  expectMatchesBruteForce(m, robots, Belief::Ones(1), opt);
}

TEST(LocalResolver, FollowsIntoVacatedCellOnlyWithoutFailures) {
  // Robot 1 at 1 and robot 2 at 2 both go east. Deterministic: both move at once (a train).
  // With failures robot 2 might stay, so robot 1 must wait one step.
  const Corridor c;
  for (double failure : {0.0, 0.1}) {
    const Momdp m = c.model(failure);
    const LocalResolver solver(m);
    std::vector<LocalRobot> robots(2);
    robots[0] = {1, 1, corridorPolicy(3, 3, 5, 6), 2, 10.0};
    robots[1] = {2, 2, corridorPolicy(4, 4, 5, 6), 2, 10.0};
    LocalResolutionOptions opt;
    opt.lookahead = 2;
    const auto r = solver.resolve(robots, Belief::Ones(1), opt);
    EXPECT_EQ(r.actions[1], grid_action::kEast);
    EXPECT_EQ(r.actions[0], failure == 0.0 ? grid_action::kEast : grid_action::kIdle);
    expectMatchesBruteForce(m, robots, Belief::Ones(1), opt);
  }
}

TEST(LocalResolver, RobotAtGoalMakesRoomDeterministic) {
  // Paper, Segway scenario: goal region {3, 4} at the end of the corridor, robot 1 already in
  // the region at 3, robot 2 at 2 must be in the region by its deadline. Robot 1 moves on to 4
  // so that robot 2 can enter: worth it since robot 2's dR = 8 exceeds the two moves.
  const Corridor c;
  const Momdp m = c.model(0.0);
  const LocalResolver solver(m);
  std::vector<LocalRobot> robots(2);
  robots[0] = {1, 3, corridorPolicy(3, 4, 5, 6), 2, 8.0};
  robots[1] = {2, 2, corridorPolicy(3, 4, 5, 6), 2, 8.0};
  LocalResolutionOptions opt;
  opt.lookahead = 2;
  const auto r = solver.resolve(robots, Belief::Ones(1), opt);
  EXPECT_EQ(r.actions[0], grid_action::kEast);
  EXPECT_EQ(r.actions[1], grid_action::kEast);
  EXPECT_NEAR(r.value, 8.0 + 8.0 - 2.0, 1e-12);
  EXPECT_NEAR(r.idle_value, 8.0, 1e-12);
  // Not worth it when the arrival adds less than the two moves cost.
  robots[1].delta_reward = 1.5;
  const auto idle = solver.resolve(robots, Belief::Ones(1), opt);
  EXPECT_EQ(idle.actions[0], grid_action::kIdle);
  EXPECT_EQ(idle.actions[1], grid_action::kIdle);
}

TEST(LocalResolver, UncommittedRobotsIdle) {
  const Corridor c;
  const Momdp m = c.model(0.0);
  const LocalResolver solver(m);
  std::vector<LocalRobot> robots(2);
  robots[0] = {7, 0, nullptr, 0, 0.0};
  robots[1] = {3, 4, nullptr, 0, 0.0};
  const auto r = solver.resolve(robots, Belief::Ones(1));
  EXPECT_EQ(r.actions, (std::vector<ActionId>{grid_action::kIdle, grid_action::kIdle}));
  EXPECT_DOUBLE_EQ(r.value, 0.0);
  EXPECT_DOUBLE_EQ(r.idle_value, 0.0);
}

TEST(LocalResolver, UncommittedRobotMovesOnlyToMakeRoom) {
  // Robot 1 (no task) stands on robot 2's goal cell 3 at the dead end: it moves on to 4 when
  // robot 2's arrival is worth more than the two moves, and stays otherwise.
  const Corridor c;
  const Momdp m = c.model(0.0);
  const LocalResolver solver(m);
  std::vector<LocalRobot> robots = {{1, 3, nullptr, 0, 0.0},
                                    {2, 2, corridorPolicy(3, 3, 5, 6), 2, 8.0}};
  LocalResolutionOptions opt;
  opt.lookahead = 2;
  const auto r = solver.resolve(robots, Belief::Ones(1), opt);
  EXPECT_EQ(r.actions, (std::vector<ActionId>{grid_action::kEast, grid_action::kEast}));
  EXPECT_NEAR(r.value, 8.0 - 2.0, 1e-12);
  robots[1].delta_reward = 1.0;
  const auto q = solver.resolve(robots, Belief::Ones(1), opt);
  EXPECT_EQ(q.actions, (std::vector<ActionId>{grid_action::kIdle, grid_action::kIdle}));
}

TEST(LocalResolver, TiesBrokenByRobotIdThenAction) {
  // Two uncommitted robots with free moves (cost 0) everywhere: every feasible plan ties, so
  // the lexicographically first one wins: the lowest-id robot first, lowest ActionId first.
  GridModelParams p;
  p.move_cost = 0.0;
  p.move_failure_probability = 0.0;
  const GridWorld world = parseGrid({"...", "..."});
  const Momdp m = buildGridMomdp(world, p);
  const LocalResolver solver(m);
  std::vector<LocalRobot> robots(2);
  robots[0] = {9, world.stateOf({0, 0}), nullptr, 0, 0.0};
  robots[1] = {4, world.stateOf({2, 0}), nullptr, 0, 0.0};
  LocalResolutionOptions opt;
  opt.lookahead = 1;
  const auto r = solver.resolve(robots, Belief::Ones(1), opt);
  // Robot 4 (input index 1) decides first and takes N; robot 9 then takes N as well.
  EXPECT_EQ(r.actions[1], grid_action::kNorth);
  EXPECT_EQ(r.actions[0], grid_action::kNorth);
  // Permuting the input does not change the decisions.
  std::swap(robots[0], robots[1]);
  const auto q = solver.resolve(robots, Belief::Ones(1), opt);
  EXPECT_EQ(q.actions[0], grid_action::kNorth);
  EXPECT_EQ(q.actions[1], grid_action::kNorth);
}

TEST(LocalResolver, DeterministicAcrossCallsAndInputOrder) {
  const GridWorld world = parseGrid({"....", "..?.", "...."});
  const Momdp m = buildGridMomdp(world, GridModelParams{});
  const LocalResolver solver(m);
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    auto robots = randomRobots(3, m, 3, rng);
    const Belief b = test::randomBelief(m.numEnvs(), rng, false);
    const auto r1 = solver.resolve(robots, b);
    const auto r2 = solver.resolve(robots, b);
    EXPECT_EQ(r1.plan, r2.plan);
    EXPECT_EQ(r1.value, r2.value);  // bit-identical
    std::reverse(robots.begin(), robots.end());
    const auto r3 = solver.resolve(robots, b);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(r3.actions[i], r1.actions[2 - i]);
  }
}

TEST(LocalResolver, BudgetFallbackIsFeasibleAndNotWorseThanIdle) {
  const GridWorld world = parseGrid({"....", "....", "...."});
  const Momdp m = buildGridMomdp(world, GridModelParams{});
  const LocalResolver solver(m);
  std::mt19937_64 rng(23);
  for (int trial = 0; trial < 30; ++trial) {
    LocalResolutionOptions opt;
    opt.lookahead = 2;
    opt.first_step_recourse = trial % 2 == 0;
    opt.node_budget = trial % 3 == 0 ? 0 : 5 + trial;
    const auto robots = randomRobots(3, m, opt.lookahead, rng);
    const auto r = solver.resolve(robots, Belief::Ones(1), opt);
    const BruteForce brute(m, robots, Belief::Ones(1), opt.lookahead, false);
    const auto ev = brute.evaluate(r.plan);
    EXPECT_TRUE(ev.feasible);
    if (!r.stats.used_recourse) {
      EXPECT_NEAR(ev.value, r.value, 1e-9);
      EXPECT_LE(r.value, brute.solve(kTol).value + 1e-9);
    }
    EXPECT_GE(r.value, r.idle_value);
    std::vector<std::vector<ActionId>> idle(2, std::vector<ActionId>(3, grid_action::kIdle));
    EXPECT_NEAR(brute.evaluate(idle).value, r.idle_value, 1e-9);
    if (opt.node_budget == 0) {
      EXPECT_EQ(r.status, LocalResolutionStatus::kBudgetExhausted);
    }
  }
}

TEST(LocalResolver, LargeComponentWorkIsBounded) {
  // Twelve robots on a 5 x 4 grid form one component; the exact search cannot finish within the
  // budget, the result is still collision-free and not worse than all-IDLE.
  const GridWorld world = parseGrid({".....", ".....", ".....", "....."});
  const Momdp m = buildGridMomdp(world, GridModelParams{});
  const LocalResolver solver(m);
  std::mt19937_64 rng(29);
  for (int trial = 0; trial < 5; ++trial) {
    LocalResolutionOptions opt;
    opt.lookahead = 3;
    opt.node_budget = 3000;
    const auto robots = randomRobots(12, m, opt.lookahead, rng);
    std::vector<StateId> states;
    for (const auto& r : robots) states.push_back(r.state);
    ASSERT_EQ(solver.partition(states).size(), 1u);
    const auto r = solver.resolve(robots, Belief::Ones(1), opt);
    EXPECT_LE(r.stats.search_steps, opt.node_budget + 1);
    const BruteForce brute(m, robots, Belief::Ones(1), opt.lookahead, false);
    EXPECT_TRUE(brute.evaluate(r.plan).feasible);
    EXPECT_GE(r.value, r.idle_value);
  }
}

TEST(LocalResolver, DeadlineInsideHorizonIsScoredAtTheDeadline) {
  // Goal at 4, robot at 3 with one step to go and T = 3: it must arrive in the first step (the
  // reward at the deadline), not later.
  const Corridor c;
  const Momdp m = c.model(0.0);
  const LocalResolver solver(m);
  std::vector<LocalRobot> robots = {{1, 3, corridorPolicy(4, 4, 5, 6), 1, 5.0},
                                    {2, 0, nullptr, 0, 0.0}};
  const auto r = solver.resolve(robots, Belief::Ones(1));
  EXPECT_EQ(r.actions[0], grid_action::kEast);
  EXPECT_NEAR(r.value, 5.0 - 1.0, 1e-12);
}

TEST(LocalResolver, RejectsBadInput) {
  const Corridor c;
  const Momdp m = c.model(0.1);
  const LocalResolver solver(m);
  const auto pol = corridorPolicy(4, 4, 5, 6);
  const Belief b = Belief::Ones(1);
  EXPECT_THROW(solver.resolve({}, b), std::invalid_argument);
  EXPECT_THROW(solver.resolve({{1, 0, nullptr, 0, 0}, {1, 2, nullptr, 0, 0}}, b),
               std::invalid_argument);  // duplicate id
  EXPECT_THROW(solver.resolve({{1, 0, nullptr, 0, 0}, {2, 0, nullptr, 0, 0}}, b),
               ProtocolViolation);  // same state: reported by peers (issue 13)
  EXPECT_THROW(solver.resolve({{1, 9, nullptr, 0, 0}}, b), std::invalid_argument);
  EXPECT_THROW(solver.resolve({{1, 0, pol, 7, 0}}, b), std::invalid_argument);
  EXPECT_THROW(solver.resolve({{1, 0, pol, 2, std::nan("")}}, b), std::invalid_argument);
  EXPECT_THROW(solver.resolve({{1, 0, nullptr, 0, 0}}, Belief::Ones(2) * 0.5),
               std::invalid_argument);
  LocalResolutionOptions opt;
  opt.lookahead = 0;
  EXPECT_THROW(solver.resolve({{1, 0, nullptr, 0, 0}}, b, opt), std::invalid_argument);
}

TEST(LocalResolver, RejectsModelWhoseIdleMoves) {
  Momdp m(2, 1, 2, 1, 1);
  for (int s = 0; s < 2; ++s) {
    m.setStateTransition(s, 0, 0, {{s, 1.0}});
    m.setStateTransition(s, 1, 0, {{1 - s, 1.0}});  // "IDLE" moves
    m.setEnvTransition(s, 0, 0, {{0, 1.0}});
    m.setObservation(s, 0, 0, {{0, 1.0}});
  }
  m.setCost([](StateId, ActionId, StateId, ObsId) { return 0.0; });
  m.finalize();
  EXPECT_THROW(LocalResolver{m}, ModelError);
}

}  // namespace
}  // namespace dtpp
