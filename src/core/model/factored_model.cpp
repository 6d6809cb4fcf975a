#include "factored_model.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <unordered_map>

namespace dtpp::detail {
namespace {

// Stores distinct values once; `key` hashes a value, equality is exact.
template <typename T, typename Hash>
class Pool {
 public:
  Pool(std::vector<T>& items, Hash hash) : items_(items), hash_(hash) {}
  int insert(T value) {
    const size_t h = hash_(value);
    auto& bucket = buckets_[h];
    for (int i : bucket)
      if (equal(items_[i], value)) return i;
    items_.push_back(std::move(value));
    bucket.push_back(static_cast<int>(items_.size()) - 1);
    return bucket.back();
  }

 private:
  static bool equal(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) { return a == b; }
  static bool equal(const std::vector<Eigen::VectorXd>& a, const std::vector<Eigen::VectorXd>& b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i)
      if (a[i] != b[i]) return false;
    return true;
  }
  std::vector<T>& items_;
  Hash hash_;
  std::unordered_map<size_t, std::vector<int>> buckets_;
};

size_t hashDoubles(const double* data, size_t n, size_t seed) {
  for (size_t i = 0; i < n; ++i) seed = seed * 1099511628211ULL ^ std::hash<double>()(data[i]);
  return seed;
}

Eigen::MatrixXd envMatrix(const Momdp& m, StateId s, ActionId a) {
  const int ne = m.numEnvs();
  Eigen::MatrixXd t = Eigen::MatrixXd::Zero(ne, ne);
  for (EnvId e = 0; e < ne; ++e)
    for (const Outcome& o : m.envTransition(s, e, a)) t(e, o.index) += o.probability;
  return t;
}

// Observation groups of (s', a): columns equal after normalization (to 1e-12 of their largest
// entry) share a group whose column is their sum. Groups are ordered by their first observation.
struct ObsGroups {
  std::vector<Eigen::VectorXd> columns;
  std::vector<ObsId> first;
};

ObsGroups observationGroups(const Momdp& m, StateId sn, ActionId a) {
  const int ne = m.numEnvs(), no = m.numObservations();
  Eigen::MatrixXd col = Eigen::MatrixXd::Zero(ne, no);
  for (EnvId e = 0; e < ne; ++e)
    for (const Outcome& o : m.observation(sn, e, a)) col(e, o.index) += o.probability;
  std::vector<Eigen::VectorXd> groups, normalized;
  std::vector<ObsId> first;
  for (ObsId o = 0; o < no; ++o) {
    const double z = col.col(o).sum();
    if (!(z > 0.0)) continue;  // impossible everywhere: contributes nothing
    const Eigen::VectorXd n = col.col(o) / z;
    const double scale = 1e-12 * n.maxCoeff();
    size_t g = 0;
    while (g < groups.size() && (normalized[g] - n).lpNorm<Eigen::Infinity>() > scale) ++g;
    if (g == groups.size()) {
      groups.push_back(col.col(o));
      normalized.push_back(n);
      first.push_back(o);
    } else {
      groups[g] += col.col(o);
    }
  }
  return {groups, first};
}

std::vector<Branch> branchesOf(const Momdp& m, StateId s, ActionId a) {
  const int ne = m.numEnvs();
  std::vector<Branch> out;
  for (EnvId e = 0; e < ne; ++e)
    for (const Outcome& o : m.stateTransition(s, a, e)) {
      auto it =
          std::find_if(out.begin(), out.end(), [&](const Branch& b) { return b.next == o.index; });
      if (it == out.end()) {
        out.push_back({o.index, Eigen::VectorXd::Zero(ne), 0.0});
        it = out.end() - 1;
      }
      it->ts[e] += o.probability;
    }
  std::sort(out.begin(), out.end(),
            [](const Branch& x, const Branch& y) { return x.next < y.next; });
  for (Branch& b : out)
    if ((b.ts.array() == b.ts[0]).all()) b.scale = b.ts[0];
  out.erase(
      std::remove_if(out.begin(), out.end(), [](const Branch& b) { return b.ts.isZero(0.0); }),
      out.end());
  return out;
}

}  // namespace

FactoredModel buildFactoredModel(const Momdp& m) {
  const int ns = m.numStates(), na = m.numActions(), ne = m.numEnvs();
  FactoredModel f;
  f.num_envs = ne;
  f.num_actions = na;
  const size_t n = static_cast<size_t>(ns) * na;
  f.env_of.assign(n, 0);
  f.obs_of.assign(n, 0);
  f.branches.resize(n);
  f.cost.resize(n);
  auto hash_matrix = [](const Eigen::MatrixXd& t) { return hashDoubles(t.data(), t.size(), 17); };
  auto hash_groups = [](const std::vector<Eigen::VectorXd>& g) {
    size_t h = g.size();
    for (const auto& v : g) h = hashDoubles(v.data(), v.size(), h);
    return h;
  };
  Pool<Eigen::MatrixXd, decltype(hash_matrix)> envs(f.env_pool, hash_matrix);
  Pool<std::vector<Eigen::VectorXd>, decltype(hash_groups)> obs(f.obs_pool, hash_groups);
  for (StateId s = 0; s < ns; ++s)
    for (ActionId a = 0; a < na; ++a) {
      const size_t i = f.index(s, a);
      const bool share_env = !m.envTransitionDependsOnAction() && a > 0;
      const bool share_obs = !m.observationDependsOnAction() && a > 0;
      f.env_of[i] = share_env ? f.env_of[i - a] : envs.insert(envMatrix(m, s, a));
      if (share_obs) {
        f.obs_of[i] = f.obs_of[i - a];
      } else {
        ObsGroups g = observationGroups(m, s, a);
        const size_t before = f.obs_pool.size();
        f.obs_of[i] = obs.insert(std::move(g.columns));
        if (f.obs_pool.size() > before) f.obs_first.push_back(std::move(g.first));
      }
      f.branches[i] = branchesOf(m, s, a);
      f.cost[i].resize(ne);
      for (EnvId e = 0; e < ne; ++e) f.cost[i][e] = m.expectedCost(s, a, e);
    }
  return f;
}

std::vector<std::vector<ObsId>> representativeObservations(const Momdp& m, const FactoredModel& f) {
  if (m.observationDependsOnAction()) return {};
  std::vector<std::vector<ObsId>> out(m.numStates());
  for (StateId s = 0; s < m.numStates(); ++s) out[s] = f.obs_first[f.obs_of[f.index(s, 0)]];
  return out;
}

}  // namespace dtpp::detail
