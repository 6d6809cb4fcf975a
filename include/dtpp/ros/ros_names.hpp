#pragma once
// Every ROS name dtpp's nodes use: frames (REP 105) and topics, in one place (issue 12 item 4).
//
// Topics are relative: they resolve in the node's namespace, so a whole team runs under a launch
// `ns` (`<include ns="team_a" .../>`) and two teams share one master. Only /clock is global (ROS
// defines it so).
//
// Frames: `map` is the world frame shared by every team (cell [x, y] centred at
// ((x + 0.5) c, (y + 0.5) c)); each robot has `<prefix>robot_<id>/odom` (identity to map: the
// simulators' odometry does not drift) and `<prefix>robot_<id>/base_link` (axle midpoint, x
// forward, z up). The prefix is the node's namespace without the leading '/' plus '/' ("" in the
// root namespace, "team_a/" under /team_a), so two teams' frames never collide on /tf.

#include <ros/this_node.h>

#include <string>

namespace dtpp::ros_names {

// Frames.
inline constexpr const char* kMapFrame = "map";

/// "robot_<id>": a robot's sub-namespace for topics and frames.
inline std::string robotNamespace(int robot_id) {
  return "robot_" + std::to_string(robot_id);
}

/// The frame prefix of a ROS namespace: "/" -> "", "/team_a" -> "team_a/".
inline std::string framePrefix(const std::string& ros_namespace) {
  std::string ns = ros_namespace;
  while (!ns.empty() && ns.front() == '/') ns.erase(ns.begin());
  while (!ns.empty() && ns.back() == '/') ns.pop_back();
  return ns.empty() ? "" : ns + "/";
}
/// The frame prefix of this node's namespace (call after ros::init).
inline std::string framePrefix() {
  return framePrefix(ros::this_node::getNamespace());
}

inline std::string odomFrame(const std::string& prefix, int robot_id) {
  return prefix + robotNamespace(robot_id) + "/odom";
}
inline std::string baseFrame(const std::string& prefix, int robot_id) {
  return prefix + robotNamespace(robot_id) + "/base_link";
}

// Per-robot topics (relative): robot_<id>/<leaf>.
inline constexpr const char* kCommandLeaf = "command";          ///< dtpp/RobotCommand
inline constexpr const char* kObservationLeaf = "observation";  ///< dtpp/Observation
inline constexpr const char* kOdomLeaf = "odom";                ///< nav_msgs/Odometry
inline std::string robotTopic(int robot_id, const char* leaf) {
  return robotNamespace(robot_id) + "/" + leaf;
}

// Team topics (relative).
inline constexpr const char* kStepsTopic = "dtpp/steps";            ///< dtpp/StepRecord
inline constexpr const char* kStatusTopic = "dtpp/planner_status";  ///< std_msgs/String (JSON)
inline constexpr const char* kTasksTopic = "dtpp/tasks";            ///< dtpp/Task
inline constexpr const char* kMarkersTopic = "dtpp/markers";        ///< MarkerArray
inline constexpr const char* kContactsTopic = "dtpp/contacts";      ///< dtpp/Contact
inline constexpr const char* kContactSummaryTopic = "dtpp/contact_summary";
inline constexpr const char* kGridTopic = "dtpp/grid";      ///< nav_msgs/OccupancyGrid, latched
inline constexpr const char* kBeliefTopic = "dtpp/belief";  ///< nav_msgs/OccupancyGrid, latched

/// Global by ROS convention (rosgraph_msgs/Clock under /use_sim_time).
inline constexpr const char* kClockTopic = "/clock";

}  // namespace dtpp::ros_names
