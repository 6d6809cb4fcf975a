#include "dtpp/core/task_synthesis.hpp"

#include <string>

#include "dtpp/core/error.hpp"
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

GoalSet taskGoalSet(const Momdp& m, const GridWorld& world, const TaskSpec& task) {
  GoalSet g(m.numStates(), m.numEnvs());
  for (StateId s : goalStates(world, task)) g.addState(s);
  for (int j : task.goal_candidates) {
    if (j < 0 || j >= world.numGoalCandidates() || world.goalBit(j) >= 30 ||
        (1 << world.goalBit(j)) >= m.numEnvs())
      throw ModelError("task " + std::to_string(task.id) + ": goal candidate out of range");
    const StateId s = world.stateOf(world.goalCandidate(j).cell);
    for (EnvId e = 0; e < m.numEnvs(); ++e)
      if (envBlocked(e, world.goalBit(j))) g.addPair(s, e);
  }
  return g;
}

Belief priorBelief(const GridWorld& world) {
  std::vector<double> p;
  for (int i = 0; i < world.numUncertain(); ++i) p.push_back(world.priorBlocked(i));
  for (int j = 0; j < world.numGoalCandidates(); ++j) p.push_back(world.goalCandidate(j).prior);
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
  if (task.goal_candidates.empty() && task.secondary == options.secondary)
    return synthesizePolicy(m, goalStates(world, task), task.horizon(), initial, starts, options);
  SynthesisOptions o = options;
  o.secondary = task.secondary;
  return synthesizePolicy(m, taskGoalSet(m, world, task), task.horizon(), initial, starts, o);
}

}  // namespace dtpp
