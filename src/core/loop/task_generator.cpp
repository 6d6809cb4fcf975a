#include "dtpp/core/loop/task_generator.hpp"

#include <algorithm>

namespace dtpp {

TaskGenerator::TaskGenerator(const GridWorld& world, TaskGeneratorSpec spec, TaskId first_id)
    : world_(world), spec_(std::move(spec)), rng_(spec_.seed), next_id_(first_id) {
  for (StateId s = 0; s < world.numStates(); ++s)
    if (world.kind(world.cellOf(s)) == CellKind::kFree) free_cells_.push_back(world.cellOf(s));
}

std::vector<Cell> TaskGenerator::goalPatch(const Cell& seed) const {
  std::vector<Cell> patch{seed};
  for (size_t i = 0; i < patch.size() && static_cast<int>(patch.size()) < spec_.goal_size; ++i)
    for (ActionId a = 0; a < grid_action::kIdle; ++a) {
      const Cell c = actionTarget(patch[i], a);
      if (static_cast<int>(patch.size()) >= spec_.goal_size) break;
      if (world_.inside(c) && world_.kind(c) == CellKind::kFree &&
          std::find(patch.begin(), patch.end(), c) == patch.end())
        patch.push_back(c);
    }
  return patch;
}

std::vector<TaskSpec> TaskGenerator::generate(Time t, int alive) {
  std::vector<TaskSpec> out;
  if (free_cells_.empty()) return out;
  for (int k = alive; k < spec_.tasks_alive; ++k) {
    TaskSpec task;
    task.id = next_id_++;
    task.t0 = t;
    task.tf = t + rng_.uniformInt(spec_.horizon_min, spec_.horizon_max);
    task.goal =
        goalPatch(free_cells_[rng_.uniformInt(0, static_cast<int>(free_cells_.size()) - 1)]);
    task.reward = spec_.reward;
    task.candidates = spec_.candidates;
    out.push_back(task);
  }
  return out;
}

}  // namespace dtpp
