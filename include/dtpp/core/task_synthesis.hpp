#pragma once
// Glue between scenarios and the solvers: goal states of a task, the prior belief, and the
// synthesized policy of a task from its candidates' start cells.

#include <vector>

#include "dtpp/core/scenario.hpp"
#include "dtpp/core/synthesis.hpp"

namespace dtpp {

/// States of the task's certain goal cells.
std::vector<StateId> goalStates(const GridWorld& world, const TaskSpec& task);
/// The task's goal set over (state, environment) of `m` (built from `world`): its certain goal
/// cells in every environment, each goal candidate's cell where the candidate's bit is set.
/// Throws ModelError on a candidate index out of range.
GoalSet taskGoalSet(const Momdp& m, const GridWorld& world, const TaskSpec& task);
/// Product prior over the scenario's environment components: uncertain cells blocked, then goal
/// candidates real.
Belief priorBelief(const GridWorld& world);
/// SynthesisOptions from the scenario's planner section.
SynthesisOptions synthesisOptions(const PlannerParams& planner);
/// Policy of `task` over horizon tf - t0, with PBVI belief points reachable from `starts`, for
/// the task's goal set and secondary objective (which overrides options.secondary).
TaskPolicyPtr synthesizeTaskPolicy(const Momdp& m, const GridWorld& world, const TaskSpec& task,
                                   const Belief& initial, const std::vector<StateId>& starts,
                                   const SynthesisOptions& options);

}  // namespace dtpp
