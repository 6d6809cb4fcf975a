// The true world of the closed loop: deterministic execution against the true cell states,
// flips only outside the guard distance of every robot, and observations drawn with the
// accuracy of the paper (Monte Carlo with 5-sigma tolerances, fixed seeds).

#include "dtpp/core/loop/grid_world_sim.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace dtpp {
namespace {

// 7 x 1 corridor: [0] free, [1] uncertain truly blocked, [2] free, [3] obstacle, [4] free,
// [5] uncertain truly free, [6] free.
GridWorld corridor() {
  std::vector<CellKind> k = {CellKind::kFree,     CellKind::kUncertain, CellKind::kFree,
                             CellKind::kObstacle, CellKind::kFree,      CellKind::kUncertain,
                             CellKind::kFree};
  std::vector<bool> truth = {false, true, false, false, false, false, false};
  return GridWorld(7, 1, k, truth, std::vector<double>(7, 0.5));
}

// 5-sigma band of a Bernoulli frequency.
double tolerance(double p, int n) {
  return 5.0 * std::sqrt(p * (1 - p) / n) + 1e-12;
}

TEST(GridWorldSim, MovesFollowTheTrueCells) {
  const GridWorld w = corridor();
  GridWorldSim sim(w, GridModelParams{}, 1);
  EXPECT_EQ(sim.trueEnv(), 0b01);  // cell 0 ([1, 0]) blocked, cell 1 ([5, 0]) free
  EXPECT_EQ(sim.execute({0, 0}, grid_action::kEast), (Cell{0, 0}));  // truly blocked: stays
  EXPECT_EQ(sim.execute({2, 0}, grid_action::kWest), (Cell{2, 0}));
  EXPECT_EQ(sim.execute({2, 0}, grid_action::kEast), (Cell{2, 0}));  // obstacle
  EXPECT_EQ(sim.execute({4, 0}, grid_action::kEast), (Cell{5, 0}));  // uncertain, truly free
  EXPECT_EQ(sim.execute({6, 0}, grid_action::kEast), (Cell{6, 0}));  // border
  EXPECT_EQ(sim.execute({0, 0}, grid_action::kNorth), (Cell{0, 0}));
  EXPECT_EQ(sim.execute({0, 0}, grid_action::kSouth), (Cell{0, 0}));
  EXPECT_EQ(sim.execute({4, 0}, grid_action::kIdle), (Cell{4, 0}));
  EXPECT_EQ(sim.execute({4, 0}, grid_action::kWest), (Cell{4, 0}));
  // The truth, not the prior or any belief, decides: flip both cells by hand.
  sim.setTrueEnv(0b10);
  EXPECT_EQ(sim.execute({0, 0}, grid_action::kEast), (Cell{1, 0}));
  EXPECT_EQ(sim.execute({4, 0}, grid_action::kEast), (Cell{4, 0}));
}

TEST(GridWorldSim, NoFlipWithinTheGuardDistance) {
  const GridWorld w = corridor();
  GridModelParams p;
  p.flip_probability = 0.5;  // large, so that a missing guard would show at once
  GridWorldSim sim(w, p, 3);
  // A robot at [2, 0] is within distance 2 of [1, 0] (d = 1) but not of [5, 0] (d = 3).
  EXPECT_FALSE(cellMayFlip(w, p, 0, {{2, 0}}));
  EXPECT_TRUE(cellMayFlip(w, p, 1, {{2, 0}}));
  EXPECT_FALSE(cellMayFlip(w, p, 1, {{2, 0}, {6, 0}}));  // any robot guards
  EXPECT_FALSE(cellMayFlip(w, p, 1, {{3, 0}}));          // d = 2 exactly: guarded
  int flips1 = 0;
  const int n = 4000;
  for (int k = 0; k < n; ++k) {
    const EnvId before = sim.trueEnv();
    sim.flip({{2, 0}});
    EXPECT_EQ(sim.trueEnv() & 1, before & 1) << "guarded cell flipped at step " << k;
    flips1 += ((sim.trueEnv() ^ before) >> 1) & 1;
  }
  EXPECT_NEAR(flips1 / double(n), 0.5, tolerance(0.5, n));
}

TEST(GridWorldSim, FlipFrequencyIsTheModelsWithoutRobots) {
  const GridWorld w = corridor();
  const GridModelParams p;  // 0.05 per step
  GridWorldSim sim(w, p, 9);
  const int n = 40000;
  int flips[2] = {0, 0};
  for (int k = 0; k < n; ++k) {
    const EnvId before = sim.trueEnv();
    sim.flip({});
    for (int i = 0; i < 2; ++i) flips[i] += ((sim.trueEnv() ^ before) >> i) & 1;
  }
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(flips[i] / double(n), 0.05, tolerance(0.05, n)) << i;
}

TEST(GridWorldSim, ObservationFrequenciesMatchAccuracy) {
  // An open 9 x 1 strip with one uncertain cell in the middle, observed from every distance.
  std::vector<CellKind> k(9, CellKind::kFree);
  k[4] = CellKind::kUncertain;
  for (bool blocked : {false, true}) {
    std::vector<bool> truth(9, false);
    truth[4] = blocked;
    const GridWorld w(9, 1, k, truth, std::vector<double>(9, 0.5));
    const GridModelParams p;  // accuracy 1, 1, 0.8, then 0.5
    GridWorldSim sim(w, p, blocked ? 17 : 19);
    const int n = 20000;
    for (int x = 0; x < 9; ++x) {
      int correct = 0;
      for (int j = 0; j < n; ++j) correct += ((sim.observe({x, 0}) & 1) != 0) == blocked;
      const double acc = p.accuracy(std::abs(x - 4));
      EXPECT_NEAR(correct / double(n), acc, tolerance(acc, n))
          << "x " << x << " blocked " << blocked;
    }
  }
}

TEST(GridWorldSim, CellsAreObservedIndependently) {
  // Two uncertain cells both at distance 2: each correct with 0.8, both with 0.64.
  std::vector<CellKind> k(5, CellKind::kFree);
  k[0] = k[4] = CellKind::kUncertain;
  const GridWorld w(5, 1, k, {true, false, false, false, false}, std::vector<double>(5, 0.5));
  GridWorldSim sim(w, GridModelParams{}, 23);
  const int n = 20000;
  int c0 = 0, c1 = 0, both = 0;
  for (int j = 0; j < n; ++j) {
    const ObsId o = sim.observe({2, 0});
    const bool ok0 = (o & 1) != 0, ok1 = (o & 2) == 0;
    c0 += ok0;
    c1 += ok1;
    both += ok0 && ok1;
  }
  EXPECT_NEAR(c0 / double(n), 0.8, tolerance(0.8, n));
  EXPECT_NEAR(c1 / double(n), 0.8, tolerance(0.8, n));
  EXPECT_NEAR(both / double(n), 0.64, tolerance(0.64, n));
}

TEST(GridWorldSim, SameSeedSameStream) {
  const GridWorld w = corridor();
  GridWorldSim a(w, GridModelParams{}, 42), b(w, GridModelParams{}, 42),
      c(w, GridModelParams{}, 43);
  bool differs = false;
  for (int k = 0; k < 200; ++k) {
    a.flip({});
    b.flip({});
    c.flip({});
    const ObsId oa = a.observe({3, 0}), ob = b.observe({3, 0}), oc = c.observe({3, 0});
    EXPECT_EQ(oa, ob);
    EXPECT_EQ(a.trueEnv(), b.trueEnv());
    differs |= oa != oc || a.trueEnv() != c.trueEnv();
  }
  EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace dtpp
