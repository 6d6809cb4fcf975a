#pragma once
// Factor node F_k of the max-sum factor graph (paper eq. for r). It only consumes q messages and
// produces r messages, so a distributed runtime can host it in any process.

#include <cstdint>
#include <vector>

#include "dtpp/core/allocation/factor_table.hpp"
#include "dtpp/core/allocation/max_sum_messages.hpp"

namespace dtpp {

class FactorNode {
 public:
  /// Throws std::invalid_argument if damping is outside [0, 1).
  FactorNode(TaskId task, FactorTable table, double damping = 0.0);

  TaskId task() const { return task_; }
  const FactorTable& table() const { return table_; }

  /// Stores q_{i -> k}, replacing the previous one from that agent. Throws std::invalid_argument
  /// if the message is addressed to another task or comes from a non-candidate.
  void receive(const QMessage& message);

  /// r_{k -> i} for every candidate i, ascending by agent id, from the q messages received so far
  /// (missing ones count as zero). With delta_n = q_{n->k}.delta() and
  /// G(S) = F_k(S) + sum_{n in S} delta_n,
  ///   delta r_{k->i} = max_{S not containing i} [G(S + i) - delta_i] - max_{S not containing i}
  ///   G(S),
  /// then damped like the q messages. Cost O(2^|J_k|): G by one addition per subset, and both
  /// maxima for every i by one pass of pairwise block maxima (2^n + 2^(n-1) + ... steps).
  std::vector<RMessage> computeMessages();
  /// The same messages appended to `out` (a caller's reused buffer: no allocation once its
  /// capacity suffices).
  void appendMessages(std::vector<RMessage>& out);

  /// Largest |change| of delta() over the messages of the last computeMessages() call.
  double lastChange() const { return last_change_; }

  /// F_k when exactly `committed` (candidates of k) chose k. Throws std::invalid_argument for a
  /// non-candidate.
  double value(const std::vector<AgentId>& committed) const;

  /// Forgets every received and sent message.
  void reset();

 private:
  TaskId task_;
  FactorTable table_;
  double damping_;
  std::vector<double> q_delta_;  // per candidate
  std::vector<double> r_delta_;  // last sent, per candidate
  std::vector<double> g_;        // scratch: G over all subsets
  double last_change_ = 0.0;
};

}  // namespace dtpp
