#include "first_step_recourse.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "open_loop.hpp"

namespace dtpp {
namespace detail {
namespace {

struct Continuation {
  double value = 0.0;
  std::vector<ActionId> plan;
  bool exact = false;
};

class Recourse {
 public:
  Recourse(const std::vector<const RobotTree*>& trees, int lookahead,
           const SubtreeFunction& subtree, double lower_bound, const RecourseSettings& settings,
           long& steps, long budget)
      : trees_(trees),
        n_(static_cast<int>(trees.size())),
        na_(trees[0]->num_actions),
        lookahead_(lookahead),
        subtree_(subtree),
        settings_(settings),
        steps_(steps),
        budget_(budget),
        best_(lower_bound) {
    // Optimistic value of each robot action: its reward plus the expected bound after it.
    upper_.assign(static_cast<size_t>(n_) * na_, 0.0);
    suffix_.assign(n_ + 1, 0.0);
    for (int i = 0; i < n_; ++i) {
      const RobotTree& t = *trees_[i];
      double best = -std::numeric_limits<double>::infinity();
      for (ActionId a = 0; a < na_; ++a) {
        const int c = t.child[a];
        double u = t.reward[a];
        for (int k = t.dist_begin[c]; k < t.dist_begin[c + 1]; ++k)
          u += t.dist_prob[k] * subtree_(i, t.dist_state[k]).bound[0];
        upper_[static_cast<size_t>(i) * na_ + a] = u;
        best = std::max(best, u);
      }
      suffix_[i] = best;
    }
    for (int i = n_ - 1; i >= 0; --i) suffix_[i] += suffix_[i + 1];
  }

  RecourseSolution run() {
    first_.assign(n_, 0);
    choose(0, 0.0);
    RecourseSolution out;
    out.outcomes = static_cast<long>(cache_.size());
    out.complete = !aborted_ && exact_;
    if (candidates_.empty()) return out;
    double top = -std::numeric_limits<double>::infinity();
    for (const auto& c : candidates_) top = std::max(top, c.second);
    const double threshold = top - tolerance(top);
    for (const auto& c : candidates_)
      if (c.second >= threshold) {
        out.valid = true;
        out.first = c.first;
        out.value = c.second;
        break;
      }
    out.continuation = likeliestContinuation(out.first);
    return out;
  }

 private:
  double tolerance(double v) const {
    return settings_.tie_tolerance * std::max(1.0, std::abs(v + settings_.constant));
  }

  // First actions in lexicographic order (robot, action), collision-free in step 0.
  void choose(int j, double upper_so_far) {
    if (aborted_) return;
    if (j == n_) {
      evaluate();
      return;
    }
    const RobotTree& t = *trees_[j];
    for (ActionId a = 0; a < na_ && !aborted_; ++a) {
      const double u = upper_so_far + upper_[static_cast<size_t>(j) * na_ + a];
      if (u + suffix_[j + 1] < best_ - tolerance(best_)) continue;
      if (++steps_ > budget_) {
        aborted_ = true;
        return;
      }
      bool free = true;
      for (int i = 0; i < j && free; ++i) free = !edgesConflict(*trees_[i], 0, first_[i], t, 0, a);
      if (!free) continue;
      first_[j] = a;
      choose(j + 1, u);
    }
  }

  // V(a_0) = sum of step-0 rewards + E over joint outcomes of W(o). Outcomes are solved from the
  // likeliest on; the first action is dropped as soon as even the bounds of the outcomes left
  // cannot bring it within the tolerance of the best (it could not be chosen).
  void evaluate() {
    double value = 0.0;
    for (int i = 0; i < n_; ++i) value += trees_[i]->reward[first_[i]];
    outcome_.assign(n_, 0);
    probs_.clear();
    states_.clear();
    collect(0, 1.0);
    const int m = static_cast<int>(probs_.size());
    order_.resize(m);
    for (int k = 0; k < m; ++k) order_[k] = k;
    std::stable_sort(order_.begin(), order_.end(),
                     [&](int l, int r) { return probs_[l] > probs_[r]; });
    std::vector<double> upper(m, 0.0);
    double remaining = 0.0;
    for (int k = 0; k < m; ++k) {
      for (int i = 0; i < n_; ++i) upper[k] += subtree_(i, states_[k * n_ + i]).bound[0];
      remaining += probs_[k] * upper[k];
    }
    double expected = 0.0;
    for (int k : order_) {
      if (probs_[k] <= 0.0) continue;
      remaining -= probs_[k] * upper[k];
      const std::vector<int> o(states_.begin() + k * n_, states_.begin() + (k + 1) * n_);
      expected += probs_[k] * continuation(o).value;
      if (aborted_) return;
      if (value + expected + remaining < best_ - tolerance(best_)) return;
    }
    value += expected;
    candidates_.emplace_back(first_, value);
    best_ = std::max(best_, value);
  }

  // Every joint outcome of first_ with its planning probability.
  void collect(int i, double p) {
    if (i == n_) {
      probs_.push_back(p);
      states_.insert(states_.end(), outcome_.begin(), outcome_.end());
      return;
    }
    const RobotTree& t = *trees_[i];
    const int c = t.child[first_[i]];
    for (int k = t.dist_begin[c]; k < t.dist_begin[c + 1]; ++k) {
      outcome_[i] = t.dist_state[k];
      collect(i + 1, p * t.dist_prob[k]);
    }
  }

  const Continuation& continuation(const std::vector<int>& o) {
    auto it = cache_.find(o);
    if (it != cache_.end()) return it->second;
    std::vector<const RobotTree*> sub;
    for (int i = 0; i < n_; ++i) sub.push_back(&subtree_(i, o[i]));
    OpenLoopSettings s;
    s.tie_tolerance = settings_.tie_tolerance;
    s.fallback_passes = settings_.fallback_passes;
    s.tie_break = false;
    const OpenLoopSolution sol = solveOpenLoop(sub, lookahead_ - 1, s, steps_, budget_);
    if (!sol.optimal) exact_ = false;
    if (steps_ >= budget_) aborted_ = true;
    Continuation c{sol.value, sol.plan, sol.optimal};
    return cache_.emplace(o, std::move(c)).first->second;
  }

  std::vector<ActionId> likeliestContinuation(const std::vector<ActionId>& first) {
    std::vector<int> o(n_);
    for (int i = 0; i < n_; ++i) {
      const RobotTree& t = *trees_[i];
      const int c = t.child[first[i]];
      int best = t.dist_begin[c];
      for (int k = t.dist_begin[c]; k < t.dist_begin[c + 1]; ++k)
        if (t.dist_prob[k] > t.dist_prob[best]) best = k;
      o[i] = t.dist_state[best];
    }
    auto it = cache_.find(o);
    return it != cache_.end() ? it->second.plan : std::vector<ActionId>();
  }

  const std::vector<const RobotTree*>& trees_;
  int n_, na_, lookahead_;
  const SubtreeFunction& subtree_;
  RecourseSettings settings_;
  long& steps_;
  long budget_;
  double best_;
  bool aborted_ = false, exact_ = true;
  std::vector<double> upper_, suffix_;
  std::vector<ActionId> first_;
  std::vector<int> outcome_, states_, order_;
  std::vector<double> probs_;
  std::vector<std::pair<std::vector<ActionId>, double>> candidates_;
  std::map<std::vector<int>, Continuation> cache_;
};

}  // namespace

RecourseSolution solveFirstStepRecourse(const std::vector<const RobotTree*>& trees, int lookahead,
                                        const SubtreeFunction& subtree, double lower_bound,
                                        const RecourseSettings& settings, long& steps,
                                        long budget) {
  if (trees.empty() || lookahead < 2) return {};
  return Recourse(trees, lookahead, subtree, lower_bound, settings, steps, budget).run();
}

}  // namespace detail
}  // namespace dtpp
