#pragma once
// Fills a GridSceneState from a scenario and a trace record (or from the scenario alone, for its
// initial state). Positions are cell centres; a robot faces the direction of its next move (the
// record's `next_action`, else the action in the following record), else of its last move, else
// +x; its planned next cell is the target of that next action.

#include "dtpp/core/scenario.hpp"
#include "dtpp/render/grid_scene.hpp"
#include "dtpp/render/trace_reader.hpp"

namespace dtpp {

/// State at trace.records[index]. Throws InputError naming the trace file and line, the field
/// and the value when the trace does not fit the scenario (unknown robot id, cell outside the
/// grid, wrong number of beliefs, belief outside [0, 1], unknown action).
GridSceneState sceneStateFromTrace(const Scenario& scenario, const Trace& trace, size_t index);

/// State at t = 0 from the scenario alone: robots at their starts, the listed tasks alive at 0,
/// beliefs equal to the priors, no commitments.
GridSceneState initialSceneState(const Scenario& scenario);

}  // namespace dtpp
