#pragma once
// Max-sum run by one robot of a decentralized team: its MaxSumAgent (core/allocation) over the
// team's exchange. The agent is the one MaxSumSolver runs in-process for every agent, so the
// team's result is bit-identical to the in-process solver by construction. (The runtime drives
// the agent itself, round by round, so that a change of the member set can end the run.)

#include <functional>
#include <map>

#include "dtpp/core/allocation/max_sum_agent.hpp"

namespace dtpp {

/// Publishes `mine` and returns every member's batch of the same round (mine included). The
/// caller implements delivery, re-sends and time-outs.
using MaxSumExchange = std::function<std::map<AgentId, MaxSumRound>(const MaxSumRound& mine)>;

/// Runs max-sum as robot `self` (an agent of the graph). Returns the same AllocationResult as
/// MaxSumSolver(params).solve(graph) on every robot.
AllocationResult runDistributedMaxSum(const FactorGraph& graph, AgentId self,
                                      const MaxSumParams& params, const MaxSumExchange& exchange);

}  // namespace dtpp
