#include "local_space.hpp"

#include <algorithm>
#include <unordered_map>
#include <utility>

namespace dtpp {
namespace detail {

LocalSpace buildLocalSpace(const Momdp& m, const std::vector<StateId>& starts, const Belief& b,
                           int depth, bool all_envs) {
  LocalSpace sp;
  sp.num_actions = m.numActions();
  std::vector<EnvId> envs;
  for (EnvId e = 0; e < m.numEnvs(); ++e)
    if (all_envs || b[e] > 0.0) envs.push_back(e);

  std::unordered_map<StateId, int> local_of;
  std::vector<int> dist;
  auto discover = [&](StateId s, int d) {
    auto [it, inserted] = local_of.emplace(s, static_cast<int>(sp.global.size()));
    if (inserted) {
      sp.global.push_back(s);
      dist.push_back(d);
    }
    return it->second;
  };
  for (StateId s : starts) discover(s, 0);

  sp.row_begin.push_back(0);
  std::vector<std::pair<int, double>> row;
  // Processing in discovery order keeps the rows in local-index order.
  for (int x = 0; x < sp.size(); ++x) {
    for (ActionId a = 0; a < sp.num_actions; ++a) {
      if (dist[x] < depth) {
        row.clear();
        double cost = 0.0;
        for (EnvId e : envs) {
          const double w = b[e];
          cost += w * m.expectedCost(sp.global[x], a, e);
          for (const Outcome& o : m.stateTransition(sp.global[x], a, e))
            if (o.probability > 0.0)
              row.emplace_back(discover(o.index, dist[x] + 1), w * o.probability);
        }
        std::stable_sort(row.begin(), row.end(),
                         [](const auto& l, const auto& r) { return l.first < r.first; });
        for (size_t k = 0; k < row.size();) {
          const int y = row[k].first;
          double p = 0.0;
          for (; k < row.size() && row[k].first == y; ++k) p += row[k].second;
          sp.succ.push_back(y);
          sp.prob.push_back(p);
        }
        sp.cost.push_back(cost);
      } else {
        sp.cost.push_back(0.0);
      }
      sp.row_begin.push_back(static_cast<int>(sp.succ.size()));
    }
  }
  sp.words = (sp.size() + 63) / 64;
  return sp;
}

}  // namespace detail
}  // namespace dtpp
