// The team belief update (paper: "the belief gets updated sequentially by all the agents")
// against brute-force Bayes: enumerate the environment before the step e and after it e', and
// weigh b(e) * prod_i T_s(s_i, a_i, e, s'_i) * T_team(e, e') * prod_i O(s'_i, e', o_i), with the
// three factors written out here from the grid rules, not taken from the Momdp.

#include "dtpp/core/loop/team_belief.hpp"

#include <gtest/gtest.h>

#include <random>

#include "dtpp/core/loop/grid_world_sim.hpp"
#include "loop_test_support.hpp"

namespace dtpp {
namespace {

// 5 x 4 grid, uncertain cells u (truly free) and U (truly blocked), one obstacle.
GridWorld smallWorld() {
  const int w = 5, h = 4;
  std::vector<CellKind> kinds(w * h, CellKind::kFree);
  std::vector<bool> truth(w * h, false);
  auto set = [&](int x, int y, CellKind k, bool blocked) {
    kinds[y * w + x] = k;
    truth[y * w + x] = blocked;
  };
  set(1, 1, CellKind::kUncertain, false);
  set(3, 2, CellKind::kUncertain, true);
  set(2, 3, CellKind::kUncertain, true);
  set(2, 1, CellKind::kObstacle, false);
  return GridWorld(w, h, kinds, truth, std::vector<double>(w * h, 0.5));
}

// Deterministic execution (no move failure): the target if inside, not an obstacle and not an
// uncertain cell blocked in e; otherwise the robot stays.
Cell executed(const GridWorld& w, const Cell& from, ActionId a, EnvId e) {
  const Cell to = actionTarget(from, a);
  if (!w.inside(to) || w.kind(to) == CellKind::kObstacle) return from;
  const int u = w.uncertainIndexOf(to);
  if (u >= 0 && ((e >> u) & 1)) return from;
  return to;
}

double teamFlip(const GridWorld& w, const GridModelParams& p, EnvId e, EnvId e2,
                const std::vector<Cell>& acted_from) {
  double prob = 1.0;
  for (int i = 0; i < w.numUncertain(); ++i) {
    bool guarded = false;
    for (const Cell& c : acted_from)
      guarded |= manhattanDistance(c, w.uncertainCell(i)) <= p.flip_guard_distance;
    const bool flips = ((e ^ e2) >> i) & 1;
    if (guarded)
      prob *= flips ? 0.0 : 1.0;
    else
      prob *= flips ? p.flip_probability : 1.0 - p.flip_probability;
  }
  return prob;
}

double observationLikelihood(const GridWorld& w, const GridModelParams& p, const Cell& at, EnvId e,
                             ObsId o) {
  double prob = 1.0;
  for (int i = 0; i < w.numUncertain(); ++i) {
    const double acc = p.accuracy(manhattanDistance(at, w.uncertainCell(i)));
    prob *= (((o ^ e) >> i) & 1) ? 1.0 - acc : acc;
  }
  return prob;
}

Belief bruteForce(const GridWorld& w, const GridModelParams& p, const Belief& b,
                  const std::vector<RobotStepEvidence>& ev) {
  const int n = static_cast<int>(b.size());
  Belief post = Belief::Zero(n);
  std::vector<Cell> from;
  for (const RobotStepEvidence& x : ev) from.push_back(x.from);
  for (EnvId e = 0; e < n; ++e) {
    double like = b[e];
    for (const RobotStepEvidence& x : ev) like *= executed(w, x.from, x.action, e) == x.to;
    if (like == 0.0) continue;
    for (EnvId e2 = 0; e2 < n; ++e2) {
      double l2 = like * teamFlip(w, p, e, e2, from);
      for (const RobotStepEvidence& x : ev)
        l2 *= observationLikelihood(w, p, x.to, e2, x.observation);
      post[e2] += l2;
    }
  }
  return post / post.sum();
}

Belief randomBelief(int n, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.05, 1.0);
  Belief b(n);
  for (int e = 0; e < n; ++e) b[e] = u(rng);
  return b / b.sum();
}

TEST(TeamBelief, MatchesBruteForceBayesOnRandomSteps) {
  const GridWorld world = smallWorld();
  const GridModelParams params;  // the paper's numbers
  const Momdp exec = buildGridMomdp(world, test::executionParams(params));
  std::mt19937_64 rng(11);
  std::vector<Cell> free_cells;
  for (StateId s = 0; s < world.numStates(); ++s) free_cells.push_back(world.cellOf(s));
  int checked = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int robots = 1 + trial % 3;
    Belief b = randomBelief(1 << world.numUncertain(), rng);
    // Draw a true e from b, run the step in a world simulation, and feed its evidence.
    std::discrete_distribution<int> draw(b.data(), b.data() + b.size());
    GridWorldSim sim(world, params, rng());
    sim.setTrueEnv(draw(rng));
    std::vector<Cell> cells;
    std::shuffle(free_cells.begin(), free_cells.end(), rng);
    for (int i = 0; i < robots; ++i) cells.push_back(free_cells[i]);
    std::vector<RobotStepEvidence> ev;
    std::vector<Cell> from;
    for (int i = 0; i < robots; ++i) {
      const ActionId a = static_cast<ActionId>(rng() % grid_action::kCount);
      ev.push_back({cells[i], a, sim.execute(cells[i], a), 0});
      from.push_back(cells[i]);
    }
    sim.flip(from);
    for (RobotStepEvidence& x : ev) x.observation = sim.observe(x.to);

    const TeamBeliefUpdate up = updateTeamBelief(exec, world, params, b, ev);
    EXPECT_TRUE(up.consistent);
    const Belief truth = bruteForce(world, params, b, ev);
    ASSERT_EQ(up.posterior.size(), truth.size());
    for (int e = 0; e < truth.size(); ++e) EXPECT_NEAR(up.posterior[e], truth[e], 1e-12) << trial;
    ++checked;
  }
  EXPECT_EQ(checked, 400);
}

TEST(TeamBelief, PredictionMatchesEnumeration) {
  const GridWorld world = smallWorld();
  GridModelParams params;
  params.flip_probability = 0.2;  // larger than the paper's so that mixing is visible
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 100; ++trial) {
    const Belief b = randomBelief(8, rng);
    std::vector<Cell> from;
    for (int i = 0; i < trial % 3; ++i)
      from.push_back(world.cellOf(static_cast<StateId>(rng() % world.numStates())));
    const Belief got = predictTeamFlips(world, params, b, from);
    for (EnvId e2 = 0; e2 < 8; ++e2) {
      double want = 0.0;
      for (EnvId e = 0; e < 8; ++e) want += b[e] * teamFlip(world, params, e, e2, from);
      EXPECT_NEAR(got[e2], want, 1e-14);
    }
  }
}

TEST(TeamBelief, RobotNextToACellSettlesIt) {
  // A robot at distance 1 observes exactly: its cell's marginal becomes 0 or 1 whatever the prior.
  const GridWorld world = smallWorld();
  const GridModelParams params;
  const Momdp exec = buildGridMomdp(world, test::executionParams(params));
  const Belief prior = priorBelief(world);
  // Uncertain cell 0 is [1, 1] (order: y, then x); a robot idles at [0, 1] next to it.
  ASSERT_EQ(world.uncertainCell(0), (Cell{1, 1}));
  for (ObsId o = 0; o < 8; ++o) {
    const TeamBeliefUpdate up = updateTeamBelief(exec, world, params, prior,
                                                 {{Cell{0, 1}, grid_action::kIdle, Cell{0, 1}, o}});
    EXPECT_EQ(blockedMarginal(up.posterior, 0), (o & 1) ? 1.0 : 0.0);
  }
}

TEST(TeamBelief, FailedMoveIntoAnUncertainCellShowsItBlocked) {
  const GridWorld world = smallWorld();
  const GridModelParams params;
  const Momdp exec = buildGridMomdp(world, test::executionParams(params));
  // From [0, 1] east into [1, 1] and staying: only environments with the cell blocked remain,
  // before any observation (observation bit 0 "blocked" is consistent with that).
  const TeamBeliefUpdate up =
      updateTeamBelief(exec, world, params, priorBelief(world),
                       {{Cell{0, 1}, grid_action::kEast, Cell{0, 1}, 0b001}});
  EXPECT_TRUE(up.consistent);
  EXPECT_EQ(blockedMarginal(up.posterior, 0), 1.0);
}

TEST(TeamBelief, ImpossibleEvidenceIsFlagged) {
  const GridWorld world = smallWorld();
  const GridModelParams params;
  const Momdp exec = buildGridMomdp(world, test::executionParams(params));
  // Robot 1 enters the uncertain cell [1, 1] (so it is free) and robot 2 bumps into the obstacle
  // [2, 1]: consistent evidence when [1, 1] is then observed free from inside it.
  const TeamBeliefUpdate ok = updateTeamBelief(exec, world, params, priorBelief(world),
                                               {{Cell{1, 0}, grid_action::kNorth, Cell{1, 1}, 0},
                                                {Cell{3, 1}, grid_action::kWest, Cell{3, 1}, 0}});
  EXPECT_TRUE(ok.consistent);
  EXPECT_EQ(blockedMarginal(ok.posterior, 0), 0.0);
  // Observed blocked from inside it (accuracy 1 at distance 0): probability zero.
  const TeamBeliefUpdate contradiction = updateTeamBelief(
      exec, world, params, priorBelief(world), {{Cell{1, 0}, grid_action::kNorth, Cell{1, 1}, 1}});
  EXPECT_FALSE(contradiction.consistent);
}

}  // namespace
}  // namespace dtpp
