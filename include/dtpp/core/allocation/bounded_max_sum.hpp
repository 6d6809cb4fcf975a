#pragma once
// Bounded max-sum (Rogers, Farinelli, Stranders, Jennings 2011, "Bounded approximate
// decentralised coordination via the max-sum algorithm", cited in paper Section III): every
// allocation comes with a certified upper bound on the optimum.
//   1. Weight each edge (i, k): w_ik = max over the other candidates' choices of
//      max_{m^i} F_k - min_{m^i} F_k  (= max_S |F_k(S + i) - F_k(S)|).
//   2. Keep a maximum-weight spanning forest (Kruskal, ties by task index then agent index); the
//      other edges C are cut, W = sum of their weights.
//   3. Cut factors forget the cut agents: F~_k(S) = min over the cut agents' choices of F_k.
//      Agent i may no longer choose k through a cut edge (for F~ that equals choosing nothing).
//   4. Max-sum on the forest is exact: x~ = argmax sum_k F~_k. V~ = sum_k F~_k(x~).
//   5. F_k <= F~_k + sum of its cut weights, so  optimum <= V~ + W (+ the tie-break slack), and
//      sum_k F_k(x~) >= V~.
// Also computed, on the same forest (Rollon and Larrosa 2012, "Improved bounded max-sum"): with
// F^_k = max over the cut agents' choices of F_k >= F_k, optimum <= max sum_k F^_k, solved
// exactly by a second forest max-sum with solution x^. The reported bound is the smaller of the
// two, the reported allocation the better (true objective) of x~ and x^.
// Certification assumes the forest max-sum decodes a joint optimum, i.e. the optimum with the
// tie-break preferences added is unique; those preferences exist to make that the generic case.

#include <utility>
#include <vector>

#include "dtpp/core/allocation/allocation_result.hpp"
#include "dtpp/core/allocation/max_sum_solver.hpp"

namespace dtpp {

struct BoundedMaxSumParams {
  /// Tie-break epsilon of the tree solve (see MaxSumParams::tie_break). The tree solve always
  /// runs undamped until converged (at most 2 (agents + tasks) + 2 iterations on a forest).
  double tie_break = 1e-7;
};

struct BoundedMaxSumResult {
  /// objective is the true sum_k F_k of the returned forest solution; upper_bound is
  /// min(rogers_bound, relaxed_bound); iterations counts both forest solves.
  AllocationResult allocation;
  double rogers_bound = 0.0;     ///< V~ + W + slack.
  double relaxed_bound = 0.0;    ///< sum_k F^_k(x^) + slack.
  double tree_value = 0.0;       ///< V~ = sum_k F~_k(x~).
  double removed_weight = 0.0;   ///< W.
  double tie_break_slack = 0.0;  ///< Most the tie-break terms can hide: sum_i max_k |u_i(k)|.
  std::vector<std::pair<TaskId, AgentId>> removed_edges;  ///< C, ascending.
  /// upper_bound / objective when objective > 0, else +infinity (>= 1 always).
  double approximationRatio() const;
};

class BoundedMaxSumSolver {
 public:
  /// Throws std::invalid_argument unless tie_break > 0.
  explicit BoundedMaxSumSolver(BoundedMaxSumParams params = {});
  /// Validates and solves (see FactorGraph for what it throws). Status Converged (IterationLimit
  /// would mean a bug: the forest solve always converges; the bound is then still reported but
  /// not certified).
  BoundedMaxSumResult solve(const AllocationProblem& problem) const;

 private:
  BoundedMaxSumParams params_;
};

}  // namespace dtpp
