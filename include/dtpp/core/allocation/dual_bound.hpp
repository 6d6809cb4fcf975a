#pragma once
// Lagrangian (dual) upper bound on the optimum of eq. (task_assignment). Relaxing "each agent
// commits to at most one task" with multipliers lambda_i >= 0 splits the problem by factor:
//   U(lambda) = sum_i lambda_i + sum_k max_{S subset of J_k} [F_k(S) - sum_{i in S} lambda_i]
// is >= the optimum for every lambda >= 0 (an agent in one task pays lambda_i once and gets it
// back once; in none it only adds lambda_i >= 0). Minimized by projected subgradient steps
// (Polyak step towards a known lower bound). Used by the exact solver to prune, and by the
// benchmark as a reference when the exact solver cannot finish.

#include <vector>

#include "dtpp/core/allocation/factor_graph.hpp"

namespace dtpp {

struct DualBound {
  double value = 0.0;               ///< min over the iterates of U(lambda) (reward units).
  std::vector<double> multipliers;  ///< lambda at that iterate, per agent index.
};

/// `lower_bound` is the value of any feasible assignment (the Polyak target). Cost per iteration
/// O(sum_k 2^|J_k|). Always a valid bound; more iterations only tighten it.
DualBound lagrangianUpperBound(const FactorGraph& graph, double lower_bound, int iterations = 200);

}  // namespace dtpp
