#pragma once
// What every allocation solver returns.

#include <optional>
#include <string>

#include "dtpp/core/allocation/allocation_problem.hpp"

namespace dtpp {

enum class AllocationStatus {
  Converged,       ///< Max-sum: messages unchanged within the tolerance.
  IterationLimit,  ///< Max-sum: stopped at max_iterations (the anytime best is returned).
  Optimal,         ///< Exact: proven optimal (within 1e-9 times problemScale).
  NodeLimit,       ///< Exact: search stopped at max_nodes (best found so far, not proven).
  Heuristic,       ///< Greedy: one pass, no guarantee.
};

const char* toString(AllocationStatus status);

struct AllocationResult {
  Assignment assignment;   ///< Every agent of the problem, std::nullopt = not committed.
  double objective = 0.0;  ///< evaluateAssignment(problem, assignment), reward units.
  int iterations = 0;      ///< Max-sum iterations run (0 for the exact and greedy solvers).
  int best_iteration = 0;  ///< Max-sum: iteration whose decision was returned.
  AllocationStatus status = AllocationStatus::Heuristic;
  /// A certified upper bound on the optimum where the solver has one (exact: the optimum;
  /// bounded max-sum: Rogers et al.'s bound).
  std::optional<double> upper_bound;

  /// True unless the solver stopped on a limit (IterationLimit, NodeLimit).
  bool converged() const {
    return status != AllocationStatus::IterationLimit && status != AllocationStatus::NodeLimit;
  }
};

}  // namespace dtpp
