#include "dtpp/core/synthesis_budget.hpp"

#include <algorithm>

#include "dtpp/core/error.hpp"

namespace dtpp {
namespace {
// One stored alpha set besides its doubles: the set, its shared_ptr, heap headers, the table slot.
constexpr double kSetBytes = 160.0;
}  // namespace

SynthesisEstimate estimateSynthesis(const Scenario& sc) {
  SynthesisEstimate e;
  e.states = sc.world.numStates();
  e.envs = 1 << std::min(sc.world.numUncertain(), 30);
  for (const TaskSpec& t : sc.tasks) e.horizon = std::max(e.horizon, t.tf - t.t0);
  if (sc.task_generator) e.horizon = std::max(e.horizon, sc.task_generator->horizon_max);
  // In doubles, so that no product overflows before the comparison.
  const double s = e.states, env = e.envs, h = e.horizon, actions = 5.0;
  const double points = std::min<double>(sc.planner.max_belief_points, env * s);
  double bytes = 0.0;
  if (sc.world.numUncertain() == 0) {
    bytes = s * actions * 128.0 + h * s * 24.0;  // model, then V_G, V_J and the action per step
  } else {
    // The factored PBVI solver (the default). The alpha vectors are counted at one pair per
    // (h, s), the least a policy holds: the pairs a state needs are known only while it runs, so
    // SynthesisOptions::max_policy_bytes stops a synthesis that outgrows the budget.
    bytes = s * env * env * 16.0                            // observation outcomes per (s, e)
            + s * actions * env * 128.0                     // state transitions, costs
            + s * actions * env * 32.0                      // factored branches and costs
            + std::min(s * actions, env) * env * env * 8.0  // pooled T_e (one per guard pattern)
            + points * env * 8.0                            // belief points
            + h * s * (2.0 * env * 8.0 + kSetBytes);  // one (alpha_G, alpha_J) pair per (h, s)
  }
  e.bytes = bytes >= 1.8e19 ? UINT64_MAX : static_cast<std::uint64_t>(bytes);
  return e;
}

void checkSynthesisBudget(const Scenario& sc, std::uint64_t max_bytes, const std::string& option) {
  const SynthesisEstimate e = estimateSynthesis(sc);
  if (e.bytes <= max_bytes) return;
  const auto mib = [](std::uint64_t b) { return std::to_string(b >> 20) + " MiB"; };
  throw InputError(sc.source_file, "(synthesis)", "at least " + mib(e.bytes),
                   "a policy synthesis for " + std::to_string(e.states) + " states, 2^" +
                       std::to_string(sc.world.numUncertain()) + " environments and horizon " +
                       std::to_string(e.horizon) + " would need more than the budget of " +
                       mib(max_bytes) + " (raise it with " + option +
                       ", or use fewer uncertain cells, a shorter horizon or a smaller grid)");
}

InputError budgetExceededError(const Scenario& sc, const SynthesisBudgetExceeded& e,
                               const std::string& option) {
  return InputError(
      sc.source_file, "(synthesis)", "more than " + std::to_string(e.budget() >> 20) + " MiB",
      std::string("a policy synthesis stopped: ") + e.what() + " (raise it with " + option +
          ", or use fewer uncertain cells, a shorter horizon or a smaller grid)");
}

}  // namespace dtpp
