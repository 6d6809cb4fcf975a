#pragma once
// The two PBVI implementations behind synthesizeMomdpPolicy (see PbviAlgorithm). Arguments are
// already validated by the caller.

#include <vector>

#include "dtpp/core/synthesis.hpp"

namespace dtpp::detail {

TaskPolicyPtr referencePbvi(const Momdp& m, const GoalSet& goal, int horizon, const Belief& initial,
                            const std::vector<StateId>& start_states,
                            const SynthesisOptions& options);

TaskPolicyPtr factoredPbvi(const Momdp& m, const GoalSet& goal, int horizon, const Belief& initial,
                           const std::vector<StateId>& start_states,
                           const SynthesisOptions& options);

}  // namespace dtpp::detail
