#pragma once
// Variable node m^i of the max-sum factor graph (paper eq. for q and eq. for m^i*). It only
// consumes r messages and produces q messages and a decision, so a distributed runtime can host it
// in the robot's own process and deliver messages one by one in any order.

#include <optional>
#include <vector>

#include "dtpp/core/allocation/max_sum_messages.hpp"

namespace dtpp {

/// One value k of M^i (other than the empty set) with a unary preference u_i(k) in reward units
/// (u_i(empty) = 0). The preference is a tiny tie-breaking term (see tieBreakPreference); use 0
/// for the plain algorithm.
struct VariableOption {
  TaskId task = 0;
  double preference = 0.0;
};

class VariableNode {
 public:
  /// `options` are the tasks agent `agent` is a candidate for. Throws std::invalid_argument if
  /// task ids repeat or damping is outside [0, 1).
  VariableNode(AgentId agent, std::vector<VariableOption> options, double damping = 0.0);

  AgentId agent() const { return agent_; }
  /// Tasks of M^i in ascending id order.
  std::vector<TaskId> tasks() const;

  /// Stores r_{k -> i}, replacing the previous one from that task. Throws std::invalid_argument
  /// if the message is addressed to another agent or comes from a task not in M^i.
  void receive(const RMessage& message);

  /// q_{i -> k} for every k in M^i, ascending by task id, from the r messages received so far
  /// (missing ones count as zero). With rho_j = r_{j->i}.delta():
  ///   delta q_{i->k} = u_i(k) - max(0, max_{j != k} (u_i(j) + rho_j)),
  /// then damped against the previous output: out = damping * previous + (1 - damping) * new.
  /// Cost O(|M^i|) (the two largest rho are found once).
  std::vector<QMessage> computeMessages();
  /// The same messages appended to `out` (a caller's reused buffer: no allocation once its
  /// capacity suffices).
  void appendMessages(std::vector<QMessage>& out);

  /// Largest |change| of delta() over the messages of the last computeMessages() call.
  double lastChange() const { return last_change_; }

  /// Paper eq. for m^i*: argmax over M^i of u_i(m) + sum_k r_{k->i}(m). Ties go to the empty set
  /// first, then to the lower task id.
  std::optional<TaskId> decide() const;

  /// Forgets every received and sent message.
  void reset();

 private:
  AgentId agent_;
  std::vector<VariableOption> options_;  // ascending by task id
  double damping_;
  std::vector<double> rho_;      // r_{k->i}.delta() per option
  std::vector<double> q_delta_;  // last sent q delta per option
  double last_change_ = 0.0;

  int optionIndex(TaskId task) const;
};

}  // namespace dtpp
