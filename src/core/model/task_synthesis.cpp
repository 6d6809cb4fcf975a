#include "dtpp/core/task_synthesis.hpp"

#include "dtpp/core/scenario_models.hpp"

namespace dtpp {

GridModelParams executionParams(const GridModelParams& planning) {
  GridModelParams p = planning;
  p.move_failure_probability = 0.0;
  return p;
}

std::vector<StateId> goalStates(const GridWorld& world, const TaskSpec& task) {
  std::vector<StateId> goal;
  for (const Cell& c : task.goal)
    if (world.stateOf(c) >= 0) goal.push_back(world.stateOf(c));
  return goal;
}

Belief priorBelief(const GridWorld& world) {
  std::vector<double> p;
  for (int i = 0; i < world.numUncertain(); ++i) p.push_back(world.priorBlocked(i));
  return productBelief(p);
}

SynthesisOptions synthesisOptions(const PlannerParams& planner) {
  SynthesisOptions o;
  o.max_belief_points = planner.max_belief_points;
  return o;
}

TaskPolicyPtr synthesizeTaskPolicy(const Momdp& m, const GridWorld& world, const TaskSpec& task,
                                   const Belief& initial, const std::vector<StateId>& starts,
                                   const SynthesisOptions& options) {
  return synthesizePolicy(m, goalStates(world, task), task.horizon(), initial, starts, options);
}

}  // namespace dtpp
