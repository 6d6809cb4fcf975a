#pragma once
// How much memory one task's policy synthesis (paper Section IV: PBVI over the MOMDP, or exact DP
// when there are no uncertain cells) will need, estimated from the scenario's sizes before
// anything is built, so that a tool refuses an input it cannot afford with a clear message instead
// of thrashing and ending in std::bad_alloc. Syntheses run one at a time, so the peak is the
// largest single one.

#include <cstdint>
#include <string>

#include "dtpp/core/scenario.hpp"

namespace dtpp {

struct SynthesisEstimate {
  std::uint64_t bytes = 0;  ///< estimated peak of the largest single synthesis
  int states = 0;           ///< robot states S (free and uncertain cells)
  int envs = 0;             ///< environment states E = 2^N_u
  int horizon = 0;          ///< the longest task horizon tf - t0 (or the generator's maximum)
};

/// Dominant terms: the PBVI model cache (T_e and O as dense E x E matrices per state and
/// action), the MOMDP's outcome lists, and the alpha vectors (E values per belief point, state and
/// step); for N_u = 0 the DP's per-step values. An upper estimate, not a measurement.
SynthesisEstimate estimateSynthesis(const Scenario& scenario);

/// Throws InputError(scenario file, "(synthesis)", "N MiB", ...) when estimateSynthesis exceeds
/// `max_bytes`; the message names `option`, the flag that raises the budget.
void checkSynthesisBudget(const Scenario& scenario, std::uint64_t max_bytes,
                          const std::string& option);

}  // namespace dtpp
