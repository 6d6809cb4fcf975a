#include "joint_search.hpp"

#include <utility>

namespace dtpp {
namespace detail {

JointSearch::JointSearch(std::vector<const RobotTree*> trees, int lookahead)
    : trees_(std::move(trees)),
      n_(static_cast<int>(trees_.size())),
      lookahead_(lookahead),
      num_actions_(trees_.empty() ? 0 : trees_[0]->num_actions),
      table_(n_),
      node_(static_cast<size_t>(lookahead + 1) * n_, 0),
      act_(static_cast<size_t>(lookahead) * n_, 0) {}

void JointSearch::reset(long& steps, long budget) {
  table_.clear();
  steps_ = &steps;
  budget_ = budget;
  found_ = aborted_ = false;
  for (int i = 0; i < n_; ++i) node_[i] = 0;  // every root is node 0 of its tree
}

bool JointSearch::search() {
  double rest = 0.0;
  for (const RobotTree* t : trees_) rest += t->bound[0];
  expand(0, 0, 0.0, rest);
  return !aborted_;
}

bool JointSearch::maximize(double incumbent, long& steps, long budget) {
  reset(steps, budget);
  lexicographic_ = false;
  best_ = incumbent;
  return search();
}

bool JointSearch::firstAtLeast(double threshold, long& steps, long budget) {
  reset(steps, budget);
  lexicographic_ = true;
  threshold_ = threshold;
  return search();
}

// Level (k, j): robots < j have chosen their step-k actions, g holds their rewards, and rest is
// the sum of every robot's bound from where it stands (its child for robots < j).
void JointSearch::expand(int k, int j, double g, double rest) {
  if (j == n_) {
    if (k + 1 == lookahead_) {
      if (lexicographic_ ? g >= threshold_ : g > best_) {
        best_ = g;
        best_actions_ = act_;
        found_ = true;
      }
      return;
    }
    if (!table_.improve(&node_[static_cast<size_t>(k + 1) * n_], g)) return;  // dominated
    ++joint_nodes_;
    expand(k + 1, 0, g, rest);
    return;
  }
  const RobotTree& tr = *trees_[j];
  const int nd = node_[static_cast<size_t>(k) * n_ + j];
  for (int idx = 0; idx < num_actions_; ++idx) {
    const ActionId a =
        lexicographic_ ? idx : tr.order[static_cast<size_t>(nd) * num_actions_ + idx];
    const int e = nd * num_actions_ + a;
    const int ch = tr.child[e];
    const double g2 = g + tr.reward[e];
    const double rest2 = rest - tr.bound[nd] + tr.bound[ch];
    const double upper = g2 + rest2;
    if (lexicographic_ ? upper < threshold_ : upper <= best_) continue;
    if (++*steps_ > budget_) {
      aborted_ = true;
      return;
    }
    bool free = true;
    for (int i = 0; i < j && free; ++i) {
      const size_t at = static_cast<size_t>(k) * n_ + i;
      free = !edgesConflict(*trees_[i], node_[at], act_[at], tr, nd, a);
    }
    if (!free) continue;
    node_[static_cast<size_t>(k + 1) * n_ + j] = ch;
    act_[static_cast<size_t>(k) * n_ + j] = a;
    expand(k, j + 1, g2, rest2);
    if (aborted_ || (lexicographic_ && found_)) return;
  }
}

}  // namespace detail
}  // namespace dtpp
