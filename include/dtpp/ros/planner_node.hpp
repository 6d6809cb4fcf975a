#pragma once
// planner_node: one robot's DTPP planner (PlannerRuntime) with LCM team traffic and ROS wiring:
// the robot interface (command, observation, odometry for rejoining), the task topic
// (~external_tasks), /dtpp/steps records and /dtpp/planner_status (JSON: member set, restarts,
// transport counters). A heartbeat thread with its own LCM transport keeps the robot visibly
// alive while the planner computes. Parameters, topics and channels: docs/runtime.md.
// After each committed step it also publishes its share of the rviz scene on /dtpp/markers
// (visualization_msgs/MarkerArray, latched, frame `map`; docs/render_live.md): its robot layer,
// the task layer in per-robot namespaces and, on one planner per team (~world_markers), the world
// layer with the team belief. Every marker of step t carries the stamp of step t's StepRecord.

#include <ros/ros.h>

#include <cstdint>
#include <memory>
#include <string>

#include "dtpp/core/types.hpp"

namespace dtpp {

/// The team configuration fingerprint planner_node stamps on every LCM message: robots agree only
/// with robots running the same scenario file (its text), seed and planner settings (a team
/// with value hosting cannot run with planners without it: they would wait for values).
std::int64_t plannerFingerprint(const std::string& scenario_text, std::uint64_t seed,
                                const std::string& allocator, bool local_resolution,
                                bool external_tasks, bool value_hosting = true);

/// The namespace under which planner `robot` publishes a task-layer marker namespace `ns`
/// (e.g. "goals" -> "goals/robot_2"): every planner shows the team's tasks, each in its own
/// namespaces, so that one planner's updates and DELETEs never touch another's markers.
std::string plannerTaskMarkerNamespace(const std::string& ns, AgentId robot);

class PlannerNode {
 public:
  /// Reads parameters and opens the LCM transport; throws InputError for bad parameters and
  /// TransportError when LCM cannot start (e.g. no multicast route).
  PlannerNode(ros::NodeHandle& nh, ros::NodeHandle& private_nh);
  ~PlannerNode();
  /// Runs the configured number of steps; returns the process exit status (0 done, 3 digest
  /// mismatches). Throws what PlannerRuntime::run throws.
  int run();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dtpp
