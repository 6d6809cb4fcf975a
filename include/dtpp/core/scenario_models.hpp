#pragma once
// The two grid MOMDPs of a scenario. Planning uses the configured move failure (paper, Remark in
// Results: it accounts for local resolution holding robots back); execution and the team's belief
// update use the deterministic moves of the real world.

#include "dtpp/core/scenario.hpp"

namespace dtpp {

/// `planning` with move_failure_probability = 0.
GridModelParams executionParams(const GridModelParams& planning);

/// Steps a run of the scenario takes when none are given (dtpp_run, planner_node): the last task
/// deadline `tf` (at least 1), or 100 when the scenario has a task generator.
int defaultSteps(const Scenario& s);

struct ScenarioModels {
  Momdp planning;
  Momdp execution;
  explicit ScenarioModels(const Scenario& s)
      : planning(buildGridMomdp(s.world, s.model)),
        execution(buildGridMomdp(s.world, executionParams(s.model))) {}
};

}  // namespace dtpp
