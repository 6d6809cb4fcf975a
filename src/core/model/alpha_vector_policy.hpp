#pragma once
// The policy both PBVI solvers produce: per (h, s) a set of alpha-vector pairs (alpha_G, alpha_J)
// over E with an action; a belief b takes the pair that maximizes alpha_G . b (within the
// tolerance), then alpha_J . b (paper Appendix A).

#include <Eigen/Core>
#include <algorithm>
#include <memory>
#include <stdexcept>
#include <vector>

#include "dtpp/core/task_policy.hpp"
#include "lexicographic.hpp"

namespace dtpp::detail {

/// The alpha-vector pairs of one (h, s): column k of reach/value is pair k, taking action[k].
struct AlphaSet {
  Eigen::MatrixXd reach;  // E x K
  Eigen::MatrixXd value;  // E x K
  std::vector<ActionId> action;
  /// The pair chosen at every belief (see dominantIndex), or -1; set by finish().
  int dominant = 0;
  int size() const { return static_cast<int>(action.size()); }
  void finish(double tol, double value_tol) {
    dominant = dominantIndex(
        size(), tol, value_tol, [&](int k) { return reach.col(k); },
        [&](int k) { return value.col(k); });
  }
};

/// Best pair for the score vectors of one belief (or unnormalized weight); tolerances already
/// scaled by the weight's mass.
inline int selectPair(const AlphaSet& set, const Eigen::VectorXd& reach_scores,
                      const Eigen::VectorXd& value_scores, double tol, double value_tol) {
  return lexicographicArgmax(
      set.size(), tol, value_tol, [&](int k) { return reach_scores[k]; },
      [&](int k) { return value_scores[k]; });
}

/// One pair (reach, 0) with action a: goal states, G out of reach, and h = 0.
inline AlphaSet constantSet(int ne, double reach, ActionId a) {
  AlphaSet set;
  set.reach = Eigen::MatrixXd::Constant(ne, 1, reach);
  set.value = Eigen::MatrixXd::Zero(ne, 1);
  set.action = {a};
  return set;
}

class AlphaVectorPolicy : public TaskPolicy {
 public:
  AlphaVectorPolicy(int horizon, int num_states, std::vector<bool> goal, double tol,
                    double value_tol)
      : horizon_(horizon),
        num_states_(num_states),
        goal_(std::move(goal)),
        tol_(tol),
        value_tol_(value_tol),
        sets_(static_cast<size_t>(horizon + 1) * num_states) {}
  int horizon() const override { return horizon_; }
  bool isGoal(StateId s) const override { return goal_[s]; }
  PolicyValue evaluate(int steps_to_go, StateId s, const Belief& b) const override {
    if (steps_to_go < 0 || steps_to_go > horizon_ || s < 0 || s >= num_states_)
      throw std::out_of_range("AlphaVectorPolicy::evaluate: steps_to_go or state out of range");
    const AlphaSet& set = at(steps_to_go, s);
    if (b.size() != set.reach.rows())
      throw std::out_of_range("AlphaVectorPolicy::evaluate: belief has the wrong size");
    const Eigen::VectorXd r = set.reach.transpose() * b;
    const Eigen::VectorXd v = set.value.transpose() * b;
    const int k = selectPair(set, r, v, tol_, value_tol_);
    return {std::clamp(r[k], 0.0, 1.0), std::min(v[k], 0.0), set.action[k]};
  }
  const AlphaSet& at(int h, StateId s) const {
    return *sets_[static_cast<size_t>(h) * num_states_ + s];
  }
  /// Stores the set of (h, s). Sets repeated over many (h, s) (goal states, G out of reach) are
  /// shared: a policy holds (tf + 1) x |S| entries, hundreds of MB on a warehouse map.
  void put(int h, StateId s, AlphaSet set) {
    sets_[static_cast<size_t>(h) * num_states_ + s] =
        std::make_shared<const AlphaSet>(std::move(set));
  }
  void share(int h, StateId s, std::shared_ptr<const AlphaSet> set) {
    sets_[static_cast<size_t>(h) * num_states_ + s] = std::move(set);
  }
  const std::vector<bool>& goal() const { return goal_; }

 private:
  int horizon_, num_states_;
  std::vector<bool> goal_;
  double tol_, value_tol_;
  std::vector<std::shared_ptr<const AlphaSet>> sets_;
};

}  // namespace dtpp::detail
