#pragma once
// Lexicographic choice shared by the MDP and MOMDP solvers: maximize the reach probability up to a
// tolerance, then the negative cost; remaining ties go to the lowest index (deterministic).

#include <cstddef>

namespace dtpp::detail {

/// Index in [0, n) maximizing (reach(i) within tol, then value(i)); first index on ties.
template <typename ReachFn, typename ValueFn>
int lexicographicArgmax(int n, double tol, ReachFn reach, ValueFn value) {
  double best_reach = reach(0);
  for (int i = 1; i < n; ++i)
    if (reach(i) > best_reach) best_reach = reach(i);
  int best = -1;
  double best_value = 0.0;
  for (int i = 0; i < n; ++i) {
    if (reach(i) < best_reach - tol) continue;
    const double v = value(i);
    if (best < 0 || v > best_value) {
      best = i;
      best_value = v;
    }
  }
  return best;
}

}  // namespace dtpp::detail
