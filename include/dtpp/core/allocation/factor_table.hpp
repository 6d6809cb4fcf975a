#pragma once
// The value table of one factor F_k (paper Algorithm 2, lines 2-6): F_k depends only on *which*
// candidates committed to task k, so it is a table over the 2^|J_k| subsets of J_k.

#include <cstdint>
#include <vector>

#include "dtpp/core/allocation/allocation_problem.hpp"

namespace dtpp {

class FactorTable {
 public:
  /// Largest |J_k| a table accepts (2^16 doubles = 512 KiB). Prune larger candidate sets first.
  static constexpr int kMaxCandidates = 16;

  FactorTable() = default;
  /// `values[mask]` is F_k when exactly the candidates whose bit is set in `mask` commit (bit j
  /// is `candidates[j]`). Throws std::invalid_argument if candidates are not strictly
  /// ascending, more than kMaxCandidates, or values.size() != 2^candidates.size().
  FactorTable(std::vector<AgentId> candidates, std::vector<double> values);

  /// Paper eq. for E[R]: values[S] = sum_i r_{i + c} P_c^S[i] + sum_{j in S} V_J(j), with
  /// c = |task.arrived| and P_c^S the Poisson-binomial arrival distribution of S. Built by a
  /// depth-first walk over subsets (one convolution per node): O(|J_k| 2^|J_k|).
  /// Requires task.candidates ascending by agent (canonical form); throws std::invalid_argument
  /// otherwise or if |J_k| > kMaxCandidates.
  static FactorTable fromTask(const AllocationTask& task);

  int size() const { return static_cast<int>(candidates_.size()); }
  const std::vector<AgentId>& candidates() const { return candidates_; }
  const std::vector<double>& values() const { return values_; }
  double value(std::uint32_t mask) const { return values_[mask]; }
  /// Bit index of `agent`, or -1 if it is not a candidate.
  int indexOf(AgentId agent) const;
  /// Mask of the given committed agents; throws std::invalid_argument for a non-candidate.
  std::uint32_t maskOf(const std::vector<AgentId>& committed) const;

 private:
  std::vector<AgentId> candidates_;
  std::vector<double> values_ = {0.0};
};

}  // namespace dtpp
