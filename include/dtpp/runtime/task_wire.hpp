#pragma once
// Tasks on the wire (dtpp_lcm::task_t in task announcements and state transfers) and the checks
// a task from outside (ROS task topic, another robot) must pass before it may enter the task set:
// the scenario-dependent part that checkMessage() cannot know.

#include <dtpp_lcm/task_t.hpp>

#include "dtpp/core/scenario.hpp"

namespace dtpp {

/// Largest task id the runtime accepts from the wire (task acknowledgements carry the id in
/// ack_t.task; an ack naming no pending announcement is ignored).
constexpr TaskId kMaxWireTaskId = 1 << 20;
/// Longest task horizon tf - t0 accepted from outside (policy synthesis grows with it).
constexpr int kMaxTaskHorizon = 1000;

dtpp_lcm::task_t toLcmTask(const TaskSpec& task);
/// Goal, goal candidates, reward, candidates and secondary objective copied; candidates and goal
/// candidates sorted.
TaskSpec fromLcmTask(const dtpp_lcm::task_t& task);

/// nullptr when `task` may join the task set of `scenario`, else the reason: id outside
/// [0, kMaxWireTaskId], 0 <= t0 < tf violated, tf - t0 above kMaxTaskHorizon, empty or repeated
/// goal (no goal cell and no goal candidate), a goal cell outside the grid or on a known obstacle,
/// a goal candidate the scenario does not have, repeated or on one of the task's goal cells, an
/// empty or non-finite reward, a candidate that is not an agent
/// or repeated.
const char* checkTask(const TaskSpec& task, const Scenario& scenario);

}  // namespace dtpp
