// Adjacency (paper Section IV definition) and Obtain_partition against independent truths:
// the grid closed form (Manhattan distance <= 2), a literal evaluation of the definition on
// random models, and connected components by breadth-first search.

#include "dtpp/core/local/adjacency.hpp"

#include <gtest/gtest.h>

#include <queue>
#include <random>

#include "dtpp/core/grid_world.hpp"
#include "local_test_support.hpp"

namespace dtpp {
namespace {

GridWorld openGrid(int w, int h) {
  const size_t n = static_cast<size_t>(w) * h;
  return GridWorld(w, h, std::vector<CellKind>(n, CellKind::kFree), std::vector<bool>(n, false),
                   std::vector<double>(n, 0.5));
}

TEST(StateAdjacency, OpenGridIsManhattanDistanceTwo) {
  const GridWorld world = openGrid(5, 4);
  const Momdp m = buildGridMomdp(world, GridModelParams{});
  const StateAdjacency adj(m);
  for (StateId s = 0; s < m.numStates(); ++s)
    for (StateId t = 0; t < m.numStates(); ++t)
      EXPECT_EQ(adj.adjacent(s, t), manhattanDistance(world.cellOf(s), world.cellOf(t)) <= 2)
          << s << " " << t;
}

TEST(StateAdjacency, WallsSeparateCells) {
  // Cells on both sides of a wall at distance 2 are not adjacent: no common successor.
  const size_t n = 3;
  std::vector<CellKind> kinds = {CellKind::kFree, CellKind::kObstacle, CellKind::kFree};
  const GridWorld world(3, 1, kinds, std::vector<bool>(n, false), std::vector<double>(n, 0.5));
  const Momdp m = buildGridMomdp(world, GridModelParams{});
  const StateAdjacency adj(m);
  EXPECT_FALSE(adj.adjacent(world.stateOf({0, 0}), world.stateOf({2, 0})));
}

TEST(StateAdjacency, UncertainCellCountsWhenItMayBeFree) {
  // [A][?][B]: A and B can both enter the uncertain cell when it is free (same e).
  std::vector<CellKind> kinds = {CellKind::kFree, CellKind::kUncertain, CellKind::kFree};
  const GridWorld world(3, 1, kinds, std::vector<bool>(3, true), std::vector<double>(3, 0.5));
  const Momdp m = buildGridMomdp(world, GridModelParams{});
  const StateAdjacency adj(m);
  EXPECT_TRUE(adj.adjacent(world.stateOf({0, 0}), world.stateOf({2, 0})));
}

TEST(StateAdjacency, MatchesDefinitionOnRandomModels) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 30; ++trial) {
    const Momdp m = test::randomMomdp(6 + trial % 5, 1 + trial % 3, 3, rng);
    const StateAdjacency adj(m);
    for (StateId s = 0; s < m.numStates(); ++s)
      for (StateId t = 0; t < m.numStates(); ++t) {
        bool truth = s == t;
        for (ActionId a = 0; a < m.numActions() && !truth; ++a)
          for (ActionId b = 0; b < m.numActions() && !truth; ++b)
            for (EnvId e = 0; e < m.numEnvs() && !truth; ++e)
              for (const Outcome& x : m.stateTransition(s, a, e))
                for (const Outcome& y : m.stateTransition(t, b, e))
                  if (x.probability > 0 && y.probability > 0 && x.index == y.index) truth = true;
        EXPECT_EQ(adj.adjacent(s, t), truth);
      }
  }
}

TEST(StateAdjacency, SameEnvironmentRequired) {
  // s0 reaches s2 only in e0, s1 reaches s2 only in e1 (and otherwise they stay): not adjacent
  // by the paper's definition, since no single environment lets both reach s2.
  Momdp m(3, 2, 2, 1, 1);
  for (StateId s = 0; s < 3; ++s)
    for (EnvId e = 0; e < 2; ++e) {
      m.setStateTransition(s, 1, e, {{s, 1.0}});
      const bool moves = (s == 0 && e == 0) || (s == 1 && e == 1);
      m.setStateTransition(s, 0, e, {{moves ? 2 : s, 1.0}});
      m.setEnvTransition(s, e, 0, {{e, 1.0}});
      m.setObservation(s, e, 0, {{0, 1.0}});
    }
  m.setCost([](StateId, ActionId, StateId, ObsId) { return 0.0; });
  m.finalize();
  const StateAdjacency adj(m);
  EXPECT_FALSE(adj.adjacent(0, 1));
  EXPECT_TRUE(adj.adjacent(0, 2));
  EXPECT_TRUE(adj.adjacent(1, 2));
  EXPECT_THROW(adj.adjacent(0, 3), std::out_of_range);
}

TEST(ObtainPartition, ComponentsMatchBreadthFirstSearch) {
  const GridWorld world = openGrid(8, 6);
  const Momdp m = buildGridMomdp(world, GridModelParams{});
  const StateAdjacency adj(m);
  std::mt19937_64 rng(13);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<StateId> all(m.numStates());
    for (StateId s = 0; s < m.numStates(); ++s) all[s] = s;
    std::shuffle(all.begin(), all.end(), rng);
    const int n = 1 + trial % 12;
    const std::vector<StateId> states(all.begin(), all.begin() + n);
    const auto groups = obtainPartition(adj, states);
    // Truth: BFS over the robot graph with the closed-form adjacency.
    std::vector<int> comp(n, -1);
    int next = 0;
    for (int i = 0; i < n; ++i) {
      if (comp[i] >= 0) continue;
      std::queue<int> q;
      q.push(i);
      comp[i] = next;
      while (!q.empty()) {
        const int u = q.front();
        q.pop();
        for (int v = 0; v < n; ++v)
          if (comp[v] < 0 &&
              manhattanDistance(world.cellOf(states[u]), world.cellOf(states[v])) <= 2) {
            comp[v] = next;
            q.push(v);
          }
      }
      ++next;
    }
    ASSERT_EQ(static_cast<int>(groups.size()), next);
    int covered = 0;
    for (size_t g = 0; g < groups.size(); ++g) {
      ASSERT_FALSE(groups[g].empty());
      EXPECT_TRUE(std::is_sorted(groups[g].begin(), groups[g].end()));
      if (g > 0) {
        EXPECT_LT(groups[g - 1][0], groups[g][0]);
      }
      for (int i : groups[g]) EXPECT_EQ(comp[i], comp[groups[g][0]]);
      covered += static_cast<int>(groups[g].size());
    }
    EXPECT_EQ(covered, n);
  }
}

TEST(ObtainPartition, SharedStateIsOneComponent) {
  const GridWorld world = openGrid(6, 1);
  const Momdp m = buildGridMomdp(world, GridModelParams{});
  const StateAdjacency adj(m);
  const auto groups = obtainPartition(adj, {0, 5, 0});
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0], (std::vector<int>{0, 2}));
  EXPECT_EQ(groups[1], (std::vector<int>{1}));
  EXPECT_THROW(obtainPartition(adj, {0, 6}), std::out_of_range);
}

}  // namespace
}  // namespace dtpp
