#pragma once
// planner_node: one robot's DTPP planner (PlannerRuntime) with LCM team traffic and ROS wiring.
// Parameters, topics and channels: README, "planner_node".

#include <ros/ros.h>

#include <memory>

namespace dtpp {

class PlannerNode {
 public:
  /// Reads parameters and opens the LCM transport; throws InputError for bad parameters and
  /// TransportError when LCM cannot start (e.g. no multicast route).
  PlannerNode(ros::NodeHandle& nh, ros::NodeHandle& private_nh);
  ~PlannerNode();
  /// Runs the configured number of steps; returns the process exit status.
  int run();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dtpp
