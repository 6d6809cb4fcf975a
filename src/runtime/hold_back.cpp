#include "dtpp/runtime/hold_back.hpp"

namespace dtpp {

namespace {
bool leaves(const GridWorld& world, const Cell& from, ActionId a) {
  if (a == grid_action::kIdle) return false;
  const Cell to = actionTarget(from, a);
  return world.inside(to) && world.kind(to) != CellKind::kObstacle;
}
}  // namespace

int holdBackMoves(const GridWorld& world, const std::map<AgentId, Cell>& cells,
                  const std::set<AgentId>& frozen, std::map<AgentId, ActionId>& actions) {
  int changed = 0;
  for (AgentId id : frozen) {
    auto it = actions.find(id);
    if (it != actions.end() && it->second != grid_action::kIdle) {
      it->second = grid_action::kIdle;
      ++changed;
    }
  }
  auto stays = [&](AgentId id) {
    if (frozen.count(id)) return true;
    auto it = actions.find(id);
    return it != actions.end() && !leaves(world, cells.at(id), it->second);
  };
  bool again = true;
  while (again) {
    again = false;
    for (auto& [id, a] : actions) {
      if (!leaves(world, cells.at(id), a)) continue;
      const Cell target = actionTarget(cells.at(id), a);
      for (const auto& [other, cell] : cells)
        if (other != id && cell == target && stays(other)) {
          a = grid_action::kIdle;
          ++changed;
          again = true;
          break;
        }
    }
  }
  return changed;
}

}  // namespace dtpp
