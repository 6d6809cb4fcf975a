#include "belief_points.hpp"

#include <algorithm>
#include <set>
#include <utility>

namespace dtpp::detail {
namespace {

struct PointSet {
  std::vector<Belief> points;
  double merge;
  // Index of a point within `merge` (max-norm) of b, or -1.
  int find(const Belief& b) const {
    for (size_t i = 0; i < points.size(); ++i)
      if ((points[i] - b).lpNorm<Eigen::Infinity>() <= merge) return static_cast<int>(i);
    return -1;
  }
  int insert(const Belief& b) {
    const int i = find(b);
    if (i >= 0) return i;
    points.push_back(b);
    return static_cast<int>(points.size()) - 1;
  }
};

// Successor states of s under a for any environment with positive belief.
std::vector<StateId> successors(const Momdp& m, const Belief& b, StateId s, ActionId a) {
  std::set<StateId> next;
  for (EnvId e = 0; e < m.numEnvs(); ++e)
    if (b[e] > 0.0)
      for (const Outcome& o : m.stateTransition(s, a, e)) next.insert(o.index);
  return {next.begin(), next.end()};
}

}  // namespace

Eigen::MatrixXd collectBeliefPoints(const Momdp& m, const Belief& initial,
                                    const std::vector<StateId>& start_states, int depth,
                                    int max_points, double merge_distance,
                                    const std::vector<std::vector<ObsId>>& observations) {
  std::vector<ObsId> all_obs(m.numObservations());
  for (ObsId o = 0; o < m.numObservations(); ++o) all_obs[o] = o;
  const int ne = m.numEnvs();
  PointSet set{{}, merge_distance};
  for (EnvId e = 0; e < ne; ++e) set.insert(Belief::Unit(ne, e));
  const int initial_index = set.insert(initial);

  std::vector<StateId> starts = start_states;
  if (starts.empty())
    for (StateId s = 0; s < m.numStates(); ++s) starts.push_back(s);
  std::set<std::pair<StateId, int>> visited;
  std::vector<std::pair<StateId, int>> frontier;
  for (StateId s : starts)
    if (visited.insert({s, initial_index}).second) frontier.push_back({s, initial_index});

  for (int level = 0; level < depth && !frontier.empty(); ++level) {
    std::vector<std::pair<StateId, int>> next_frontier;
    for (const auto& [s, bi] : frontier) {
      if (static_cast<int>(set.points.size()) >= max_points) break;  // nothing new can enter
      const Belief b = set.points[bi];
      for (ActionId a = 0; a < m.numActions(); ++a)
        for (StateId sn : successors(m, b, s, a))
          for (ObsId o : observations.empty() ? all_obs : observations[sn]) {
            const BeliefUpdate u = updateBelief(m, b, s, a, sn, o);
            if (u.likelihood <= 0.0) continue;
            if (set.find(u.posterior) < 0 && static_cast<int>(set.points.size()) >= max_points)
              continue;
            const int ni = set.insert(u.posterior);
            if (visited.insert({sn, ni}).second) next_frontier.push_back({sn, ni});
          }
    }
    frontier.swap(next_frontier);
    if (static_cast<int>(set.points.size()) >= max_points) break;
  }
  Eigen::MatrixXd out(set.points.size(), ne);
  for (size_t i = 0; i < set.points.size(); ++i) out.row(i) = set.points[i].transpose();
  return out;
}

}  // namespace dtpp::detail
