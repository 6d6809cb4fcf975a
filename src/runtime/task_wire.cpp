#include "dtpp/runtime/task_wire.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "dtpp/comm/message_checks.hpp"

namespace dtpp {
namespace {

// Goal candidates are the scenario's (a task from outside cannot invent one), each named once,
// none on a certain goal cell of the same task.
const char* checkGoalCandidates(const TaskSpec& task, const GridWorld& world,
                                const std::set<Cell>& goal) {
  std::set<int> seen;
  for (int j : task.goal_candidates) {
    if (j < 0 || j >= world.numGoalCandidates())
      return "task goal candidate is not one of the scenario's";
    if (!seen.insert(j).second) return "task goal candidate repeated";
    if (goal.count(world.goalCandidate(j).cell)) return "task goal cell is also a goal candidate";
  }
  return nullptr;
}

}  // namespace

dtpp_lcm::task_t toLcmTask(const TaskSpec& task) {
  dtpp_lcm::task_t t{};
  t.id = task.id;
  t.t0 = task.t0;
  t.tf = task.tf;
  for (const Cell& c : task.goal) t.goal.push_back({c.x, c.y});
  t.reward = task.reward;
  t.candidates = task.candidates;
  for (int j : task.goal_candidates) t.goal_candidates.push_back(static_cast<std::int16_t>(j));
  t.secondary = task.secondary == SecondaryObjective::kTime ? dtpp_lcm::task_t::SECONDARY_TIME
                                                            : dtpp_lcm::task_t::SECONDARY_MOVES;
  normalizeCounts(t);
  return t;
}

TaskSpec fromLcmTask(const dtpp_lcm::task_t& t) {
  TaskSpec task;
  task.id = t.id;
  task.t0 = t.t0;
  task.tf = t.tf;
  for (const auto& c : t.goal) task.goal.push_back({c.x, c.y});
  task.reward = t.reward;
  task.candidates = t.candidates;
  std::sort(task.candidates.begin(), task.candidates.end());
  task.goal_candidates.assign(t.goal_candidates.begin(), t.goal_candidates.end());
  std::sort(task.goal_candidates.begin(), task.goal_candidates.end());
  // checkMessage() admits only the two known values.
  task.secondary = t.secondary == dtpp_lcm::task_t::SECONDARY_TIME ? SecondaryObjective::kTime
                                                                   : SecondaryObjective::kMoves;
  return task;
}

const char* checkTask(const TaskSpec& task, const Scenario& scenario) {
  if (task.id < 0 || task.id > kMaxWireTaskId) return "task id outside [0, 2^20]";
  if (task.t0 < 0 || task.tf <= task.t0) return "task needs 0 <= t0 < tf";
  if (task.tf - task.t0 > kMaxTaskHorizon) return "task horizon tf - t0 above 1000 steps";
  if (task.goal.empty() && task.goal_candidates.empty()) return "task goal set is empty";
  std::set<Cell> goal;
  for (const Cell& c : task.goal) {
    if (!scenario.world.inside(c)) return "task goal cell outside the grid";
    if (scenario.world.kind(c) == CellKind::kObstacle) return "task goal cell is an obstacle";
    if (!goal.insert(c).second) return "task goal cell repeated";
  }
  if (const char* why = checkGoalCandidates(task, scenario.world, goal)) return why;
  if (task.reward.empty()) return "task reward is empty";
  for (double r : task.reward)
    if (!std::isfinite(r)) return "task reward not finite";
  std::set<AgentId> seen;
  for (AgentId a : task.candidates) {
    if (!scenario.agent(a)) return "task candidate is not an agent of the scenario";
    if (!seen.insert(a).second) return "task candidate repeated";
  }
  return nullptr;
}

}  // namespace dtpp
