#pragma once
// The shared belief of the team and its sequential update after a step (paper: "the belief gets
// updated sequentially by all the agents after executing their actions"). Per step, in robot-id
// order: condition on every robot's transition (with e_t), predict the cell flips once for the
// team (a cell flips only when no robot is within the guard distance), then condition on every
// robot's observation (with e_{t+1}).

#include <vector>

#include "dtpp/core/belief.hpp"
#include "dtpp/core/grid_world.hpp"

namespace dtpp {

/// One robot's evidence of a step.
struct RobotStepEvidence {
  Cell from;
  ActionId action = grid_action::kIdle;
  Cell to;
  ObsId observation = 0;
};

/// Result of the team update; `consistent` is false if some evidence had probability zero under
/// the model (then that piece of evidence was skipped).
struct TeamBeliefUpdate {
  Belief posterior;
  bool consistent = true;
};

/// `execution_model` is the grid MOMDP with the execution parameters (no move failure).
TeamBeliefUpdate updateTeamBelief(const Momdp& execution_model, const GridWorld& world,
                                  const GridModelParams& params, const Belief& b,
                                  const std::vector<RobotStepEvidence>& evidence);

/// The team prediction alone: b'(e') = sum_e T_team(e, e') b(e).
Belief predictTeamFlips(const GridWorld& world, const GridModelParams& params, const Belief& b,
                        const std::vector<Cell>& acted_from);

}  // namespace dtpp
