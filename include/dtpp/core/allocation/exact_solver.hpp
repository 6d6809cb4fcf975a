#pragma once
// Exact reference solver for eq. (task_assignment): depth-first branch and bound over the agents'
// commitments (agents ascending by id; per agent: none first, then tasks ascending by id),
// seeded with the greedy allocation. The bound of a node relaxes "one task per agent" with the
// Lagrangian multipliers of dual_bound.hpp: each factor takes its best value of
// F_k(S) - sum_{i in S} lambda_i over the choices of its still-free candidates (precomputed per
// factor, O(2^|J_k|) memory), plus lambda of every free agent. For small and medium instances
// (tests, benchmarks); exponential in the worst case.

#include <cstdint>

#include "dtpp/core/allocation/allocation_result.hpp"
#include "dtpp/core/allocation/factor_graph.hpp"

namespace dtpp {

struct ExactParams {
  std::int64_t max_nodes = 100'000'000;  ///< Search nodes before giving up (status NodeLimit).
  int dual_iterations = 200;  ///< Subgradient steps for the multipliers (0: plain relaxation).
};

class ExactSolver {
 public:
  explicit ExactSolver(ExactParams params = {}) : params_(params) {}
  /// Status Optimal: the objective is within 1e-9 problemScale of the optimum and upper_bound is
  /// set to it; among optimal assignments (within that tolerance) the one with the best sum of
  /// tieBreakPreference is returned, the same tie-breaking max-sum uses (idle before committing,
  /// lower task ids, then lower agent ids). Status NodeLimit: best found, no upper_bound.
  /// Throws like FactorGraph.
  AllocationResult solve(const AllocationProblem& problem) const;
  AllocationResult solve(const FactorGraph& graph) const;

 private:
  ExactParams params_;
};

}  // namespace dtpp
