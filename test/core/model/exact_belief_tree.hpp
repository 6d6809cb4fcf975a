#pragma once
// Exact solver of the quantitative MOMDP problem by recursion over the belief tree, written
// independently of the library's solvers (it reads only the raw model distributions). Memoized on
// (steps to go, state, belief rounded to 1e-10); practical for 1-3 uncertain cells and short
// horizons. Used by tests and the benchmark as ground truth for PBVI.

#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "dtpp/core/momdp.hpp"

namespace dtpp::test {

class ExactBeliefTree {
 public:
  ExactBeliefTree(const Momdp& m, std::vector<bool> goal, double tol = 1e-9)
      : m_(m), goal_(std::move(goal)), tol_(tol) {}

  /// (V_G, V_J) at (h steps to go, s, b).
  std::pair<double, double> value(int h, StateId s, const std::vector<double>& b) {
    if (goal_[s]) return {1.0, 0.0};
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
            cost += w * m_.cost(s, a, sn.index, o.index);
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
  std::vector<bool> goal_;
  double tol_;
  std::map<Key, std::pair<double, double>> memo_;
};

}  // namespace dtpp::test
