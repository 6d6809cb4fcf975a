#pragma once
// Random task source of the paper's turtlebot experiment: keeps `tasks_alive` tasks alive at all
// times, each with a random goal among the free cells, a horizon drawn uniformly from a range and
// a fixed reward vector. Draws use SplitMix64 only, in a documented order (README, "Task
// generator"), so scripts/task_generator.py reproduces the same tasks bit for bit.

#include <vector>

#include "dtpp/core/random.hpp"
#include "dtpp/core/scenario.hpp"

namespace dtpp {

class TaskGenerator {
 public:
  /// `first_id` is the id of the first generated task (ids then count up).
  TaskGenerator(const GridWorld& world, TaskGeneratorSpec spec, TaskId first_id);

  /// New tasks starting at t so that `alive` (tasks with t0 <= t < tf) reaches tasks_alive.
  /// Per task, in order: horizon = uniformInt(min, max); goal = free cell uniformInt(0, n - 1)
  /// in state order, then (goal_size > 1) neighbours in N, S, W, E order of the cells chosen.
  std::vector<TaskSpec> generate(Time t, int alive);

  const TaskGeneratorSpec& spec() const { return spec_; }

 private:
  std::vector<Cell> goalPatch(const Cell& seed) const;

  const GridWorld& world_;
  TaskGeneratorSpec spec_;
  SplitMix64 rng_;
  TaskId next_id_;
  std::vector<Cell> free_cells_;
};

}  // namespace dtpp
