#pragma once
// The exact forward search over joint action sequences of one component (paper Algorithm 3),
// robot by robot within a step, with collision trimming, dominance trimming on equal joint
// distributions and admissible bounds.

#include <vector>

#include "joint_table.hpp"
#include "robot_tree.hpp"

namespace dtpp {
namespace detail {

class JointSearch {
 public:
  /// `trees` in tie-breaking order (robots sorted by id); all share one LocalSpace.
  JointSearch(std::vector<const RobotTree*> trees, int lookahead);

  /// Best plan with value > `incumbent` (the sum of edge rewards, root terminals excluded).
  /// Returns true when the search finished; then found() tells whether it beat the incumbent.
  bool maximize(double incumbent, long& steps, long budget);
  /// Lexicographically first plan (step, robot, action) with value >= threshold. Returns true
  /// when the search finished (with or without such a plan).
  bool firstAtLeast(double threshold, long& steps, long budget);

  bool found() const { return found_; }
  double bestValue() const { return best_; }
  /// actions[k * n + i]: robot i's action at step k of the best (or first) plan.
  const std::vector<ActionId>& bestActions() const { return best_actions_; }
  long jointNodes() const { return joint_nodes_; }

 private:
  void expand(int k, int j, double g, double rest);
  void reset(long& steps, long budget);
  // Expands from every robot's root; false when the budget ran out.
  bool search();

  std::vector<const RobotTree*> trees_;
  int n_, lookahead_, num_actions_;
  JointTable table_;
  std::vector<int> node_;      // node_[k * n + i], k = 0..lookahead
  std::vector<ActionId> act_;  // act_[k * n + i], k < lookahead
  std::vector<ActionId> best_actions_;
  bool lexicographic_ = false;
  double best_ = 0.0, threshold_ = 0.0;
  bool found_ = false, aborted_ = false;
  long* steps_ = nullptr;
  long budget_ = 0;
  long joint_nodes_ = 0;
};

}  // namespace detail
}  // namespace dtpp
