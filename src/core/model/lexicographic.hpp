#pragma once
// Lexicographic choice of the MOMDP solvers and policies: maximize the reach probability up to a
// tolerance, then the negative cost up to a (much smaller) tolerance; the lowest index among what
// is left. The value tolerance makes ties of symmetric paths (equal values up to rounding) go to
// the lowest index whatever the summation order, so solvers that add in different orders agree.

#include <cstddef>

namespace dtpp::detail {

/// Index in [0, n): among the i with reach(i) >= max reach - tol, the lowest one whose value is
/// >= their max value - value_tol.
template <typename ReachFn, typename ValueFn>
int lexicographicArgmax(int n, double tol, double value_tol, ReachFn reach, ValueFn value) {
  double best_reach = reach(0);
  for (int i = 1; i < n; ++i)
    if (reach(i) > best_reach) best_reach = reach(i);
  double best_value = 0.0;
  bool any = false;
  for (int i = 0; i < n; ++i) {
    if (reach(i) < best_reach - tol) continue;
    const double v = value(i);
    if (!any || v > best_value) best_value = v;
    any = true;
  }
  for (int i = 0; i < n; ++i)
    if (reach(i) >= best_reach - tol && value(i) >= best_value - value_tol) return i;
  return 0;
}

}  // namespace dtpp::detail

namespace dtpp::detail {

/// The index lexicographicArgmax picks at *every* non-negative weight w over E (scores
/// reach(i) . w, value(i) . w, tolerances tol * sum(w), value_tol * sum(w)) when the vectors alone
/// decide it, else -1. A sufficient test on componentwise differences, with a margin far above
/// rounding, so that the answer is the one a per-weight evaluation gives; used to skip those.
template <typename ReachFn, typename ValueFn>
int dominantIndex(int n, double tol, double value_tol, ReachFn reach, ValueFn value) {
  constexpr double kMargin = 1e-12;
  // x stays a candidate (and within value_tol of the best) next to y at every weight.
  auto keeps = [&](int x, int y) {
    return (reach(x) == reach(y) || (reach(x) - reach(y)).minCoeff() >= -tol + kMargin) &&
           (value(x) == value(y) || (value(x) - value(y)).minCoeff() >= -value_tol + kMargin);
  };
  auto never_candidate = [&](int y) {
    for (int z = 0; z < n; ++z)
      if (z != y && (reach(z) - reach(y)).minCoeff() > tol + kMargin) return true;
    return false;
  };
  for (int x = 0; x < n; ++x) {
    bool ok = true;
    for (int y = 0; y < n && ok; ++y) {
      if (y == x || never_candidate(y)) continue;
      // A lower index y must fall out of the value tie everywhere.
      ok = keeps(x, y) && (y > x || (value(x) - value(y)).minCoeff() > value_tol + kMargin);
    }
    if (ok) return x;
  }
  return -1;
}

}  // namespace dtpp::detail
