#pragma once
// Greedy sequential baseline: agents in ascending id order each take the task with the best
// marginal gain F_k(S_k + i) - F_k(S_k) given the agents placed before them, or nothing if no gain
// is positive (ties: lower task id). One pass, O(sum_i |M^i|) table look-ups; no guarantee.

#include "dtpp/core/allocation/allocation_result.hpp"
#include "dtpp/core/allocation/factor_graph.hpp"

namespace dtpp {

class GreedySolver {
 public:
  /// Status Heuristic. Throws like FactorGraph.
  AllocationResult solve(const AllocationProblem& problem) const;
  AllocationResult solve(const FactorGraph& graph) const;
};

}  // namespace dtpp
