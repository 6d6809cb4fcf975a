// holdBackMoves against brute force on random joint actions: a collision-free joint action stays
// collision-free, frozen robots never move and nobody enters their cells; without frozen robots
// a collision-free joint action is left unchanged.

#include <gtest/gtest.h>

#include <random>

#include "dtpp/runtime/hold_back.hpp"

namespace dtpp {
namespace {

GridWorld openGrid(int w, int h, std::mt19937_64& rng, double obstacle_rate) {
  std::vector<CellKind> kinds(static_cast<size_t>(w * h), CellKind::kFree);
  std::bernoulli_distribution obstacle(obstacle_rate);
  for (auto& k : kinds) k = obstacle(rng) ? CellKind::kObstacle : CellKind::kFree;
  return GridWorld(w, h, kinds, std::vector<bool>(kinds.size(), false),
                   std::vector<double>(kinds.size(), 0.5));
}

// Where each robot ends (a move into an obstacle or off the grid stays).
std::map<AgentId, Cell> next(const GridWorld& w, const std::map<AgentId, Cell>& cells,
                             const std::map<AgentId, ActionId>& actions) {
  std::map<AgentId, Cell> out = cells;
  for (const auto& [id, a] : actions) {
    const Cell to = actionTarget(cells.at(id), a);
    if (w.inside(to) && w.kind(to) != CellKind::kObstacle) out[id] = to;
  }
  return out;
}

bool collisionFree(const std::map<AgentId, Cell>& before, const std::map<AgentId, Cell>& after) {
  for (const auto& [a, ca] : after)
    for (const auto& [b, cb] : after) {
      if (a >= b) continue;
      if (ca == cb) return false;
      if (ca == before.at(b) && cb == before.at(a)) return false;
    }
  return true;
}

TEST(HoldBackMoves, KeepsCollisionFreedomAndFreezesRobots) {
  std::mt19937_64 rng(7);
  int tried = 0, with_frozen_changes = 0;
  while (tried < 4000) {
    const GridWorld w = openGrid(4, 4, rng, 0.15);
    std::vector<Cell> free;
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 4; ++x)
        if (w.kind({x, y}) == CellKind::kFree) free.push_back({x, y});
    if (free.size() < 5) continue;
    std::shuffle(free.begin(), free.end(), rng);
    const int n = 2 + static_cast<int>(rng() % 4);
    std::map<AgentId, Cell> cells;
    std::map<AgentId, ActionId> actions;
    for (int i = 0; i < n; ++i) {
      cells[i + 1] = free[i];
      actions[i + 1] = static_cast<ActionId>(rng() % grid_action::kCount);
    }
    if (!collisionFree(cells, next(w, cells, actions))) continue;
    ++tried;
    std::set<AgentId> frozen;
    for (const auto& [id, c] : cells)
      if (rng() % 3 == 0) frozen.insert(id);
    std::map<AgentId, ActionId> out = actions;
    const int changed = holdBackMoves(w, cells, frozen, out);
    const auto after = next(w, cells, out);
    EXPECT_TRUE(collisionFree(cells, after));
    for (AgentId f : frozen) {
      EXPECT_EQ(out.at(f), grid_action::kIdle);
      for (const auto& [id, c] : after)
        if (id != f) {
          EXPECT_NE(c, cells.at(f));
        }
    }
    if (frozen.empty()) {
      EXPECT_EQ(out, actions);
      EXPECT_EQ(changed, 0);
    }
    int diff = 0;
    for (const auto& [id, a] : out) {
      diff += a != actions.at(id);
      if (a != actions.at(id)) {
        EXPECT_EQ(a, grid_action::kIdle);  // it only ever holds back
      }
    }
    EXPECT_EQ(diff, changed);
    with_frozen_changes += !frozen.empty() && changed > 0;
  }
  EXPECT_GT(with_frozen_changes, 500);  // the cases exercise the fixpoint, not only no-ops
}

TEST(HoldBackMoves, PropagatesAlongAChain) {
  std::mt19937_64 rng(1);
  const GridWorld w = openGrid(5, 1, rng, 0.0);
  // 1 -> 2 -> 3 -> 4, all moving east into the next robot's cell; 4 is frozen.
  std::map<AgentId, Cell> cells{{1, {0, 0}}, {2, {1, 0}}, {3, {2, 0}}, {4, {3, 0}}};
  std::map<AgentId, ActionId> actions{{1, grid_action::kEast},
                                      {2, grid_action::kEast},
                                      {3, grid_action::kEast},
                                      {4, grid_action::kEast}};
  EXPECT_EQ(holdBackMoves(w, cells, {4}, actions), 4);
  for (const auto& [id, a] : actions) EXPECT_EQ(a, grid_action::kIdle) << id;
}

}  // namespace
}  // namespace dtpp
