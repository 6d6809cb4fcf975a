#include "dtpp/core/belief.hpp"

#include <gtest/gtest.h>

#include <random>

#include "model_fixtures.hpp"

namespace dtpp {
namespace {

// P(e' | s, a, s', o) by enumerating the joint distribution of the generative process.
std::vector<double> bayesByEnumeration(const Momdp& m, const Belief& b, StateId s, ActionId a,
                                       StateId sn, ObsId o) {
  std::vector<double> post(m.numEnvs(), 0.0);
  for (EnvId e = 0; e < m.numEnvs(); ++e)
    for (const Outcome& t : m.stateTransition(s, a, e)) {
      if (t.index != sn) continue;
      for (const Outcome& f : m.envTransition(s, e, a))
        for (const Outcome& ob : m.observation(sn, f.index, a))
          if (ob.index == o) post[f.index] += b[e] * t.probability * f.probability * ob.probability;
    }
  double z = 0.0;
  for (double x : post) z += x;
  for (double& x : post) x /= z;
  return post;
}

TEST(Belief, ProductPriorHasTheRightMarginals) {
  const Belief b = productBelief({0.2, 0.7, 0.5});
  EXPECT_NEAR(b.sum(), 1.0, 1e-15);
  EXPECT_NEAR(blockedMarginal(b, 0), 0.2, 1e-15);
  EXPECT_NEAR(blockedMarginal(b, 1), 0.7, 1e-15);
  EXPECT_NEAR(blockedMarginal(b, 2), 0.5, 1e-15);
}

TEST(Belief, UpdateMatchesBayesByEnumeration) {
  const GridWorld w = test::gridFromRows({"..u..", ".#.#.", "u...u"});
  const Momdp m = buildGridMomdp(w, GridModelParams{});
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int checked = 0;
  for (int trial = 0; trial < 300; ++trial) {
    Belief b(m.numEnvs());
    for (int e = 0; e < b.size(); ++e) b[e] = u(rng);
    b /= b.sum();
    const StateId s = static_cast<StateId>(rng() % m.numStates());
    const ActionId a = static_cast<ActionId>(rng() % m.numActions());
    for (const Outcome& sn : m.stateTransition(s, a, static_cast<EnvId>(rng() % m.numEnvs())))
      for (ObsId o = 0; o < m.numObservations(); ++o) {
        const BeliefUpdate up = updateBelief(m, b, s, a, sn.index, o);
        if (up.likelihood <= 0.0) continue;
        const auto truth = bayesByEnumeration(m, b, s, a, sn.index, o);
        EXPECT_NEAR(up.posterior.sum(), 1.0, 1e-12);
        for (EnvId e = 0; e < m.numEnvs(); ++e) EXPECT_NEAR(up.posterior[e], truth[e], 1e-12);
        ++checked;
      }
  }
  EXPECT_GT(checked, 1000);
}

TEST(Belief, FailedMoveRevealsABlockedCellOnlyWithoutMoveFailure) {
  const GridWorld w = test::gridFromRows({"...", ".u.", "..."});
  GridModelParams exec;
  exec.move_failure_probability = 0.0;
  const Momdp deterministic = buildGridMomdp(w, exec);
  const Momdp planning = buildGridMomdp(w, GridModelParams{});
  const StateId s = w.stateOf({1, 0});
  const Belief prior = productBelief({0.5});
  // Robot at (1,0) moves N into the uncertain cell and stays: the cell must be blocked.
  const auto sure = conditionOnTransition(deterministic, prior, s, grid_action::kNorth, s);
  EXPECT_NEAR(sure.posterior[1], 1.0, 1e-15);
  // With 10% move failure, staying is evidence but not proof: 0.5 / (0.5 + 0.5 * 0.1).
  const auto soft = conditionOnTransition(planning, prior, s, grid_action::kNorth, s);
  EXPECT_NEAR(soft.posterior[1], 0.5 / 0.55, 1e-12);
}

TEST(Belief, ImpossibleEvidenceKeepsThePriorAndReportsZeroLikelihood) {
  const GridWorld w = test::gridFromRows({".u."});
  const Momdp m = buildGridMomdp(w, GridModelParams{});
  const Belief sure_free = productBelief({0.0});
  // At distance 1 the observation is exact: observing "blocked" is impossible.
  const auto up = conditionOnObservation(m, sure_free, w.stateOf({0, 0}), 0, 1);
  EXPECT_EQ(up.likelihood, 0.0);
  EXPECT_EQ(up.posterior, sure_free);
}

TEST(Belief, PredictionMixesTowardsTheFlipStationaryPoint) {
  const GridWorld w = test::gridFromRows({"u...."});
  const Momdp m = buildGridMomdp(w, GridModelParams{});
  Belief b = productBelief({1.0});
  const StateId far = w.stateOf({4, 0});
  for (int k = 1; k <= 20; ++k) {
    b = predictEnvironment(m, b, far, grid_action::kIdle);
    // Two-state chain with flip probability q: P(blocked) = 1/2 + 1/2 (1 - 2q)^k.
    EXPECT_NEAR(b[1], 0.5 + 0.5 * std::pow(0.9, k), 1e-12);
  }
}

}  // namespace
}  // namespace dtpp
