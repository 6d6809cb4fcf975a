#include "dtpp/core/local/adjacency.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace dtpp {

StateAdjacency::StateAdjacency(const Momdp& m) : neighbors_(m.numStates()) {
  const int ns = m.numStates();
  // For each environment separately (the definition uses one e for both states): every pair of
  // predecessors of a common successor s'' is adjacent.
  std::vector<std::vector<StateId>> pre(ns);
  for (EnvId e = 0; e < m.numEnvs(); ++e) {
    for (auto& p : pre) p.clear();
    for (StateId s = 0; s < ns; ++s)
      for (ActionId a = 0; a < m.numActions(); ++a)
        for (const Outcome& o : m.stateTransition(s, a, e))
          if (o.probability > 0.0) pre[o.index].push_back(s);
    for (auto& p : pre) {
      std::sort(p.begin(), p.end());
      p.erase(std::unique(p.begin(), p.end()), p.end());
      for (StateId u : p)
        for (StateId v : p) neighbors_[u].push_back(v);
    }
    // Keep the lists short between environments.
    for (auto& n : neighbors_) {
      std::sort(n.begin(), n.end());
      n.erase(std::unique(n.begin(), n.end()), n.end());
    }
  }
  // Every state is adjacent to itself, even in a model where it cannot be reached at all.
  for (StateId s = 0; s < ns; ++s) {
    auto& n = neighbors_[s];
    if (!std::binary_search(n.begin(), n.end(), s))
      n.insert(std::lower_bound(n.begin(), n.end(), s), s);
  }
}

const std::vector<StateId>& StateAdjacency::neighbors(StateId s) const {
  if (s < 0 || s >= numStates())
    throw std::out_of_range("StateAdjacency: state " + std::to_string(s) + " out of range");
  return neighbors_[s];
}

bool StateAdjacency::adjacent(StateId s, StateId t) const {
  const auto& n = neighbors(s);
  if (t < 0 || t >= numStates())
    throw std::out_of_range("StateAdjacency: state " + std::to_string(t) + " out of range");
  return std::binary_search(n.begin(), n.end(), t);
}

namespace {
int findRoot(std::vector<int>& parent, int i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}
}  // namespace

std::vector<std::vector<int>> obtainPartition(const StateAdjacency& adjacency,
                                              const std::vector<StateId>& states) {
  const int n = static_cast<int>(states.size());
  std::unordered_map<StateId, std::vector<int>> robots_at;
  for (int i = 0; i < n; ++i) {
    adjacency.neighbors(states[i]);  // range check
    robots_at[states[i]].push_back(i);
  }
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  for (int i = 0; i < n; ++i)
    for (StateId t : adjacency.neighbors(states[i])) {
      auto it = robots_at.find(t);
      if (it == robots_at.end()) continue;
      for (int j : it->second) {
        const int ri = findRoot(parent, i), rj = findRoot(parent, j);
        // The smaller index becomes the root so that groups come out in order of first index.
        if (ri != rj) parent[std::max(ri, rj)] = std::min(ri, rj);
      }
    }
  std::vector<std::vector<int>> groups;
  std::vector<int> group_of(n, -1);
  for (int i = 0; i < n; ++i) {
    const int r = findRoot(parent, i);
    if (group_of[r] < 0) {
      group_of[r] = static_cast<int>(groups.size());
      groups.emplace_back();
    }
    groups[group_of[r]].push_back(i);
  }
  return groups;
}

}  // namespace dtpp
