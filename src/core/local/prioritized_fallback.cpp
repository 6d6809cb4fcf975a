#include "prioritized_fallback.hpp"

#include <limits>

namespace dtpp {
namespace detail {

RobotPath idlePath(const RobotTree& t) {
  RobotPath p;
  p.node.push_back(0);
  for (int k = 0; k < t.lookahead; ++k) {
    const int e = p.node.back() * t.num_actions + t.idle;
    p.action.push_back(t.idle);
    p.value += t.reward[e];
    p.node.push_back(t.child[e]);
  }
  return p;
}

namespace {

// Depth-first best response of robot `self` against the fixed paths of the others, with the
// same bound and per-node dominance as the joint search.
class BestResponse {
 public:
  BestResponse(const std::vector<const RobotTree*>& trees, const std::vector<RobotPath>& paths,
               int self, double target)
      : trees_(trees),
        paths_(paths),
        self_(self),
        tree_(*trees[self]),
        best_(target),
        memo_(tree_.numNodes(), -std::numeric_limits<double>::infinity()),
        cur_(paths[self]) {}

  bool run() {
    dfs(0, 0, 0.0);
    return found_;
  }
  const RobotPath& best() const { return best_path_; }
  long steps() const { return steps_; }

 private:
  void dfs(int k, int nd, double g) {
    if (k == tree_.lookahead) {
      if (g > best_) {
        best_ = g;
        best_path_ = cur_;
        best_path_.value = g;
        found_ = true;
      }
      return;
    }
    if (g <= memo_[nd]) return;
    memo_[nd] = g;
    const int na = tree_.num_actions;
    for (int idx = 0; idx < na; ++idx) {
      const ActionId a = tree_.order[static_cast<size_t>(nd) * na + idx];
      if (g + tree_.q(nd, a) <= best_) continue;
      ++steps_;
      bool free = true;
      for (size_t j = 0; j < trees_.size() && free; ++j) {
        if (static_cast<int>(j) == self_) continue;
        free = !edgesConflict(tree_, nd, a, *trees_[j], paths_[j].node[k], paths_[j].action[k]);
      }
      if (!free) continue;
      const int e = nd * na + a;
      cur_.node[k + 1] = tree_.child[e];
      cur_.action[k] = a;
      dfs(k + 1, tree_.child[e], g + tree_.reward[e]);
    }
  }

  const std::vector<const RobotTree*>& trees_;
  const std::vector<RobotPath>& paths_;
  int self_;
  const RobotTree& tree_;
  double best_;
  std::vector<double> memo_;
  RobotPath cur_, best_path_;
  bool found_ = false;
  long steps_ = 0;
};

}  // namespace

long improvePaths(const std::vector<const RobotTree*>& trees, const std::vector<int>& priority,
                  int passes, double min_gain, std::vector<RobotPath>& paths) {
  long steps = 0;
  for (int pass = 0; pass < passes; ++pass) {
    bool changed = false;
    for (int i : priority) {
      BestResponse br(trees, paths, i, paths[i].value + min_gain);
      const bool better = br.run();
      steps += br.steps();
      if (better) {
        paths[i] = br.best();
        changed = true;
      }
    }
    if (!changed) break;
  }
  return steps;
}

}  // namespace detail
}  // namespace dtpp
