// Tasks whose goal is uncertain (goal sets of (state, environment) pairs) and the time secondary
// objective, against independent truth: the exact belief-tree solver, a closed form and Monte
// Carlo rollouts.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "dtpp/core/synthesis.hpp"
#include "dtpp/core/task_synthesis.hpp"
#include "exact_belief_tree.hpp"
#include "model_fixtures.hpp"

namespace dtpp {
namespace {

using test::asVector;

// A grid world with uncertain cells (rows) and goal candidates, its model and one task over them.
struct GoalInstance {
  GridWorld world;
  GridModelParams params;
  Momdp model;
  TaskSpec task;
  GoalSet goal;
  Belief prior;
  GoalInstance(const std::vector<std::string>& rows, std::vector<GoalCandidate> candidates,
               std::vector<Cell> certain, int horizon, GridModelParams p)
      : world(makeWorld(rows, std::move(candidates))),
        params(p),
        model(buildGridMomdp(world, params)),
        task(makeTask(world, std::move(certain), horizon)),
        goal(taskGoalSet(model, world, task)),
        prior(priorBelief(world)) {}
  static GridWorld makeWorld(const std::vector<std::string>& rows, std::vector<GoalCandidate> c) {
    GridWorld w = test::gridFromRows(rows, 0.4);
    w.setGoalCandidates(std::move(c));
    return w;
  }
  static TaskSpec makeTask(const GridWorld& w, std::vector<Cell> certain, int horizon) {
    TaskSpec t;
    t.goal = std::move(certain);
    for (int j = 0; j < w.numGoalCandidates(); ++j) t.goal_candidates.push_back(j);
    t.tf = horizon;
    t.reward = {0, 1};
    return t;
  }
  std::vector<std::vector<bool>> goalTable() const {
    std::vector<std::vector<bool>> g(model.numStates(), std::vector<bool>(model.numEnvs()));
    for (StateId s = 0; s < model.numStates(); ++s)
      for (EnvId e = 0; e < model.numEnvs(); ++e) g[s][e] = goal.contains(s, e);
    return g;
  }
};

GridModelParams noisyGoals() {
  GridModelParams p;
  p.goal_accuracy_by_distance = {1.0, 0.9, 0.75};
  p.goal_accuracy_beyond = 0.5;
  return p;
}

// One uncertain cell on the short way to the far candidate, two candidates: 8 environments.
GoalInstance oneCellTwoCandidates(int horizon = 6) {
  return GoalInstance({".....", ".#u#.", "....."}, {{{0, 2}, 0.5, false}, {{4, 2}, 0.6, true}}, {},
                      horizon, noisyGoals());
}

void expectExact(const GoalInstance& in, SecondaryObjective secondary, PbviAlgorithm algorithm) {
  SynthesisOptions opt;
  opt.max_belief_points = 4096;
  opt.secondary = secondary;
  opt.algorithm = algorithm;
  const bool timed = secondary == SecondaryObjective::kTime;
  test::ExactBeliefTree exact(in.model, in.goalTable(), opt.reach_tolerance,
                              timed ? opt.time_cost : -1.0);
  const int h = in.task.horizon();
  // Three starts: a corner, the middle and next to a candidate (all starts take minutes).
  for (StateId s : {StateId{0}, in.model.numStates() / 2, in.model.numStates() - 2}) {
    const auto policy = synthesizeMomdpPolicy(in.model, in.goal, h, in.prior, {s}, opt);
    const PolicyValue v = policy->evaluate(h, s, in.prior);
    const auto [g, j] = exact.value(h, s, asVector(in.prior));
    EXPECT_NEAR(v.reach_probability, g, 1e-9) << "state " << s;
    EXPECT_NEAR(v.value_cost, j, 1e-8) << "state " << s;
  }
}

TEST(UncertainGoal, FactoredPbviIsExactOnSmallInstances) {
  expectExact(oneCellTwoCandidates(), SecondaryObjective::kMoves, PbviAlgorithm::kFactored);
}
TEST(UncertainGoal, ReferencePbviIsExactOnSmallInstances) {
  expectExact(oneCellTwoCandidates(), SecondaryObjective::kMoves, PbviAlgorithm::kReference);
}
TEST(UncertainGoal, MixedCertainAndUncertainGoalsAreExact) {
  const GoalInstance in({"....", ".u#.", "...."}, {{{0, 2}, 0.3, true}}, {{3, 0}}, 5, noisyGoals());
  expectExact(in, SecondaryObjective::kMoves, PbviAlgorithm::kFactored);
  expectExact(in, SecondaryObjective::kTime, PbviAlgorithm::kFactored);
}
TEST(UncertainGoal, TimeObjectiveIsExactOnSmallInstances) {
  expectExact(oneCellTwoCandidates(), SecondaryObjective::kTime, PbviAlgorithm::kFactored);
  expectExact(oneCellTwoCandidates(), SecondaryObjective::kTime, PbviAlgorithm::kReference);
}

TEST(UncertainGoal, CandidateIsAGoalOnlyInItsEnvironments) {
  const GoalInstance in = oneCellTwoCandidates();
  const StateId a = in.world.stateOf({0, 2});
  const auto policy = synthesizeMomdpPolicy(in.model, in.goal, 4, in.prior, {});
  EXPECT_FALSE(policy->isGoal(a));
  const int bit = in.world.goalBit(0);
  for (EnvId e = 0; e < in.model.numEnvs(); ++e)
    EXPECT_EQ(policy->isGoalIn(a, e), envBlocked(e, bit)) << e;
  // Standing on it with no steps left: the prior that it is real.
  EXPECT_NEAR(policy->evaluate(0, a, in.prior).reach_probability, 0.5, 1e-12);
}

// Closed form: a 3-cell corridor, the robot in the middle, a candidate at each end (prior 1/2
// each, independent), observed with accuracy 0.9 from one cell away, moves never fail. Every policy
// with time to visit both ends reaches with 1 - 1/4. Under `time` waiting costs, so the robot
// goes at once (west, the lower action of the tie): it arrives at step 1 (1/2), at step 3 (1/4),
// or never and pays all 6 steps (1/4): V_J = -(1/2 + 3/4 + 6/4) = -2.75. Under `moves` waiting is
// free and sharpens the belief, so it waits, and expects fewer moves than going at once (2).
TEST(UncertainGoal, CorridorMovesWaitsTimeGoesAtOnce) {
  GridModelParams p;
  p.move_failure_probability = 0.0;
  p.goal_accuracy_by_distance = {1.0, 0.9};
  p.goal_accuracy_beyond = 0.5;
  const GoalInstance in({"..."}, {{{0, 0}, 0.5, false}, {{2, 0}, 0.5, true}}, {}, 6, p);
  const StateId mid = in.world.stateOf({1, 0});
  SynthesisOptions time_opt;
  time_opt.secondary = SecondaryObjective::kTime;
  time_opt.max_belief_points = 4096;
  SynthesisOptions moves_opt = time_opt;
  moves_opt.secondary = SecondaryObjective::kMoves;
  const auto timed = synthesizeMomdpPolicy(in.model, in.goal, 6, in.prior, {mid}, time_opt);
  const auto moved = synthesizeMomdpPolicy(in.model, in.goal, 6, in.prior, {mid}, moves_opt);
  const PolicyValue t = timed->evaluate(6, mid, in.prior), m = moved->evaluate(6, mid, in.prior);
  EXPECT_NEAR(t.reach_probability, 0.75, 1e-12);
  EXPECT_NEAR(m.reach_probability, 0.75, 1e-12);
  EXPECT_EQ(t.action, grid_action::kWest);
  EXPECT_NEAR(t.value_cost, -2.75, 1e-12);
  EXPECT_EQ(m.action, grid_action::kIdle);
  EXPECT_GT(m.value_cost, -2.0 + 0.05);
}

// Rollouts in the planning MOMDP with the true environment drawn from the prior: the reach rate
// and the mean cost match V_G and -V_J within 4.5 standard errors.
void expectRolloutsMatch(SecondaryObjective secondary) {
  const GoalInstance in = oneCellTwoCandidates(8);
  const StateId start = in.world.stateOf({2, 0});
  SynthesisOptions opt;
  opt.max_belief_points = 4096;
  opt.secondary = secondary;
  const auto policy = synthesizeMomdpPolicy(in.model, in.goal, 8, in.prior, {start}, opt);
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto sample = [&](const Distribution& d) {
    double x = u(rng);
    for (const Outcome& o : d)
      if ((x -= o.probability) <= 0.0) return o.index;
    return d.back().index;
  };
  const int n = 20000;
  int reached = 0;
  double cost_sum = 0.0, cost_sq = 0.0;
  for (int i = 0; i < n; ++i) {
    EnvId e = sample([&] {
      Distribution d;
      for (EnvId x = 0; x < in.model.numEnvs(); ++x) d.push_back({x, in.prior[x]});
      return d;
    }());
    StateId s = start;
    Belief b = in.prior;
    double cost = 0.0;
    bool hit = in.goal.contains(s, e);
    for (int h = 8; h > 0 && !hit; --h) {
      const ActionId a = policy->evaluate(h, s, b).action;
      const StateId sn = sample(in.model.stateTransition(s, a, e));
      const EnvId en = sample(in.model.envTransition(s, e, a));
      const ObsId o = sample(in.model.observation(sn, en, a));
      cost += secondary == SecondaryObjective::kTime ? opt.time_cost : in.model.cost(s, a, sn, o);
      b = updateBelief(in.model, b, s, a, sn, o).posterior;
      s = sn;
      e = en;
      hit = in.goal.contains(s, e);
    }
    reached += hit;
    cost_sum += cost;
    cost_sq += cost * cost;
  }
  const PolicyValue v = policy->evaluate(8, start, in.prior);
  const double p = v.reach_probability, mean = cost_sum / n;
  const double sd = std::sqrt(cost_sq / n - mean * mean);
  EXPECT_GT(p, 0.5);
  EXPECT_NEAR(static_cast<double>(reached) / n, p, 4.5 * std::sqrt(p * (1 - p) / n));
  EXPECT_NEAR(mean, -v.value_cost, 4.5 * sd / std::sqrt(n));
}

TEST(UncertainGoal, MonteCarloRolloutsMatchTheValuesMoves) {
  expectRolloutsMatch(SecondaryObjective::kMoves);
}
TEST(UncertainGoal, MonteCarloRolloutsMatchTheValuesTime) {
  expectRolloutsMatch(SecondaryObjective::kTime);
}

TEST(UncertainGoal, TimeObjectiveOnAnMdpIsTheShortestArrival) {
  // No uncertainty: V_J = -(steps to the goal) under both objectives when moves never fail, and a
  // state that cannot reach pays every step under `time`.
  GridModelParams p;
  p.move_failure_probability = 0.0;
  const GridWorld w = test::gridFromRows({"....#."});
  const Momdp m = buildGridMomdp(w, p);
  SynthesisOptions opt;
  opt.secondary = SecondaryObjective::kTime;
  const auto policy = synthesizeMdpPolicy(m, {w.stateOf({0, 0})}, 5, opt);
  EXPECT_NEAR(policy->evaluate(5, w.stateOf({3, 0}), Belief()).value_cost, -3.0, 1e-12);
  EXPECT_NEAR(policy->evaluate(5, w.stateOf({5, 0}), Belief()).value_cost, -5.0, 1e-12);
  EXPECT_EQ(policy->evaluate(5, w.stateOf({5, 0}), Belief()).reach_probability, 0.0);
}

}  // namespace
}  // namespace dtpp
