#pragma once
// kinematic_simulator_node: serves the robot and world interface (README, "ROS interface") from a
// KinematicWorld: commands in; observations, odometry and tf2 out. Robots jump to their cells;
// the odometry's twist is the average velocity of the last executed move (one cell in
// ~step_duration seconds, zero after standing still), in base_link (whose axes are map's).

#include <dtpp/RobotCommand.h>
#include <ros/ros.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>

#include <Eigen/Core>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "dtpp/ros/scene_markers.hpp"
#include "dtpp/runtime/kinematic_world.hpp"

namespace dtpp {

class KinematicSimulatorNode {
 public:
  /// Throws InputError for bad parameters.
  KinematicSimulatorNode(ros::NodeHandle& nh, ros::NodeHandle& private_nh);

 private:
  void onCommand(const dtpp::RobotCommand::ConstPtr& msg);
  void completeStep(Time completed);
  void publishStep(Time completed);
  void publishPoses(const ros::TimerEvent&);
  void checkTimeout(const ros::TimerEvent&);
  void publishTruth();

  Scenario scenario_;
  std::unique_ptr<KinematicWorld> world_;
  std::map<AgentId, ros::Publisher> observation_pub_, odom_pub_;
  std::map<AgentId, Cell> cells_;  // where each robot stands now
  std::map<AgentId, double> axle_height_;
  std::map<AgentId, Eigen::Vector2d> velocity_;  // of the last executed move [m/s], map axes
  std::vector<ros::Subscriber> command_subs_;
  tf2_ros::TransformBroadcaster tf_;
  tf2_ros::StaticTransformBroadcaster static_tf_;
  ros::Publisher grid_pub_;
  std::string frame_prefix_;
  double step_duration_ = 1.0;
  double step_period_ = 0.0;  // wall s between steps' observations; 0 = none
  ros::WallTime last_step_;
  ros::WallTimer delay_timer_;
  ros::NodeHandle nh_;
  ros::Timer pose_timer_, timeout_timer_;
  double step_timeout_ = 0.0;
  ros::WallTime first_command_;
  bool waiting_ = false;
  bool truth_markers_ = false;
  ros::Publisher markers_pub_;
  MarkerLayer truth_layer_;
};

}  // namespace dtpp
