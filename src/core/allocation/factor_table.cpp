#include "dtpp/core/allocation/factor_table.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "dtpp/core/expected_reward.hpp"

namespace dtpp {

namespace {

void checkCandidates(const std::vector<AgentId>& candidates) {
  if (static_cast<int>(candidates.size()) > FactorTable::kMaxCandidates)
    throw std::invalid_argument(
        "FactorTable: " + std::to_string(candidates.size()) + " candidates, at most " +
        std::to_string(FactorTable::kMaxCandidates) + " supported (prune with max_candidates)");
  for (size_t j = 1; j < candidates.size(); ++j)
    if (!(candidates[j - 1] < candidates[j]))
      throw std::invalid_argument("FactorTable: candidates must be strictly ascending");
}

// Depth-first over the subset lattice: the arrival distribution of the agents chosen so far is
// extended by one convolution per level, so each of the 2^n leaves costs O(n) rather than O(n^2).
struct TableBuilder {
  const std::vector<double>& reach;
  const std::vector<double>& cost;
  const std::vector<double>& reward_at;  // r_{i + certain} for i = 0..n
  std::vector<double>& values;
  std::vector<std::vector<double>> dist;  // per depth

  void walk(size_t bit, std::uint32_t mask, int count, double value_cost) {
    const std::vector<double>& d = dist[bit];
    if (bit == reach.size()) {
      double total = 0.0;
      for (int i = 0; i <= count; ++i) total += d[i] * reward_at[i];
      values[mask] = total + value_cost;
      return;
    }
    std::vector<double>& next = dist[bit + 1];
    std::copy(d.begin(), d.begin() + count + 1, next.begin());
    walk(bit + 1, mask, count, value_cost);
    // Same recursion as arrivalDistribution: P_new[i] = P[i] (1 - p) + P[i - 1] p.
    const double p = reach[bit];
    const std::vector<double>& base = dist[bit];
    for (int i = count + 1; i >= 0; --i) {
      const double stay = i <= count ? base[i] * (1.0 - p) : 0.0;
      next[i] = stay + (i > 0 ? base[i - 1] * p : 0.0);
    }
    walk(bit + 1, mask | (1u << bit), count + 1, value_cost + cost[bit]);
  }
};

}  // namespace

FactorTable::FactorTable(std::vector<AgentId> candidates, std::vector<double> values)
    : candidates_(std::move(candidates)), values_(std::move(values)) {
  checkCandidates(candidates_);
  if (values_.size() != (size_t{1} << candidates_.size()))
    throw std::invalid_argument("FactorTable: need 2^" + std::to_string(candidates_.size()) +
                                " values, got " + std::to_string(values_.size()));
}

FactorTable FactorTable::fromTask(const AllocationTask& task) {
  std::vector<AgentId> candidates;
  std::vector<double> reach, cost;
  for (const AllocationCandidate& c : task.candidates) {
    candidates.push_back(c.agent);
    reach.push_back(c.reach_probability);
    cost.push_back(c.value_cost);
  }
  checkCandidates(candidates);
  const size_t n = candidates.size();
  const int certain = static_cast<int>(task.arrived.size());
  std::vector<double> reward_at(n + 1);
  for (size_t i = 0; i <= n; ++i)
    reward_at[i] = rewardForArrivals(task.reward, static_cast<int>(i) + certain);
  std::vector<double> values(size_t{1} << n);
  TableBuilder builder{reach, cost, reward_at, values,
                       std::vector<std::vector<double>>(n + 1, std::vector<double>(n + 1, 0.0))};
  builder.dist[0][0] = 1.0;
  builder.walk(0, 0, 0, 0.0);
  return FactorTable(std::move(candidates), std::move(values));
}

int FactorTable::indexOf(AgentId agent) const {
  auto it = std::lower_bound(candidates_.begin(), candidates_.end(), agent);
  if (it == candidates_.end() || *it != agent) return -1;
  return static_cast<int>(it - candidates_.begin());
}

std::uint32_t FactorTable::maskOf(const std::vector<AgentId>& committed) const {
  std::uint32_t mask = 0;
  for (AgentId agent : committed) {
    const int bit = indexOf(agent);
    if (bit < 0)
      throw std::invalid_argument("FactorTable: agent " + std::to_string(agent) +
                                  " is not a candidate");
    mask |= 1u << bit;
  }
  return mask;
}

}  // namespace dtpp
