#include "dtpp/core/loop/policy_library.hpp"

#include <algorithm>
#include <chrono>

#include "dtpp/core/task_synthesis.hpp"

namespace dtpp {

PolicyLibrary::PolicyLibrary(const Momdp& planning_model, const GridWorld& world,
                             SynthesisOptions options)
    : model_(planning_model), world_(world), options_(options), prior_(priorBelief(world)) {}

TaskPolicyPtr PolicyLibrary::policy(const std::vector<Cell>& goal, int horizon) {
  std::vector<Cell> key = goal;
  std::sort(key.begin(), key.end());
  auto it = cache_.find(key);
  if (it != cache_.end() && it->second->horizon() >= horizon) return it->second;
  std::vector<StateId> states;
  for (const Cell& c : key) states.push_back(world_.stateOf(c));
  const auto t0 = std::chrono::steady_clock::now();
  TaskPolicyPtr p = synthesizePolicy(model_, states, horizon, prior_, {}, options_);
  synthesis_seconds_ +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ++synthesized_;
  cache_[key] = p;
  return p;
}

TaskPolicyPtr PolicyLibrary::policy(const TaskSpec& task) {
  if (task.goal_candidates.empty() && task.secondary == options_.secondary)
    return policy(task.goal, task.horizon());
  std::vector<Cell> cells = task.goal;
  std::sort(cells.begin(), cells.end());
  std::vector<int> candidates = task.goal_candidates;
  std::sort(candidates.begin(), candidates.end());
  const auto key = std::make_tuple(cells, candidates, static_cast<int>(task.secondary));
  auto it = task_cache_.find(key);
  if (it != task_cache_.end() && it->second->horizon() >= task.horizon()) return it->second;
  const auto t0 = std::chrono::steady_clock::now();
  TaskPolicyPtr p = synthesizeTaskPolicy(model_, world_, task, prior_, {}, options_);
  synthesis_seconds_ +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ++synthesized_;
  task_cache_[key] = p;
  return p;
}

}  // namespace dtpp
