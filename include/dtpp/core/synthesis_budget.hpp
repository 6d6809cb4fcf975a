#pragma once
// How much memory one task's policy synthesis (paper Section IV: PBVI over the MOMDP, or exact DP
// when there are no uncertain cells) will need, estimated from the scenario's sizes before
// anything is built, so that a tool refuses an input it cannot afford with a clear message instead
// of thrashing and ending in std::bad_alloc. Syntheses run one at a time, so the peak is the
// largest single one.

#include <cstdint>
#include <string>

#include "dtpp/core/error.hpp"
#include "dtpp/core/scenario.hpp"
#include "dtpp/core/synthesis.hpp"

namespace dtpp {

struct SynthesisEstimate {
  std::uint64_t bytes = 0;  ///< estimated peak of the largest single synthesis
  int states = 0;           ///< robot states S (free and uncertain cells)
  int envs = 0;             ///< environment states E = 2^N_u
  int horizon = 0;          ///< the longest task horizon tf - t0 (or the generator's maximum)
};

/// Dominant terms: the MOMDP's outcome lists, the factored solver's model (pooled T_e, branches),
/// the belief points and the alpha vectors at one pair per (h, s); for N_u = 0 the DP's per-step
/// values. The least a synthesis needs: a policy whose states need many pairs is stopped while it
/// runs (SynthesisOptions::max_policy_bytes, set by the tools to the same budget).
SynthesisEstimate estimateSynthesis(const Scenario& scenario);

/// Throws InputError(scenario file, "(synthesis)", "N MiB", ...) when estimateSynthesis exceeds
/// `max_bytes`; the message names `option`, the flag that raises the budget.
void checkSynthesisBudget(const Scenario& scenario, std::uint64_t max_bytes,
                          const std::string& option);

/// The InputError a tool reports when a synthesis stopped at the budget (scenario file,
/// "(synthesis)", the bytes held, the option that raises the budget).
InputError budgetExceededError(const Scenario& scenario, const SynthesisBudgetExceeded& e,
                               const std::string& option);

}  // namespace dtpp
