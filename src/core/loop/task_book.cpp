#include "dtpp/core/loop/task_book.hpp"

#include <algorithm>
#include <stdexcept>

#include "dtpp/core/expected_reward.hpp"

namespace dtpp {

TaskId firstGeneratedId(const Scenario& s) {
  TaskId id = 0;
  for (const TaskSpec& t : s.tasks) id = std::max(id, t.id);
  return id + 1;
}

TaskBook::TaskBook(const Scenario& scenario, PolicyLibrary& library)
    : scenario_(scenario), library_(library) {
  if (scenario.task_generator)
    generator_.emplace(scenario.world, *scenario.task_generator, firstGeneratedId(scenario));
}

void TaskBook::recordArrivals(ActiveTask& active, const std::map<AgentId, Cell>& cells) {
  const GridWorld& w = scenario_.world;
  for (const auto& [id, cell] : cells) {
    if (!active.task.isCandidate(id)) continue;
    bool real =
        std::find(active.task.goal.begin(), active.task.goal.end(), cell) != active.task.goal.end();
    // An uncertain goal pays only where it truly is (candidates never flip).
    for (int j : active.task.goal_candidates)
      real = real || (j >= 0 && j < w.numGoalCandidates() && w.goalCandidate(j).cell == cell &&
                      w.goalCandidate(j).truth);
    if (real) active.arrived.insert(id);
  }
}

void TaskBook::add(const TaskSpec& task, Time now, const std::map<AgentId, Cell>& cells) {
  if (!seen_.insert(task.id).second)
    throw std::invalid_argument("TaskBook: duplicate task id " + std::to_string(task.id));
  ActiveTask active{task, defer_policies_ ? nullptr : library_.policy(task), {}};
  if (now >= task.t0) recordArrivals(active, cells);
  tasks_.emplace(task.id, std::move(active));
}

void TaskBook::update(Time t, const std::map<AgentId, Cell>& cells) {
  update(t, cells, generator_ ? &*generator_ : nullptr);
}

void TaskBook::update(Time t, const std::map<AgentId, Cell>& cells, TaskGenerator* generator) {
  for (const TaskSpec& task : scenario_.tasks)
    if (task.t0 == t) add(task, t, cells);
  if (generator) {
    int alive = 0;
    for (const auto& [id, a] : tasks_) alive += a.task.t0 <= t && t < a.task.tf;
    for (const TaskSpec& task : generator->generate(t, alive)) add(task, t, cells);
  }
}

std::vector<CollectedReward> TaskBook::advance(Time t, const std::map<AgentId, Cell>& cells) {
  std::vector<CollectedReward> paid;
  for (auto it = tasks_.begin(); it != tasks_.end();) {
    ActiveTask& a = it->second;
    if (a.task.activeAt(t)) recordArrivals(a, cells);
    if (a.task.tf <= t) {
      const int n = static_cast<int>(a.arrived.size());
      paid.push_back({a.task.id, n, rewardForArrivals(a.task.reward, n)});
      it = tasks_.erase(it);
    } else {
      ++it;
    }
  }
  if (!paid.empty()) library_.evictUnused();  // the policies of the goals no task needs now
  return paid;
}

}  // namespace dtpp
