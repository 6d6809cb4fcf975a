#pragma once
// Exact solver of the quantitative MOMDP problem by recursion over the belief tree, written
// independently of the library's solvers (it reads only the raw model distributions). Memoized on
// (steps to go, state, belief rounded to 1e-10); practical for 1-3 uncertain cells and short
// horizons. Used by tests and the benchmark as ground truth for PBVI.
//
// Uncertain goals: G is a set of (s, e) pairs; at (h, s, b) the mass of the environments in which
// s is a goal is reached (value (1, 0)), the rest goes on from b conditioned on the others.

#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "dtpp/core/momdp.hpp"

namespace dtpp::test {

class ExactBeliefTree {
 public:
  ExactBeliefTree(const Momdp& m, const std::vector<bool>& goal, double tol = 1e-9)
      : m_(m), tol_(tol) {
    for (bool g : goal) goal_.push_back(std::vector<bool>(m.numEnvs(), g));
  }
  /// `goal[s][e]`: (s, e) in G. `time_cost` >= 0: every step costs that much, IDLE included (the
  /// time objective), instead of the model's J.
  ExactBeliefTree(const Momdp& m, std::vector<std::vector<bool>> goal, double tol, double time_cost)
      : m_(m), goal_(std::move(goal)), tol_(tol), time_cost_(time_cost) {}

  /// (V_G, V_J) at (h steps to go, s, b).
  std::pair<double, double> value(int h, StateId s, const std::vector<double>& b) {
    double reached = 0.0;
    bool all = true;
    for (EnvId e = 0; e < m_.numEnvs(); ++e) {
      if (goal_[s][e]) reached += b[e];
      all = all && (goal_[s][e] || b[e] == 0.0);
    }
    if (all) return {1.0, 0.0};
    if (reached > 0.0) {
      std::vector<double> rest(b);
      for (EnvId e = 0; e < m_.numEnvs(); ++e) rest[e] = goal_[s][e] ? 0.0 : b[e] / (1.0 - reached);
      const auto [g, j] = value(h, s, rest);
      return {reached + (1.0 - reached) * g, (1.0 - reached) * j};
    }
    if (h == 0) return {0.0, 0.0};
    Key key{h, s, {}};
    for (double x : b) key.belief.push_back(std::llround(x * 1e10));
    auto it = memo_.find(key);
    if (it != memo_.end()) return it->second;
    std::vector<std::pair<double, double>> q;
    for (ActionId a = 0; a < m_.numActions(); ++a) q.push_back(actionValue(h, s, a, b));
    double best_g = q[0].first;
    for (const auto& x : q) best_g = std::max(best_g, x.first);
    std::pair<double, double> best{-1.0, 0.0};
    for (const auto& x : q)
      if (x.first >= best_g - tol_ && (best.first < 0.0 || x.second > best.second)) best = x;
    memo_[key] = best;
    return best;
  }
  size_t memoSize() const { return memo_.size(); }

 private:
  struct Key {
    int h;
    StateId s;
    std::vector<long long> belief;
    bool operator<(const Key& o) const {
      if (h != o.h) return h < o.h;
      if (s != o.s) return s < o.s;
      return belief < o.belief;
    }
  };

  std::pair<double, double> actionValue(int h, StateId s, ActionId a,
                                        const std::vector<double>& b) {
    const int ne = m_.numEnvs(), no = m_.numObservations();
    // Joint weight of (s', e', o) under b.
    std::map<StateId, std::vector<double>> joint;  // s' -> [e' * no + o]
    double cost = 0.0;
    for (EnvId e = 0; e < ne; ++e) {
      if (b[e] == 0.0) continue;
      for (const Outcome& sn : m_.stateTransition(s, a, e))
        for (const Outcome& en : m_.envTransition(s, e, a))
          for (const Outcome& o : m_.observation(sn.index, en.index, a)) {
            const double w = b[e] * sn.probability * en.probability * o.probability;
            auto& row = joint[sn.index];
            row.resize(static_cast<size_t>(ne) * no, 0.0);
            row[static_cast<size_t>(en.index) * no + o.index] += w;
            cost += w * (time_cost_ >= 0.0 ? time_cost_ : m_.cost(s, a, sn.index, o.index));
          }
    }
    double g = 0.0, j = -cost;
    for (const auto& [sn, row] : joint)
      for (ObsId o = 0; o < no; ++o) {
        std::vector<double> post(ne, 0.0);
        double p = 0.0;
        for (EnvId e = 0; e < ne; ++e) {
          post[e] = row[static_cast<size_t>(e) * no + o];
          p += post[e];
        }
        if (p <= 0.0) continue;
        for (double& x : post) x /= p;
        const auto [vg, vj] = value(h - 1, sn, post);
        g += p * vg;
        j += p * vj;
      }
    return {g, j};
  }

  const Momdp& m_;
  std::vector<std::vector<bool>> goal_;
  double tol_;
  double time_cost_ = -1.0;
  std::map<Key, std::pair<double, double>> memo_;
};

}  // namespace dtpp::test
