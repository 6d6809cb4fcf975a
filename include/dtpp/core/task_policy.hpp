#pragma once
// The result of quantitative policy synthesis for one task (paper eq. for pi*, V_J and V_G).
// A policy is indexed by the number of steps to go h = tf - t, which is all that matters for a
// time-invariant model: the same policy serves every task with the same goal set and h <= horizon.

#include <memory>
#include <vector>

#include "dtpp/core/belief.hpp"
#include "dtpp/core/types.hpp"

namespace dtpp {

/// Values and action of the synthesized policy at one (t, s, b).
struct PolicyValue {
  double reach_probability = 0.0;  ///< V_G(t, s, b): probability of reaching G by tf, in [0, 1].
  double value_cost = 0.0;         ///< V_J(t, s, b): expected *negative* cost to go (<= 0).
  ActionId action = 0;             ///< pi(t, s, b).
};

class TaskPolicy {
 public:
  virtual ~TaskPolicy() = default;
  /// Largest number of steps to go this policy was synthesized for.
  virtual int horizon() const = 0;
  /// Values at `steps_to_go` in [0, horizon()] (throws std::out_of_range otherwise). In a goal
  /// state the values are (1, 0, IDLE): reaching counts at any time, and IDLE costs nothing.
  virtual PolicyValue evaluate(int steps_to_go, StateId s, const Belief& b) const = 0;
  /// Whether s is in G in every environment.
  virtual bool isGoal(StateId s) const = 0;
  /// Whether (s, e) is in G (an uncertain goal is a goal only in some environments).
  virtual bool isGoalIn(StateId s, EnvId /*e*/) const { return isGoal(s); }
};

using TaskPolicyPtr = std::shared_ptr<const TaskPolicy>;

}  // namespace dtpp
