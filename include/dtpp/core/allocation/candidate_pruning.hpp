#pragma once
// Candidate pruning (paper Section III, after eq. for F_k): agents with little chance of
// completing a task are not candidates for it, and |J_k| is capped so that each factor stays
// small (a factor update costs O(2^|J_k|)). The closed loop calls this before every solve.

#include "dtpp/core/allocation/allocation_problem.hpp"

namespace dtpp {

struct PruningParams {
  /// Agents with V_G <= min_reach are not candidates (default 0: an agent that cannot reach the
  /// goal only costs; with V_J <= 0 dropping it never lowers the optimum).
  double min_reach = 0.0;
  /// Keep at most this many candidates per task (<= 0: no cap). The cap can lower the optimum.
  int max_candidates = 8;
};

struct PruningStats {
  int below_threshold = 0;  ///< Candidates dropped by min_reach.
  int already_arrived = 0;  ///< Candidates dropped because they are in the task's `arrived`.
  int over_cap = 0;         ///< Candidates dropped by max_candidates.
};

/// Returns a copy of `problem` in canonical form (sortProblem) with pruned candidate sets.
/// Per task: drop candidates listed in `arrived` (they already count as certain arrivals), drop
/// those with reach_probability <= min_reach, then keep the max_candidates best by the score
/// V_G (r_max - r_c) + V_J, where c = |arrived| and r_max = max_{n >= c} r_n (the most the agent
/// could add, minus its cost); ties by higher V_G, then lower agent id. Deterministic.
/// Does not validate; `stats` (optional) receives the counts.
AllocationProblem pruneCandidates(const AllocationProblem& problem,
                                  const PruningParams& params = {}, PruningStats* stats = nullptr);

}  // namespace dtpp
