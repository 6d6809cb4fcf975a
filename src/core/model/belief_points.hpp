#pragma once
// Belief points for point-based value iteration: the simplex corners, the initial belief and the
// beliefs reachable from it (breadth first over (a, s', o)), merged when closer than a tolerance.

#include <Eigen/Core>
#include <vector>

#include "dtpp/core/belief.hpp"
#include "dtpp/core/momdp.hpp"

namespace dtpp::detail {

/// Returns a (points x |E|) matrix, one belief per row, at most max_points rows (but always all
/// |E| corners and `initial`). `observations`, when given, lists per state s' the observations to
/// try (one per class of proportional likelihood columns: the others give the same posterior, so
/// the result is the same as trying all of them); empty: every observation.
Eigen::MatrixXd collectBeliefPoints(const Momdp& m, const Belief& initial,
                                    const std::vector<StateId>& start_states, int depth,
                                    int max_points, double merge_distance,
                                    const std::vector<std::vector<ObsId>>& observations = {});

}  // namespace dtpp::detail
