#pragma once
// One-step collision check of a joint action from known states: the safety condition the local
// resolution guarantees (paper Section IV, constraint P(s^i = s^j) = 0, extended to swaps).
// Meant for run-time assertions in the team loop and for tools; the solver has its own, faster
// check over distributions.

#include <optional>
#include <vector>

#include "dtpp/core/belief.hpp"
#include "dtpp/core/momdp.hpp"
#include "dtpp/core/types.hpp"

namespace dtpp {

enum class ConflictKind {
  kSameState,  ///< Two robots can be in the same state at the same time.
  kSwap,       ///< Two robots can exchange their states in one step.
};

struct StepConflict {
  int first = 0;   ///< Index of the first robot (first < second).
  int second = 0;  ///< Index of the second robot.
  ConflictKind kind = ConflictKind::kSameState;
  StateId state = 0;  ///< The shared state (kSameState) or the first robot's current state (kSwap).
};

/// Looks for a possible collision when robot i in states[i] executes actions[i], over every
/// outcome with T_s(s, a, e, s') > 0 and every environment e with belief(e) > 0 (every e when
/// `belief` is null). Robots already sharing a state are a kSameState conflict. Returns the
/// first conflict in (first, second) order, or nothing. Throws std::invalid_argument when the
/// sizes disagree or an id is out of range.
std::optional<StepConflict> findStepConflict(const Momdp& m, const std::vector<StateId>& states,
                                             const std::vector<ActionId>& actions,
                                             const Belief* belief);

}  // namespace dtpp
