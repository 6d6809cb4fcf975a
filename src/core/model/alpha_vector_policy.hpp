#pragma once
// The policy both PBVI solvers produce: per (h, s) a set of alpha-vector pairs (alpha_G, alpha_J)
// over E with an action; a belief b takes the pair that maximizes alpha_G . b (within the
// tolerance), then alpha_J . b (paper Appendix A).

#include <Eigen/Core>
#include <algorithm>
#include <atomic>
#include <memory>
#include <stdexcept>
#include <vector>

#include "dtpp/core/synthesis.hpp"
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
/// (Any vector-like type: a row of a score matrix is read in place, without a copy.)
template <typename ReachScores, typename ValueScores>
int selectPair(const AlphaSet& set, const ReachScores& reach_scores,
               const ValueScores& value_scores, double tol, double value_tol) {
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

/// The alpha set of a state that is a goal in some environments: `set` with components (1, 0) in
/// those environments (the plan ends there), identical pairs merged. Adding the same mass to
/// every pair at a belief keeps the lexicographic choice of the backup.
inline AlphaSet withGoalComponents(const AlphaSet& set, const Eigen::VectorXd& goal) {
  AlphaSet out;
  std::vector<Eigen::VectorXd> rs, vs;
  for (int k = 0; k < set.size(); ++k) {
    Eigen::VectorXd r = set.reach.col(k), v = set.value.col(k);
    for (Eigen::Index e = 0; e < goal.size(); ++e)
      if (goal[e] > 0.0) {
        r[e] = 1.0;
        v[e] = 0.0;
      }
    bool duplicate = false;
    for (size_t j = 0; j < rs.size() && !duplicate; ++j)
      duplicate = out.action[j] == set.action[k] && rs[j] == r && vs[j] == v;
    if (duplicate) continue;
    rs.push_back(std::move(r));
    vs.push_back(std::move(v));
    out.action.push_back(set.action[k]);
  }
  out.reach.resize(goal.size(), static_cast<Eigen::Index>(rs.size()));
  out.value.resize(goal.size(), static_cast<Eigen::Index>(rs.size()));
  for (size_t j = 0; j < rs.size(); ++j) {
    out.reach.col(static_cast<Eigen::Index>(j)) = rs[j];
    out.value.col(static_cast<Eigen::Index>(j)) = vs[j];
  }
  return out;
}

/// The constant set of a state from which G is out of reach in h steps: reach 0, IDLE, and the
/// value of h steps of cost `step_cost` (0 for moves; under the time objective every step costs).
inline AlphaSet missedSet(int ne, int h, double step_cost, ActionId idle) {
  AlphaSet set = constantSet(ne, 0.0, idle);
  if (step_cost > 0.0) set.value.setConstant(-h * step_cost);
  return set;
}

class AlphaVectorPolicy : public TaskPolicy {
 public:
  AlphaVectorPolicy(int horizon, int num_states, GoalSet goal, double tol, double value_tol)
      : horizon_(horizon),
        num_states_(num_states),
        goal_(std::move(goal)),
        tol_(tol),
        value_tol_(value_tol),
        sets_(static_cast<size_t>(horizon + 1) * num_states) {}
  int horizon() const override { return horizon_; }
  bool isGoal(StateId s) const override { return goal_.always(s); }
  bool isGoalIn(StateId s, EnvId e) const override {
    return s >= 0 && s < num_states_ && e >= 0 && e < goal_.numEnvs() && goal_.contains(s, e);
  }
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
    const size_t doubles = static_cast<size_t>(set.reach.size() + set.value.size());
    bytes_ += doubles * sizeof(double) + set.action.size() * sizeof(ActionId) + kSetOverhead;
    sets_[static_cast<size_t>(h) * num_states_ + s] =
        std::make_shared<const AlphaSet>(std::move(set));
  }
  void share(int h, StateId s, std::shared_ptr<const AlphaSet> set) {
    sets_[static_cast<size_t>(h) * num_states_ + s] = std::move(set);
  }
  const GoalSet& goal() const { return goal_; }
  /// Bytes held: the (h, s) table and every set stored with put() (shared sets counted once).
  /// Exact up to the allocator's rounding; thread-safe, so that put() may run on many threads.
  std::uint64_t bytes() const { return bytes_ + sets_.size() * sizeof(sets_[0]); }

 private:
  /// The set object, its shared_ptr control block and the three heap blocks' headers.
  static constexpr size_t kSetOverhead = sizeof(AlphaSet) + 16 + 3 * 16;
  std::atomic<std::uint64_t> bytes_{0};
  int horizon_, num_states_;
  GoalSet goal_;
  double tol_, value_tol_;
  std::vector<std::shared_ptr<const AlphaSet>> sets_;
};

/// Throws SynthesisBudgetExceeded when `policy`, complete through step h of `horizon`, holds
/// more than `budget` bytes (0: no limit).
inline void checkPolicyBudget(const AlphaVectorPolicy& policy, std::uint64_t budget, int h,
                              int horizon) {
  if (budget > 0 && policy.bytes() > budget)
    throw SynthesisBudgetExceeded(policy.bytes(), budget, h, horizon);
}

}  // namespace dtpp::detail
