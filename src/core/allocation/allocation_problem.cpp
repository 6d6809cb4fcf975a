#include "dtpp/core/allocation/allocation_problem.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <set>
#include <stdexcept>

#include "dtpp/core/error.hpp"
#include "dtpp/core/expected_reward.hpp"

namespace dtpp {

namespace {

std::string numberText(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.17g", v);
  return buffer;
}

std::string taskField(size_t k, const std::string& rest) {
  return "tasks[" + std::to_string(k) + "]" + rest;
}

// Union-find over agent and task nodes for the cycle test.
int findRoot(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

}  // namespace

void sortProblem(AllocationProblem& problem) {
  std::sort(problem.agents.begin(), problem.agents.end());
  std::sort(problem.tasks.begin(), problem.tasks.end(),
            [](const AllocationTask& a, const AllocationTask& b) { return a.id < b.id; });
  for (AllocationTask& task : problem.tasks) {
    std::sort(task.arrived.begin(), task.arrived.end());
    std::sort(task.candidates.begin(), task.candidates.end(),
              [](const AllocationCandidate& a, const AllocationCandidate& b) {
                return a.agent < b.agent;
              });
  }
}

void validateProblem(const AllocationProblem& problem, const std::string& source) {
  std::set<AgentId> agents;
  for (size_t i = 0; i < problem.agents.size(); ++i)
    if (!agents.insert(problem.agents[i]).second)
      throw InputError(source, "agents[" + std::to_string(i) + "]",
                       std::to_string(problem.agents[i]), "duplicate agent id");
  std::set<TaskId> tasks;
  for (size_t k = 0; k < problem.tasks.size(); ++k) {
    const AllocationTask& task = problem.tasks[k];
    if (!tasks.insert(task.id).second)
      throw InputError(source, taskField(k, ".id"), std::to_string(task.id), "duplicate task id");
    if (task.reward.empty())
      throw InputError(source, taskField(k, ".reward"), "[]", "needs at least r_0");
    for (size_t n = 0; n < task.reward.size(); ++n)
      if (!std::isfinite(task.reward[n]))
        throw InputError(source, taskField(k, ".reward[" + std::to_string(n) + "]"),
                         numberText(task.reward[n]), "must be finite");
    std::set<AgentId> arrived;
    for (size_t j = 0; j < task.arrived.size(); ++j) {
      const std::string field = taskField(k, ".arrived[" + std::to_string(j) + "]");
      const std::string value = std::to_string(task.arrived[j]);
      if (!agents.count(task.arrived[j])) throw InputError(source, field, value, "unknown agent");
      if (!arrived.insert(task.arrived[j]).second)
        throw InputError(source, field, value, "agent listed twice");
    }
    std::set<AgentId> candidates;
    for (size_t j = 0; j < task.candidates.size(); ++j) {
      const AllocationCandidate& c = task.candidates[j];
      const std::string field = taskField(k, ".candidates[" + std::to_string(j) + "]");
      if (!agents.count(c.agent))
        throw InputError(source, field + ".agent", std::to_string(c.agent), "unknown agent");
      if (!candidates.insert(c.agent).second)
        throw InputError(source, field + ".agent", std::to_string(c.agent),
                         "agent listed twice as a candidate of this task");
      if (arrived.count(c.agent))
        throw InputError(source, field + ".agent", std::to_string(c.agent),
                         "agent already arrived at this task (a certain arrival); it cannot also "
                         "be a candidate (pruneCandidates drops such candidates)");
      if (!std::isfinite(c.reach_probability) || c.reach_probability < 0.0 ||
          c.reach_probability > 1.0)
        throw InputError(source, field + ".reach_probability", numberText(c.reach_probability),
                         "must be in [0, 1]");
      if (!std::isfinite(c.value_cost) || c.value_cost > 0.0)
        throw InputError(source, field + ".value_cost", numberText(c.value_cost),
                         "V_J must be finite and <= 0 (expected cost >= 0)");
    }
  }
}

double evaluateAssignment(const AllocationProblem& problem, const Assignment& assignment) {
  std::map<TaskId, std::vector<AgentId>> committed;
  for (const auto& [agent, task] : assignment) {
    if (std::find(problem.agents.begin(), problem.agents.end(), agent) == problem.agents.end())
      throw std::invalid_argument("evaluateAssignment: unknown agent " + std::to_string(agent));
    if (task) committed[*task].push_back(agent);
  }
  double total = 0.0;
  size_t used = 0;
  for (const AllocationTask& task : problem.tasks) {
    std::vector<double> reach, cost;
    auto it = committed.find(task.id);
    if (it != committed.end()) {
      ++used;
      for (AgentId agent : it->second) {
        auto c = std::find_if(task.candidates.begin(), task.candidates.end(),
                              [agent](const AllocationCandidate& x) { return x.agent == agent; });
        if (c == task.candidates.end())
          throw std::invalid_argument("evaluateAssignment: agent " + std::to_string(agent) +
                                      " is not a candidate of task " + std::to_string(task.id));
        reach.push_back(c->reach_probability);
        cost.push_back(c->value_cost);
      }
    }
    total += expectedPureReward(task.reward, reach, cost, static_cast<int>(task.arrived.size()));
  }
  if (used != committed.size())
    throw std::invalid_argument("evaluateAssignment: assignment names an unknown task");
  return total;
}

double problemScale(const AllocationProblem& problem) {
  double scale = 1.0;
  for (const AllocationTask& task : problem.tasks) {
    for (double r : task.reward) scale = std::max(scale, std::abs(r));
    for (const AllocationCandidate& c : task.candidates)
      scale = std::max(scale, std::abs(c.value_cost));
  }
  return scale;
}

bool isAcyclic(const AllocationProblem& problem) {
  std::map<AgentId, int> agent_node;
  for (AgentId a : problem.agents) agent_node.emplace(a, static_cast<int>(agent_node.size()));
  const int num_agents = static_cast<int>(agent_node.size());
  std::vector<int> parent(num_agents + problem.tasks.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (size_t k = 0; k < problem.tasks.size(); ++k)
    for (const AllocationCandidate& c : problem.tasks[k].candidates) {
      auto it = agent_node.find(c.agent);
      if (it == agent_node.end()) continue;
      const int a = findRoot(parent, it->second);
      const int t = findRoot(parent, num_agents + static_cast<int>(k));
      if (a == t) return false;
      parent[a] = t;
    }
  return true;
}

}  // namespace dtpp
