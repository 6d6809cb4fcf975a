#pragma once
// Max-sum (paper eqs. for q and r, Algorithm "Task Allocation with max-sum") run by one robot of a
// decentralized team. The robot hosts its own variable node and the factor nodes of the tasks for
// which it is the lowest-id candidate; q and r messages go only to the robots that host the other
// end of an edge. The rounds follow MaxSumSolver's schedule exactly (all q, then all r, per
// iteration), so the team's result is bit-identical to the in-process solver. Each round's batch
// also carries the sender's "changed" flag and its latest decision (one task id): that small
// broadcast is what lets every robot agree on termination and on the anytime choice.

#include <functional>
#include <map>
#include <optional>
#include <vector>

#include "dtpp/core/allocation/factor_graph.hpp"
#include "dtpp/core/allocation/max_sum_solver.hpp"

namespace dtpp {

enum class MaxSumPhase { kQ = 0, kR = 1, kDecision = 2 };

/// What one robot sends in one round.
struct MaxSumRound {
  MaxSumPhase phase = MaxSumPhase::kQ;
  int iteration = 1;
  bool changed = false;
  std::optional<TaskId> decision;  ///< kQ: after the previous iteration; kDecision: final
  std::vector<QMessage> q;         ///< kQ only: this robot's variable to factor hosts
  std::vector<RMessage> r;         ///< kR only: this robot's factors to variables
};

/// Publishes `mine` and returns every member's batch of the same round (mine included). The
/// caller implements delivery, re-sends and time-outs; it may throw to abort.
using MaxSumExchange = std::function<std::map<AgentId, MaxSumRound>(const MaxSumRound& mine)>;

/// Robot hosting factor k: its lowest-id candidate, or nullopt for a task without candidates.
std::optional<AgentId> factorHost(const FactorGraph& graph, int k);

/// Runs max-sum as robot `self` (an agent of the graph). Returns the same AllocationResult as
/// MaxSumSolver(params).solve(graph) on every robot.
AllocationResult runDistributedMaxSum(const FactorGraph& graph, AgentId self,
                                      const MaxSumParams& params, const MaxSumExchange& exchange);

}  // namespace dtpp
