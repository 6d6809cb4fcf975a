#pragma once
// The states one component can reach within the lookahead, renumbered 0..L-1, with the
// belief-marginal transitions sum_e T_s(x, a, e, .) b(e) and costs sum_e E[J | x, a, e] b(e) that
// the local resolution uses for every robot (paper eq. for loc_res, first constraint).

#include <cstdint>
#include <vector>

#include "dtpp/core/belief.hpp"
#include "dtpp/core/momdp.hpp"

namespace dtpp {
namespace detail {

struct LocalSpace {
  int num_actions = 0;
  int words = 0;                ///< 64-bit words of a support bitset over the local states.
  std::vector<StateId> global;  ///< Local index -> Momdp state.
  /// Row (x, a) = x * num_actions + a covers [row_begin[row], row_begin[row + 1]) of succ/prob.
  /// Rows of states first reached at the full lookahead are empty (never expanded).
  std::vector<int> row_begin;
  std::vector<int> succ;     ///< Possible successors (local), increasing per row.
  std::vector<double> prob;  ///< Their planning probability (0 only through underflow).
  std::vector<double> cost;  ///< Expected cost per row, J units.

  int size() const { return static_cast<int>(global.size()); }
};

/// Breadth-first over possible successors from `starts` (local indices 0..starts.size()-1 in
/// that order) up to `depth` steps. A successor is possible when T_s > 0 under some e with
/// b(e) > 0, or under any e when `all_envs`.
LocalSpace buildLocalSpace(const Momdp& m, const std::vector<StateId>& starts, const Belief& b,
                           int depth, bool all_envs);

}  // namespace detail
}  // namespace dtpp
