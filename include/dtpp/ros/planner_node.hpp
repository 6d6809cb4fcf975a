#pragma once
// planner_node: one robot's DTPP planner (PlannerRuntime) with LCM team traffic and ROS wiring:
// the robot interface (command, observation, odometry for rejoining), the task topic
// (~external_tasks), /dtpp/steps records and /dtpp/planner_status (JSON: member set, restarts,
// transport counters). A heartbeat thread with its own LCM transport keeps the robot visibly
// alive while the planner computes. Parameters, topics and channels: docs/runtime.md.

#include <ros/ros.h>

#include <cstdint>
#include <memory>
#include <string>

namespace dtpp {

/// The team configuration fingerprint planner_node stamps on every LCM message: robots agree only
/// with robots running the same scenario file (its text), seed and planner settings.
std::int64_t plannerFingerprint(const std::string& scenario_text, std::uint64_t seed,
                                const std::string& allocator, bool local_resolution,
                                bool external_tasks);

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
