// The reference point-based value iteration (kept as PbviAlgorithm::kReference to compare the
// factored solver against) for the quantitative problem on a MOMDP (paper Appendix A, after
// Pineau et al. 2003 and Isom et al. 2008). Per (h, s) the value is represented by pairs of alpha
// vectors (alpha_G, alpha_J) over E with an action; a belief b takes the pair that maximizes
// alpha_G . b (within the tolerance), then alpha_J . b. Each backup is exact at every belief point.

#include <Eigen/Dense>
#include <algorithm>
#include <stdexcept>

#include "alpha_vector_policy.hpp"
#include "belief_points.hpp"
#include "dtpp/core/error.hpp"
#include "lexicographic.hpp"
#include "pbvi_solvers.hpp"

namespace dtpp {
namespace {

using detail::AlphaSet;
using detail::AlphaVectorPolicy;
using detail::constantSet;
using detail::missedSet;
using detail::selectPair;
using detail::withGoalComponents;

// Model pieces reused across all backups of one solve.
struct ModelCache {
  std::vector<Eigen::MatrixXd> env;   // T_e(s, e, a, e') per (s, a) (or per s)
  std::vector<Eigen::MatrixXd> obs;   // O(s', e', a, o) as E x O per (s', a) (or per s')
  std::vector<Eigen::VectorXd> cost;  // E[J | s, a, e] per (s, a)
  std::vector<std::vector<std::pair<StateId, Eigen::VectorXd>>> next;  // (s', T_s(s,a,.,s'))
};

ModelCache buildCache(const Momdp& m, const SynthesisOptions& options) {
  const int ns = m.numStates(), na = m.numActions(), ne = m.numEnvs(), no = m.numObservations();
  ModelCache c;
  c.env.resize(static_cast<size_t>(ns) * na);
  c.obs.resize(static_cast<size_t>(ns) * na);
  c.cost.resize(static_cast<size_t>(ns) * na);
  c.next.resize(static_cast<size_t>(ns) * na);
  for (StateId s = 0; s < ns; ++s)
    for (ActionId a = 0; a < na; ++a) {
      const size_t i = static_cast<size_t>(s) * na + a;
      const bool share_env = !m.envTransitionDependsOnAction() && a > 0;
      const bool share_obs = !m.observationDependsOnAction() && a > 0;
      if (share_env) {
        c.env[i] = c.env[i - a];
      } else {
        c.env[i] = Eigen::MatrixXd::Zero(ne, ne);
        for (EnvId e = 0; e < ne; ++e)
          for (const Outcome& o : m.envTransition(s, e, a)) c.env[i](e, o.index) += o.probability;
      }
      if (share_obs) {
        c.obs[i] = c.obs[i - a];
      } else {
        c.obs[i] = Eigen::MatrixXd::Zero(ne, no);
        for (EnvId e = 0; e < ne; ++e)
          for (const Outcome& o : m.observation(s, e, a)) c.obs[i](e, o.index) += o.probability;
      }
      c.cost[i].resize(ne);
      std::vector<std::pair<StateId, Eigen::VectorXd>> next;
      for (EnvId e = 0; e < ne; ++e) {
        c.cost[i][e] = stepCost(m, s, a, e, options);
        for (const Outcome& o : m.stateTransition(s, a, e)) {
          auto it = std::find_if(next.begin(), next.end(),
                                 [&](const auto& p) { return p.first == o.index; });
          if (it == next.end()) {
            next.push_back({o.index, Eigen::VectorXd::Zero(ne)});
            it = next.end() - 1;
          }
          it->second[e] += o.probability;
        }
      }
      std::sort(next.begin(), next.end(),
                [](const auto& x, const auto& y) { return x.first < y.first; });
      c.next[i] = std::move(next);
    }
  return c;
}

class Backup {
 public:
  Backup(const Momdp& m, const ModelCache& cache, const Eigen::MatrixXd& points, double tol,
         double value_tol)
      : m_(m), cache_(cache), points_(points), tol_(tol), vtol_(value_tol) {}

  // Backs up state s at steps-to-go h from the sets at h - 1.
  AlphaSet run(const AlphaVectorPolicy& policy, int h, StateId s) const {
    const int na = m_.numActions(), nb = static_cast<int>(points_.rows()), ne = m_.numEnvs();
    std::vector<Eigen::MatrixXd> reach(na, Eigen::MatrixXd::Zero(ne, nb));
    std::vector<Eigen::MatrixXd> value(na, Eigen::MatrixXd::Zero(ne, nb));
    for (ActionId a = 0; a < na; ++a) {
      accumulate(policy, h, s, a, reach[a], value[a]);
      value[a].colwise() -= cache_.cost[static_cast<size_t>(s) * na + a];
    }
    return chooseActions(reach, value);
  }

 private:
  // Sum over (s', o) of the projected best next-step pair for every belief point.
  void accumulate(const AlphaVectorPolicy& policy, int h, StateId s, ActionId a,
                  Eigen::MatrixXd& reach, Eigen::MatrixXd& value) const {
    const size_t i = static_cast<size_t>(s) * m_.numActions() + a;
    const Eigen::MatrixXd& env = cache_.env[i];
    for (const auto& [sn, ts] : cache_.next[i]) {
      const AlphaSet& prev = policy.at(h - 1, sn);
      const Eigen::MatrixXd& obs = cache_.obs[static_cast<size_t>(sn) * m_.numActions() + a];
      for (ObsId o = 0; o < m_.numObservations(); ++o) {
        if (obs.col(o).isZero(0.0)) continue;
        // proj(e, k) = T_s(s,a,e,s') sum_e' T_e(e, e') O(s', e', o) alpha_k(e')
        const Eigen::MatrixXd pr = ts.asDiagonal() * (env * (obs.col(o).asDiagonal() * prev.reach));
        const Eigen::MatrixXd pv = ts.asDiagonal() * (env * (obs.col(o).asDiagonal() * prev.value));
        const Eigen::VectorXd mass_e = ts.cwiseProduct(env * obs.col(o));
        const Eigen::MatrixXd sr = points_ * pr, sv = points_ * pv;  // nb x K
        const Eigen::VectorXd mass = points_ * mass_e;
        for (int b = 0; b < points_.rows(); ++b) {
          int k;
          if (mass[b] > 0.0) {
            k = selectPair(prev, sr.row(b).transpose(), sv.row(b).transpose(), tol_ * mass[b],
                           vtol_ * mass[b]);
          } else {  // branch impossible at b: pick the pair best on average
            k = selectPair(prev, pr.colwise().sum().transpose().eval(),
                           pv.colwise().sum().transpose().eval(), tol_ * mass_e.sum(),
                           vtol_ * mass_e.sum());
          }
          reach.col(b) += pr.col(k);
          value.col(b) += pv.col(k);
        }
      }
    }
  }

  // At each belief point the lexicographically best action; identical pairs are merged.
  AlphaSet chooseActions(const std::vector<Eigen::MatrixXd>& reach,
                         const std::vector<Eigen::MatrixXd>& value) const {
    const int na = static_cast<int>(reach.size()), nb = static_cast<int>(points_.rows());
    std::vector<Eigen::VectorXd> out_r, out_v;
    AlphaSet set;
    for (int b = 0; b < nb; ++b) {
      const Eigen::VectorXd bel = points_.row(b).transpose();
      const int a = detail::lexicographicArgmax(
          na, tol_, vtol_, [&](int x) { return reach[x].col(b).dot(bel); },
          [&](int x) { return value[x].col(b).dot(bel); });
      bool duplicate = false;
      for (size_t k = 0; k < out_r.size() && !duplicate; ++k)
        duplicate =
            set.action[k] == a && out_r[k] == reach[a].col(b) && out_v[k] == value[a].col(b);
      if (duplicate) continue;
      out_r.push_back(reach[a].col(b));
      out_v.push_back(value[a].col(b));
      set.action.push_back(a);
    }
    const int ne = m_.numEnvs(), k = static_cast<int>(out_r.size());
    set.reach.resize(ne, k);
    set.value.resize(ne, k);
    for (int j = 0; j < k; ++j) {
      set.reach.col(j) = out_r[j];
      set.value.col(j) = out_v[j];
    }
    return set;
  }

  const Momdp& m_;
  const ModelCache& cache_;
  const Eigen::MatrixXd& points_;
  double tol_, vtol_;
};

}  // namespace

namespace detail {

TaskPolicyPtr referencePbvi(const Momdp& m, const GoalSet& goal, int horizon, const Belief& initial,
                            const std::vector<StateId>& start_states,
                            const SynthesisOptions& options) {
  const int ns = m.numStates(), ne = m.numEnvs();
  auto policy = std::make_shared<AlphaVectorPolicy>(horizon, ns, goal, options.reach_tolerance,
                                                    options.value_tolerance);
  for (StateId s = 0; s < ns; ++s) {
    AlphaSet set = constantSet(ne, 0.0, m.idleAction());
    set.reach.col(0) = goal.indicator(s);
    policy->put(0, s, std::move(set));
  }
  const Eigen::MatrixXd points = detail::collectBeliefPoints(
      m, initial, start_states, horizon, options.max_belief_points, options.belief_merge_distance);
  const ModelCache cache = buildCache(m, options);
  const Backup backup(m, cache, points, options.reach_tolerance, options.value_tolerance);
  const std::vector<int> dist = goalDistance(m, goal.sometimesMask());
  const double idle_cost = options.secondary == SecondaryObjective::kTime ? options.time_cost : 0.0;
  for (int h = 1; h <= horizon; ++h) {
    for (StateId s = 0; s < ns; ++s) {
      if (goal.always(s))
        policy->put(h, s, constantSet(ne, 1.0, m.idleAction()));
      else if (dist[s] > h)  // G out of reach in h steps under any environment
        policy->put(h, s, missedSet(ne, h, idle_cost, m.idleAction()));
      else if (goal.sometimes(s))
        policy->put(h, s, withGoalComponents(backup.run(*policy, h, s), goal.indicator(s)));
      else
        policy->put(h, s, backup.run(*policy, h, s));
    }
    checkPolicyBudget(*policy, options.max_policy_bytes, h, horizon);
  }
  return policy;
}

}  // namespace detail
}  // namespace dtpp
