#pragma once
// Solves the paper's loc_res problem over open-loop joint sequences for a set of robot trees:
// prioritized fallback first (incumbent, never below all-IDLE), then the exact search, then the
// lexicographic tie-break among optimal plans.

#include <vector>

#include "robot_tree.hpp"

namespace dtpp {
namespace detail {

struct OpenLoopSettings {
  double tie_tolerance = 1e-9;
  int fallback_passes = 4;
  bool tie_break = true;  ///< Run the lexicographic pass (only the value matters otherwise).
  double constant = 0.0;  ///< Root terminals, only used to scale the tolerance.
};

struct OpenLoopSolution {
  std::vector<ActionId> plan;  ///< plan[k * n + i] for trees[i].
  double value = 0.0;          ///< Sum of edge rewards along the plan (constants excluded).
  double idle_value = 0.0;     ///< Same for all-IDLE.
  bool optimal = false;        ///< The exact search finished.
  bool ordered = false;        ///< ...and the tie-break finished too.
  bool from_fallback = true;   ///< The plan is the fallback's.
  long fallback_steps = 0;
  long joint_nodes = 0;
};

/// `steps` is increased by the exact search's steps and is compared with `budget`.
OpenLoopSolution solveOpenLoop(const std::vector<const RobotTree*>& trees, int lookahead,
                               const OpenLoopSettings& settings, long& steps, long budget);

/// Sum of the edge rewards of trees[i] along plan (plan[k * n + i]).
double pathValue(const RobotTree& t, const std::vector<ActionId>& plan, int n, int i);

}  // namespace detail
}  // namespace dtpp
