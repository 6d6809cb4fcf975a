#pragma once
// One planner per robot id and team: a planner claims its robot on the parameter server
// (`dtpp_planners/team_<team>/robot_<id>` in the node's namespace = the node's full name) and
// refuses to start while another live node holds the claim. Two planners with the same default
// name (planner_<id>) never get this far: ROS shuts the first down and PlannerWatchdog says so.

#include <ros/ros.h>

#include <stdexcept>
#include <string>

#include "dtpp/core/types.hpp"

namespace dtpp {

/// Another live planner drives the same robot of the same team (planner_node exits with 6).
class DuplicateRobot : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// True when the ROS node `name` is registered with the master and its XML-RPC port accepts a
/// connection (a node killed without unregistering stays registered but refuses).
bool rosNodeAlive(const std::string& name);

class RobotClaim {
 public:
  /// Claims the robot, then reads the claim back after `settle` so that of two planners started
  /// at the same time only the last writer keeps it. Throws DuplicateRobot naming the other node.
  RobotClaim(ros::NodeHandle& nh, int team, AgentId robot,
             ros::WallDuration settle = ros::WallDuration(0.3));
  /// Releases the claim if it is still this node's.
  ~RobotClaim();
  RobotClaim(const RobotClaim&) = delete;
  RobotClaim& operator=(const RobotClaim&) = delete;

  const std::string& key() const { return key_; }

 private:
  void throwIfHeldByOther(AgentId robot) const;

  ros::NodeHandle& nh_;
  std::string key_;
  std::string self_;
};

}  // namespace dtpp
