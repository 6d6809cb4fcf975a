#include "dtpp/core/allocation/random_problem.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dtpp {

namespace {

std::vector<double> randomReward(std::mt19937_64& rng) {
  const auto& shapes = paperRewardShapes();
  return shapes[uniformIndex(rng, static_cast<int>(shapes.size()))];
}

AllocationCandidate randomCandidate(AgentId agent, const std::vector<double>& reward,
                                    std::mt19937_64& rng) {
  const double r_max = *std::max_element(reward.begin(), reward.end());
  AllocationCandidate c;
  c.agent = agent;
  c.reach_probability = 0.05 + 0.95 * uniform01(rng);
  c.value_cost = -0.4 * r_max * uniform01(rng);
  return c;
}

// One random arrived agent that is not a candidate of the task.
void maybeArrive(AllocationTask& task, int num_agents, double probability, std::mt19937_64& rng) {
  if (!(uniform01(rng) < probability)) return;
  std::vector<AgentId> free;
  for (AgentId a = 1; a <= num_agents; ++a)
    if (std::none_of(task.candidates.begin(), task.candidates.end(),
                     [a](const AllocationCandidate& c) { return c.agent == a; }))
      free.push_back(a);
  if (!free.empty()) task.arrived.push_back(free[uniformIndex(rng, static_cast<int>(free.size()))]);
}

AllocationProblem emptyProblem(const RandomProblemParams& params, std::mt19937_64& rng) {
  AllocationProblem p;
  for (AgentId a = 1; a <= params.num_agents; ++a) p.agents.push_back(a);
  for (TaskId k = 1; k <= params.num_tasks; ++k) {
    AllocationTask task;
    task.id = k;
    task.reward = randomReward(rng);
    p.tasks.push_back(task);
  }
  return p;
}

}  // namespace

const std::vector<std::vector<double>>& paperRewardShapes() {
  static const std::vector<std::vector<double>> shapes = {
      {0, 5, 5}, {0, 5, 8}, {0, 0, 8}, {0, 50, 50}, {0, 10, 18}};
  return shapes;
}

double uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
}

int uniformIndex(std::mt19937_64& rng, int n) {
  if (n < 1) throw std::invalid_argument("uniformIndex: n must be >= 1");
  const std::uint64_t range = static_cast<std::uint64_t>(n);
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % range;
  std::uint64_t x;
  do x = rng();
  while (x >= limit);
  return static_cast<int>(x % range);
}

AllocationProblem randomTreeProblem(const RandomProblemParams& params, std::mt19937_64& rng) {
  AllocationProblem p = emptyProblem(params, rng);
  // Random interleaving of the agent and task nodes; each new node links to one earlier node of
  // the other kind (if any with room), so no cycle can form.
  std::vector<int> order;  // >= 0: agent index, < 0: -(task index) - 1
  for (int a = 0; a < params.num_agents; ++a) order.push_back(a);
  for (int k = 0; k < params.num_tasks; ++k) order.push_back(-k - 1);
  for (int i = static_cast<int>(order.size()) - 1; i > 0; --i)
    std::swap(order[i], order[uniformIndex(rng, i + 1)]);
  std::vector<int> agents_seen, tasks_seen;
  for (int node : order) {
    if (node >= 0) {
      std::vector<int> open;
      for (int k : tasks_seen)
        if (static_cast<int>(p.tasks[k].candidates.size()) < params.max_candidates)
          open.push_back(k);
      if (!open.empty()) {
        AllocationTask& task = p.tasks[open[uniformIndex(rng, static_cast<int>(open.size()))]];
        task.candidates.push_back(randomCandidate(p.agents[node], task.reward, rng));
      }
      agents_seen.push_back(node);
    } else {
      const int k = -node - 1;
      if (!agents_seen.empty() && params.max_candidates > 0) {
        const int a = agents_seen[uniformIndex(rng, static_cast<int>(agents_seen.size()))];
        p.tasks[k].candidates.push_back(randomCandidate(p.agents[a], p.tasks[k].reward, rng));
      }
      tasks_seen.push_back(k);
    }
  }
  for (AllocationTask& task : p.tasks)
    maybeArrive(task, params.num_agents, params.arrived_probability, rng);
  sortProblem(p);
  return p;
}

AllocationProblem randomCyclicProblem(const RandomProblemParams& params, std::mt19937_64& rng) {
  const int lo = std::max(1, std::min(params.min_candidates, params.num_agents));
  const int hi = std::max(lo, std::min(params.max_candidates, params.num_agents));
  for (int attempt = 0; attempt < 1000; ++attempt) {
    AllocationProblem p = emptyProblem(params, rng);
    for (AllocationTask& task : p.tasks) {
      const int size = lo + uniformIndex(rng, hi - lo + 1);
      std::vector<AgentId> pool = p.agents;
      for (int j = 0; j < size; ++j) {  // partial Fisher-Yates
        std::swap(pool[j], pool[j + uniformIndex(rng, static_cast<int>(pool.size()) - j)]);
        task.candidates.push_back(randomCandidate(pool[j], task.reward, rng));
      }
      maybeArrive(task, params.num_agents, params.arrived_probability, rng);
    }
    sortProblem(p);
    if (!isAcyclic(p)) return p;
  }
  throw std::invalid_argument("randomCyclicProblem: no cyclic graph in 1000 draws");
}

AllocationProblem randomGeometricProblem(const RandomProblemParams& params, std::mt19937_64& rng) {
  AllocationProblem p = emptyProblem(params, rng);
  const double side = std::sqrt(static_cast<double>(std::max(params.num_agents, 1)));
  std::vector<double> ax, ay;
  for (int a = 0; a < params.num_agents; ++a) {
    ax.push_back(side * uniform01(rng));
    ay.push_back(side * uniform01(rng));
  }
  for (AllocationTask& task : p.tasks) {
    const double x = side * uniform01(rng), y = side * uniform01(rng);
    std::vector<std::pair<double, int>> by_distance;
    for (int a = 0; a < params.num_agents; ++a)
      by_distance.emplace_back(std::hypot(ax[a] - x, ay[a] - y), a);
    std::sort(by_distance.begin(), by_distance.end());
    const int keep = std::min(params.max_candidates, params.num_agents);
    for (int j = 0; j < keep; ++j) {
      const double d = by_distance[j].first;
      AllocationCandidate c;
      c.agent = p.agents[by_distance[j].second];
      c.reach_probability = std::max(0.05, 1.0 - d / (2.0 + 6.0 * uniform01(rng)));
      c.value_cost = -d;
      task.candidates.push_back(c);
    }
    maybeArrive(task, params.num_agents, params.arrived_probability, rng);
  }
  sortProblem(p);
  return p;
}

}  // namespace dtpp
