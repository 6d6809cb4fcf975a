#pragma once
// Independent truth for the allocation tests: every assignment enumerated and scored with
// evaluateAssignment (dtpp::expectedPureReward), no factor tables, no pruning.

#include <algorithm>
#include <limits>
#include <vector>

#include "dtpp/core/allocation/allocation_problem.hpp"

namespace dtpp::test {

struct BruteForceResult {
  double optimum = -std::numeric_limits<double>::infinity();
  Assignment argmax;
  long count = 0;
};

inline BruteForceResult bruteForce(const AllocationProblem& problem) {
  std::vector<AgentId> agents = problem.agents;
  std::sort(agents.begin(), agents.end());
  std::vector<std::vector<std::optional<TaskId>>> options(agents.size());
  for (size_t a = 0; a < agents.size(); ++a) {
    options[a].push_back(std::nullopt);
    for (const AllocationTask& t : problem.tasks)
      for (const AllocationCandidate& c : t.candidates)
        if (c.agent == agents[a]) options[a].push_back(t.id);
  }
  BruteForceResult out;
  std::vector<size_t> index(agents.size(), 0);
  while (true) {
    Assignment assignment;
    for (size_t a = 0; a < agents.size(); ++a) assignment[agents[a]] = options[a][index[a]];
    const double v = evaluateAssignment(problem, assignment);
    ++out.count;
    if (v > out.optimum) {
      out.optimum = v;
      out.argmax = assignment;
    }
    size_t a = 0;
    while (a < agents.size() && ++index[a] == options[a].size()) index[a++] = 0;
    if (a == agents.size()) break;
  }
  return out;
}

}  // namespace dtpp::test
