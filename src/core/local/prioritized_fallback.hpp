#pragma once
// The bounded fallback of the local resolution: prioritized planning as best-response passes.
// Starting from all-IDLE (collision-free when the robots stand in distinct states), each robot in
// priority order takes its best own sequence that is collision-free against the current plans of
// all the others; a robot only changes its plan for a strictly better one. Every intermediate
// joint plan stays collision-free and the team value never decreases, so the result is never
// worse than all-IDLE. Work: O(passes * n * tree edges * n) conflict checks.

#include <vector>

#include "robot_tree.hpp"

namespace dtpp {
namespace detail {

struct RobotPath {
  std::vector<int> node;         ///< Tree node at depth 0..lookahead.
  std::vector<ActionId> action;  ///< Action at step 0..lookahead-1.
  double value = 0.0;            ///< Sum of the path's edge rewards.
};

/// The all-IDLE path of a tree.
RobotPath idlePath(const RobotTree& tree);

/// Runs the passes over `paths` (initially collision-free, e.g. all-IDLE) in `priority` order.
/// `min_gain` is the least improvement that counts. Returns the number of robot actions tried.
long improvePaths(const std::vector<const RobotTree*>& trees, const std::vector<int>& priority,
                  int passes, double min_gain, std::vector<RobotPath>& paths);

}  // namespace detail
}  // namespace dtpp
