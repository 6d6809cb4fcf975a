#pragma once
// Synchronous in-process driver for max-sum task allocation (paper Algorithm 2): one MaxSumAgent
// per agent (its variable node and the factor nodes it hosts, max_sum_agent.hpp), every round
// delivered to every agent: per iteration all q messages, then all r messages, then the
// decisions (eq. for m^i*). The decentralized runtime runs the same agents in other processes,
// so it reproduces this driver's result bit for bit by construction.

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
