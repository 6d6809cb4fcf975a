#pragma once
// Synchronous in-process driver for max-sum task allocation (paper Algorithm 2). It owns one
// VariableNode per agent and one FactorNode per task and runs them on an explicit schedule:
//   per iteration: every variable node (ascending agent id) computes its q messages, which are
//   delivered; then every factor node (ascending task id) computes its r messages, which are
//   delivered; then every variable node decides (eq. for m^i*).
// Nodes only see messages, so running the same nodes in other processes with the same schedule
// (all q, then all r, per iteration) reproduces this driver's messages bit for bit.

#include "dtpp/core/allocation/allocation_result.hpp"
#include "dtpp/core/allocation/factor_graph.hpp"

namespace dtpp {

struct MaxSumParams {
  int max_iterations = 50;  ///< >= 1.
  double tolerance = 1e-9;  ///< Converged when no message delta changes by more (reward units).
  double damping = 0.0;     ///< In [0, 1): out = damping * previous + (1 - damping) * new.
  bool anytime = true;      ///< Return the best decision seen over all iterations, not the last.
  /// Unary tie-breaking epsilon (reward units), see tieBreakPreference; 0 disables. It makes
  /// symmetric problems' optimum unique; the returned objective can be below the best by at most
  /// 2 * tie_break * (number of agents).
  double tie_break = 1e-7;
};

class MaxSumSolver {
 public:
  /// Throws std::invalid_argument for max_iterations < 1, damping outside [0, 1), negative
  /// tolerance or tie_break.
  explicit MaxSumSolver(MaxSumParams params = {});

  const MaxSumParams& params() const { return params_; }

  /// Validates and solves (see FactorGraph for what it throws). Status Converged or
  /// IterationLimit. With anytime, the returned decision is the first one with the highest
  /// objective over all iterations (objective compared on the factor tables).
  AllocationResult solve(const AllocationProblem& problem) const;
  AllocationResult solve(const FactorGraph& graph) const;

 private:
  MaxSumParams params_;
};

}  // namespace dtpp
