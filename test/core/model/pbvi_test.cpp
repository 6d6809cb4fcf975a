#include <gtest/gtest.h>

#include <random>

#include "dtpp/core/synthesis.hpp"
#include "exact_belief_tree.hpp"
#include "model_fixtures.hpp"

namespace dtpp {
namespace {

using test::asVector;

struct Instance {
  GridWorld world;
  Momdp model;
  StateId goal;
  int horizon;
  Instance(const std::vector<std::string>& rows, Cell goal_cell, int h, double prior = 0.5)
      : world(test::gridFromRows(rows, prior)),
        model(buildGridMomdp(world, GridModelParams{})),
        goal(world.stateOf(goal_cell)),
        horizon(h) {}
};

// One uncertain cell on the short way, a long detour around.
Instance oneCell() {
  return Instance({".....", ".#u#.", "....."}, {2, 2}, 6);
}
// Two uncertain cells guarding two short ways.
Instance twoCells(int h = 8) {
  return Instance({"..#...", "u.#.u.", "......"}, {5, 2}, h, 0.4);
}

void expectExactAtAllStarts(const Instance& in, int max_points, double tol) {
  SynthesisOptions opt;
  opt.max_belief_points = max_points;
  const Belief prior =
      productBelief(std::vector<double>(in.world.numUncertain(), in.world.priorBlocked(0)));
  test::ExactBeliefTree exact(in.model, goalMask(in.model, {in.goal}));
  for (StateId s = 0; s < in.model.numStates(); ++s) {
    const auto policy = synthesizeMomdpPolicy(in.model, {in.goal}, in.horizon, prior, {s}, opt);
    const PolicyValue v = policy->evaluate(in.horizon, s, prior);
    const auto [g, j] = exact.value(in.horizon, s, asVector(prior));
    EXPECT_NEAR(v.reach_probability, g, tol) << "state " << s;
    EXPECT_NEAR(v.value_cost, j, tol * 10) << "state " << s;
  }
}

TEST(Pbvi, ExactWithEnoughBeliefPointsOneCell) {
  expectExactAtAllStarts(oneCell(), 5000, 1e-9);
}
TEST(Pbvi, ExactWithEnoughBeliefPointsTwoCells) {
  expectExactAtAllStarts(twoCells(6), 5000, 1e-9);
}
TEST(Pbvi, CloseToExactWithTheDefaultPointBudget) {
  expectExactAtAllStarts(twoCells(), SynthesisOptions{}.max_belief_points, 0.02);
}

// Monte Carlo rollouts in the planning MOMDP: the true e is drawn from the prior, moves fail with
// 10%, cells flip and observations are noisy as the model says; the robot updates its belief.
TEST(Pbvi, MonteCarloRolloutsMatchTheValues) {
  const Instance in = twoCells();
  const Belief prior = productBelief({0.4, 0.4});
  const StateId start = in.world.stateOf({0, 0});
  SynthesisOptions opt;
  opt.max_belief_points = 5000;
  const auto policy = synthesizeMomdpPolicy(in.model, {in.goal}, in.horizon, prior, {start}, opt);
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto sample = [&](const Distribution& d) {
    double x = u(rng);
    for (const Outcome& o : d)
      if ((x -= o.probability) <= 0.0) return o.index;
    return d.back().index;
  };
  const int n = 30000;
  int reached = 0;
  double cost_sum = 0.0, cost_sq = 0.0;
  for (int i = 0; i < n; ++i) {
    EnvId e = 0;
    for (int c = 0; c < 2; ++c) e |= (u(rng) < 0.4) << c;
    StateId s = start;
    Belief b = prior;
    double cost = 0.0;
    bool hit = false;
    for (int h = in.horizon; h > 0 && !(hit = s == in.goal); --h) {
      const ActionId a = policy->evaluate(h, s, b).action;
      const StateId sn = sample(in.model.stateTransition(s, a, e));
      const EnvId en = sample(in.model.envTransition(s, e, a));
      const ObsId o = sample(in.model.observation(sn, en, a));
      cost += in.model.cost(s, a, sn, o);
      const BeliefUpdate up = updateBelief(in.model, b, s, a, sn, o);
      ASSERT_GT(up.likelihood, 0.0);
      ASSERT_NEAR(up.posterior.sum(), 1.0, 1e-12);
      b = up.posterior;
      s = sn;
      e = en;
    }
    hit = hit || s == in.goal;
    reached += hit;
    cost_sum += cost;
    cost_sq += cost * cost;
  }
  const PolicyValue v = policy->evaluate(in.horizon, start, prior);
  const double p = v.reach_probability, mean = cost_sum / n;
  const double sd = std::sqrt(cost_sq / n - mean * mean);
  EXPECT_NEAR(static_cast<double>(reached) / n, p, 4.5 * std::sqrt(p * (1 - p) / n));
  EXPECT_NEAR(mean, -v.value_cost, 4.5 * sd / std::sqrt(n));
}

TEST(Pbvi, UnreachableGoalGivesZeroAndIdleAtAnyBelief) {
  const Instance in({"..#..", ".u#..", "..#.."}, {4, 1}, 7);
  const auto policy =
      synthesizeMomdpPolicy(in.model, {in.goal}, in.horizon, productBelief({0.5}), {});
  for (double p : {0.0, 0.3, 1.0})
    for (int h = 0; h <= in.horizon; ++h) {
      const PolicyValue v = policy->evaluate(h, in.world.stateOf({0, 0}), productBelief({p}));
      EXPECT_EQ(v.reach_probability, 0.0);
      EXPECT_EQ(v.value_cost, 0.0);
      EXPECT_EQ(v.action, grid_action::kIdle);
    }
}

TEST(Pbvi, ValuesStayInRangeAtRandomBeliefs) {
  const Instance in = twoCells();
  const auto policy =
      synthesizeMomdpPolicy(in.model, {in.goal}, in.horizon, productBelief({0.4, 0.4}), {});
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 500; ++i) {
    Belief b(4);
    for (int e = 0; e < 4; ++e) b[e] = u(rng);
    b /= b.sum();
    const PolicyValue v = policy->evaluate(static_cast<int>(rng() % (in.horizon + 1)),
                                           static_cast<StateId>(rng() % in.model.numStates()), b);
    EXPECT_GE(v.reach_probability, 0.0);
    EXPECT_LE(v.reach_probability, 1.0);
    EXPECT_LE(v.value_cost, 0.0);
  }
}

// Knowing the shortcut is free raises the reach probability and lowers the cost.
TEST(Pbvi, InformationHelps) {
  const Instance in = oneCell();
  const auto policy =
      synthesizeMomdpPolicy(in.model, {in.goal}, in.horizon, productBelief({0.5}), {});
  const StateId s = in.world.stateOf({2, 0});
  const PolicyValue free = policy->evaluate(in.horizon, s, productBelief({0.0}));
  const PolicyValue unsure = policy->evaluate(in.horizon, s, productBelief({0.5}));
  EXPECT_GT(free.reach_probability, unsure.reach_probability - 1e-12);
  EXPECT_GT(free.value_cost, unsure.value_cost);
}

}  // namespace
}  // namespace dtpp
