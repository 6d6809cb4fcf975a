#pragma once
// Test-only helpers for the local resolution: a table policy, random models and an independent
// brute-force solver of the loc_res problem (dense distributions, no trees, no bounds, no
// dominance), written from the problem statement in local_resolver.hpp.

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "dtpp/core/belief.hpp"
#include "dtpp/core/local/local_resolver.hpp"
#include "dtpp/core/momdp.hpp"
#include "dtpp/core/task_policy.hpp"

namespace dtpp {
namespace test {

/// A policy given by tables: V(h, s, b) = sum_e b(e) alpha(h, s, e), so that beliefs matter.
class TablePolicy : public TaskPolicy {
 public:
  TablePolicy(int horizon, int num_states, int num_envs, std::vector<bool> goal)
      : horizon_(horizon),
        ns_(num_states),
        ne_(num_envs),
        goal_(std::move(goal)),
        reach_(static_cast<size_t>(horizon + 1) * num_states * num_envs, 0.0),
        value_(reach_.size(), 0.0) {}
  int horizon() const override { return horizon_; }
  bool isGoal(StateId s) const override { return goal_[s]; }
  PolicyValue evaluate(int h, StateId s, const Belief& b) const override {
    if (h < 0 || h > horizon_) throw std::out_of_range("TablePolicy: steps_to_go");
    if (goal_[s]) return {1.0, 0.0, 0};
    PolicyValue v;
    for (int e = 0; e < ne_; ++e) {
      v.reach_probability += b[e] * reach_[at(h, s, e)];
      v.value_cost += b[e] * value_[at(h, s, e)];
    }
    return v;
  }
  void set(int h, StateId s, int e, double reach, double value) {
    reach_[at(h, s, e)] = reach;
    value_[at(h, s, e)] = value;
  }
  size_t at(int h, StateId s, int e) const { return (static_cast<size_t>(h) * ns_ + s) * ne_ + e; }

 private:
  int horizon_, ns_, ne_;
  std::vector<bool> goal_;
  std::vector<double> reach_, value_;
};

/// Random table policy: values in goal states are (1, 0); elsewhere random reach in [0, 1] and
/// value in [-h, 0].
inline TaskPolicyPtr randomPolicy(int horizon, int ns, int ne, int num_goals,
                                  std::mt19937_64& rng) {
  std::uniform_int_distribution<int> pick(0, ns - 1);
  std::vector<bool> goal(ns, false);
  for (int g = 0; g < num_goals; ++g) goal[pick(rng)] = true;
  auto p = std::make_shared<TablePolicy>(horizon, ns, ne, goal);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int h = 0; h <= horizon; ++h)
    for (int s = 0; s < ns; ++s)
      for (int e = 0; e < ne; ++e) p->set(h, s, e, h == 0 ? 0.0 : u(rng), -h * u(rng));
  return p;
}

/// A random MOMDP: each (s, a, e) has 1 to 3 successors among nearby states (so that states are
/// not all adjacent), IDLE keeps the state, costs are random and zero for IDLE.
inline Momdp randomMomdp(int ns, int ne, int na, std::mt19937_64& rng) {
  const ActionId idle = na - 1;
  Momdp m(ns, ne, na, 1, idle);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::uniform_int_distribution<int> count(1, 3), step(-2, 2);
  for (int s = 0; s < ns; ++s)
    for (int a = 0; a < na; ++a)
      for (int e = 0; e < ne; ++e) {
        if (a == idle) {
          m.setStateTransition(s, a, e, {{s, 1.0}});
          continue;
        }
        std::vector<int> succ;
        const int c = count(rng);
        for (int k = 0; k < c; ++k) {
          const int t = std::clamp(s + step(rng), 0, ns - 1);
          if (std::find(succ.begin(), succ.end(), t) == succ.end()) succ.push_back(t);
        }
        std::vector<double> w;
        double sum = 0.0;
        for (size_t k = 0; k < succ.size(); ++k) {
          w.push_back(0.1 + u(rng));
          sum += w.back();
        }
        Distribution d;
        for (size_t k = 0; k < succ.size(); ++k) d.push_back({succ[k], w[k] / sum});
        m.setStateTransition(s, a, e, d);
      }
  for (int s = 0; s < ns; ++s)
    for (int e = 0; e < ne; ++e) {
      m.setEnvTransition(s, e, 0, {{e, 1.0}});
      m.setObservation(s, e, 0, {{0, 1.0}});
    }
  std::vector<double> cost(static_cast<size_t>(ns) * na);
  for (auto& c : cost) c = 0.2 + u(rng);
  m.setCost([cost, na, idle](StateId s, ActionId a, StateId, ObsId) {
    return a == idle ? 0.0 : cost[static_cast<size_t>(s) * na + a];
  });
  m.finalize();
  return m;
}

inline Belief randomBelief(int ne, std::mt19937_64& rng, bool allow_zeros) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Belief b(ne);
  for (int e = 0; e < ne; ++e) b[e] = (allow_zeros && u(rng) < 0.3) ? 0.0 : u(rng);
  if (b.sum() <= 0.0) b[0] = 1.0;
  return b / b.sum();
}

/// Independent evaluation of one joint plan (plan[k][i]) under the loc_res problem.
struct PlanEvaluation {
  bool feasible = true;
  double value = 0.0;
};

class BruteForce {
 public:
  BruteForce(const Momdp& m, const std::vector<LocalRobot>& robots, const Belief& b, int horizon,
             bool all_envs)
      : m_(m), robots_(robots), b_(b), horizon_(horizon), all_envs_(all_envs) {}

  PlanEvaluation evaluate(const std::vector<std::vector<ActionId>>& plan) const {
    const int n = static_cast<int>(robots_.size()), ns = m_.numStates();
    PlanEvaluation out;
    std::vector<std::vector<double>> dist(n, std::vector<double>(ns, 0.0));
    std::vector<std::vector<char>> supp(n, std::vector<char>(ns, 0));
    for (int i = 0; i < n; ++i) {
      dist[i][robots_[i].state] = 1.0;
      supp[i][robots_[i].state] = 1;
      out.value += terminalAt(i, 0, dist[i]);
    }
    for (int k = 0; k < horizon_; ++k) {
      std::vector<std::vector<double>> nd(n, std::vector<double>(ns, 0.0));
      std::vector<std::vector<char>> nsupp(n, std::vector<char>(ns, 0));
      // moves[i][x * ns + y]: x -> y possible for robot i in this step.
      std::vector<std::vector<char>> moves(n, std::vector<char>(static_cast<size_t>(ns) * ns, 0));
      for (int i = 0; i < n; ++i) {
        const ActionId a = plan[k][i];
        for (int x = 0; x < ns; ++x) {
          if (!supp[i][x]) continue;
          for (int e = 0; e < m_.numEnvs(); ++e) {
            const bool possible_env = all_envs_ || b_[e] > 0.0;
            out.value -= dist[i][x] * b_[e] * m_.expectedCost(x, a, e);
            for (const Outcome& o : m_.stateTransition(x, a, e)) {
              if (o.probability <= 0.0) continue;
              nd[i][o.index] += dist[i][x] * b_[e] * o.probability;
              if (possible_env) {
                nsupp[i][o.index] = 1;
                moves[i][static_cast<size_t>(x) * ns + o.index] = 1;
              }
            }
          }
        }
      }
      for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j)
          for (int x = 0; x < ns; ++x) {
            if (nsupp[i][x] && nsupp[j][x]) out.feasible = false;
            for (int y = 0; y < ns; ++y)
              if (x != y && moves[i][static_cast<size_t>(x) * ns + y] &&
                  moves[j][static_cast<size_t>(y) * ns + x])
                out.feasible = false;
          }
      dist.swap(nd);
      supp.swap(nsupp);
      for (int i = 0; i < n; ++i) out.value += terminalAt(i, k + 1, dist[i]);
    }
    return out;
  }

  /// Optimal value and the lexicographically first plan within tol * max(1, |v*|) of it, over
  /// every joint action sequence (robots ordered by id, then steps, as the solver documents).
  struct Optimum {
    double value = -1e300;
    std::vector<std::vector<ActionId>> plan;
    long feasible_plans = 0;
  };
  Optimum solve(double tol) const {
    const int n = static_cast<int>(robots_.size()), na = m_.numActions();
    std::vector<int> by_id(n);
    for (int i = 0; i < n; ++i) by_id[i] = i;
    std::sort(by_id.begin(), by_id.end(),
              [&](int l, int r) { return robots_[l].id < robots_[r].id; });
    const int digits = n * horizon_;
    long total = 1;
    for (int d = 0; d < digits; ++d) total *= na;
    std::vector<double> values(total);
    std::vector<char> feasible(total);
    Optimum best;
    auto decode = [&](long code) {
      std::vector<std::vector<ActionId>> plan(horizon_, std::vector<ActionId>(n));
      for (int d = digits - 1; d >= 0; --d) {
        plan[d / n][by_id[d % n]] = static_cast<ActionId>(code % na);
        code /= na;
      }
      return plan;
    };
    for (long code = 0; code < total; ++code) {
      const PlanEvaluation ev = evaluate(decode(code));
      feasible[code] = ev.feasible;
      values[code] = ev.value;
      if (ev.feasible) {
        ++best.feasible_plans;
        best.value = std::max(best.value, ev.value);
      }
    }
    const double threshold = best.value - tol * std::max(1.0, std::abs(best.value));
    for (long code = 0; code < total; ++code)
      if (feasible[code] && values[code] >= threshold) {
        best.plan = decode(code);
        break;
      }
    return best;
  }

 private:
  double terminalAt(int i, int depth, const std::vector<double>& dist) const {
    const LocalRobot& r = robots_[i];
    if (!r.policy || std::min(horizon_, r.steps_to_go) != depth) return 0.0;
    const int h = r.steps_to_go - depth;
    double v = 0.0;
    for (int x = 0; x < m_.numStates(); ++x)
      if (dist[x] != 0.0) {
        const PolicyValue pv = r.policy->evaluate(h, x, b_);
        v += dist[x] * (pv.value_cost + r.delta_reward * pv.reach_probability);
      }
    return v;
  }

  const Momdp& m_;
  std::vector<LocalRobot> robots_;
  Belief b_;
  int horizon_;
  bool all_envs_;
};

}  // namespace test
}  // namespace dtpp
