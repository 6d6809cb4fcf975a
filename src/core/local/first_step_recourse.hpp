#pragma once
// Optional refinement of loc_res: the first joint action is valued with re-planning after its
// outcome is seen, V(a_0) = r(a_0) + sum_o P(o | a_0) W(o), where W(o) is the open-loop loc_res
// optimum over the remaining T - 1 steps from the realized joint state o (belief still fixed).
// Open-loop plans cannot express "enter the cell once its occupant has left" under a model with
// move failures (the occupant might still be there with positive probability), so the paper's
// make-room manoeuvre needs this one level of recourse. V(a_0) >= the open-loop value of any plan
// starting with a_0, so the open-loop optimum is a valid lower bound.

#include <functional>
#include <vector>

#include "robot_tree.hpp"

namespace dtpp {
namespace detail {

struct RecourseSettings {
  double tie_tolerance = 1e-9;
  int fallback_passes = 4;
  double constant = 0.0;  ///< Root terminals of the main trees (tolerance scale only).
};

struct RecourseSolution {
  bool valid = false;                  ///< A first action was evaluated.
  std::vector<ActionId> first;         ///< First action per tree.
  std::vector<ActionId> continuation;  ///< (T - 1) * n: the plan after the likeliest outcome.
  double value = 0.0;                  ///< V(first), constants excluded.
  bool complete = false;               ///< Enumeration and every W(o) finished exactly.
  long outcomes = 0;                   ///< Distinct W(o) solved.
};

/// Tree of robot i (index into trees) rooted at local state x, lookahead T - 1, terminal depth
/// one less than the main tree's (none if that was 0).
using SubtreeFunction = std::function<const RobotTree&(int robot, int local_state)>;

/// `lower_bound` is the open-loop optimum (constants excluded): first actions that cannot reach
/// it are not evaluated. Steps of every sub-search count against `budget`.
RecourseSolution solveFirstStepRecourse(const std::vector<const RobotTree*>& trees, int lookahead,
                                        const SubtreeFunction& subtree, double lower_bound,
                                        const RecourseSettings& settings, long& steps, long budget);

}  // namespace detail
}  // namespace dtpp
