#pragma once
// kinematic_simulator_node: serves the robot and world interface (README, "ROS interface") from a
// KinematicWorld: commands in; observations, odometry and tf2 out. Robots jump to their cells.

#include <dtpp/RobotCommand.h>
#include <ros/ros.h>
#include <tf2_ros/transform_broadcaster.h>

#include <map>
#include <memory>

#include "dtpp/ros/scene_markers.hpp"
#include "dtpp/runtime/kinematic_world.hpp"

namespace dtpp {

class KinematicSimulatorNode {
 public:
  /// Throws InputError for bad parameters.
  KinematicSimulatorNode(ros::NodeHandle& nh, ros::NodeHandle& private_nh);

 private:
  void onCommand(const dtpp::RobotCommand::ConstPtr& msg);
  void publishStep(Time completed);
  void publishPoses(const ros::TimerEvent&);
  void checkTimeout(const ros::TimerEvent&);
  void publishTruth();

  Scenario scenario_;
  std::unique_ptr<KinematicWorld> world_;
  std::map<AgentId, ros::Publisher> observation_pub_, odom_pub_;
  std::vector<ros::Subscriber> command_subs_;
  tf2_ros::TransformBroadcaster tf_;
  ros::Timer pose_timer_, timeout_timer_;
  double step_timeout_ = 0.0;
  ros::WallTime first_command_;
  bool waiting_ = false;
  bool truth_markers_ = false;
  ros::Publisher markers_pub_;
  MarkerLayer truth_layer_;
};

}  // namespace dtpp
