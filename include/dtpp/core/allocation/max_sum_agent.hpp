#pragma once
// Max-sum as one agent runs it (paper eqs. for q and r, Algorithm "Task Allocation with
// max-sum"): the agent hosts its own variable node and the factor nodes of the tasks for which it
// is the lowest-id candidate. It is a round-by-round state machine: publish outgoing(), deliver
// every agent's batch of the same round with receive(), until done(). Per iteration there are
// two rounds (all q, then all r) plus a final decision round. Each batch also carries the sender's
// "changed" flag and its latest decision (one task id): that small broadcast is what lets every
// agent agree on termination and on the anytime choice.
//
// MaxSumSolver runs every agent of the graph over an in-process exchange, and the decentralized
// runtime runs one per robot over the network (runDistributedMaxSum): the same code, so the
// results are bit-identical by construction.

#include <limits>
#include <map>
#include <optional>
#include <vector>

#include "dtpp/core/allocation/allocation_result.hpp"
#include "dtpp/core/allocation/factor_graph.hpp"
#include "dtpp/core/allocation/max_sum_solver.hpp"

namespace dtpp {

enum class MaxSumPhase { kQ = 0, kR = 1, kDecision = 2 };

/// What one agent sends in one round.
struct MaxSumRound {
  MaxSumPhase phase = MaxSumPhase::kQ;
  int iteration = 1;
  bool changed = false;
  std::optional<TaskId> decision;  ///< kQ: after the previous iteration; kDecision: final
  std::vector<QMessage> q;         ///< kQ only: this agent's variable to factor hosts
  std::vector<RMessage> r;         ///< kR only: this agent's factors to variables
};

/// Agent hosting factor k: its lowest-id candidate, or nullopt for a task without candidates.
std::optional<AgentId> factorHost(const FactorGraph& graph, int k);

class MaxSumAgent {
 public:
  /// `self` must be an agent of the graph (std::invalid_argument otherwise); the graph must
  /// outlive the agent. Parameters are validated like MaxSumSolver's.
  MaxSumAgent(const FactorGraph& graph, AgentId self, const MaxSumParams& params);

  /// The batch to publish in the current round.
  const MaxSumRound& outgoing() const { return out_; }
  /// Every agent's batch of the current round (ours included); messages addressed to other
  /// agents are ignored. Moves to the next round.
  void receive(const std::map<AgentId, MaxSumRound>& batches);

  /// The same in parts, for a driver that routes the messages itself (MaxSumSolver): the
  /// round's messages addressed to this agent's nodes, then endRound() with every agent's
  /// "changed" flag or-ed and the decisions by agent index (nullptr: do not track the anytime
  /// choice here; result() is then not meaningful).
  void deliver(const QMessage& q);
  void deliver(const RMessage& r);
  void endRound(bool any_changed, const std::vector<std::optional<TaskId>>* decisions);
  bool done() const { return done_; }
  /// Valid once done(); the same on every agent.
  AllocationResult result() const;
  /// Peer messages dropped because a node rejected them (ProtocolViolation).
  int violations() const { return violations_; }

 private:
  void beginRound(MaxSumPhase phase, std::optional<TaskId> decision);
  void startIteration();
  void record(int iteration, const std::vector<std::optional<TaskId>>* decisions);
  template <typename Node, typename Message>
  void deliverTo(Node& node, const Message& m);

  const FactorGraph& graph_;
  AgentId self_;
  MaxSumParams params_;
  VariableNode variable_;
  // Hosted factors ascending by task id, and their ids (a short sorted list: the lookup of a
  // q message's receiver costs a few comparisons, no map node).
  std::vector<FactorNode> factors_;
  std::vector<TaskId> factor_tasks_;
  MaxSumRound out_;                 // refilled in place each round: its buffers keep their capacity
  std::optional<TaskId> decision_;  // after the last completed iteration
  int iteration_ = 0;
  bool q_changed_ = false;
  bool done_ = false;
  AllocationStatus status_ = AllocationStatus::IterationLimit;
  FactorGraph::Choice choice_;  // scratch of record()
  FactorGraph::Choice best_;    // empty until an iteration is recorded (= every agent idle)
  double best_value_ = -std::numeric_limits<double>::infinity();
  int best_iteration_ = 0;
  int violations_ = 0;
};

}  // namespace dtpp
