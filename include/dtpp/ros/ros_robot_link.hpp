#pragma once
// RobotLink over ROS: publishes robot_<i>/command, receives robot_<i>/observation (relative
// names, ros_names.hpp).

#include <dtpp/Observation.h>
#include <ros/ros.h>

#include <map>
#include <mutex>
#include <string>

#include "dtpp/runtime/robot_link.hpp"

namespace dtpp {

class RosRobotLink : public RobotLink {
 public:
  RosRobotLink(ros::NodeHandle& nh, AgentId id, double cell_size);
  void command(Time t, const Cell& from, ActionId action, const Cell& target) override;
  std::optional<RobotArrival> arrival(Time t) override;
  /// Live subscribers of the command topic (the simulator); thread-safe.
  int commandSubscribers() const { return static_cast<int>(command_pub_.getNumSubscribers()); }
  std::string commandTopic() const { return command_pub_.getTopic(); }

 private:
  void onObservation(const dtpp::Observation::ConstPtr& msg);

  AgentId id_;
  double cell_size_;
  ros::Publisher command_pub_;
  ros::Subscriber observation_sub_;
  std::mutex mutex_;
  std::map<Time, RobotArrival> arrivals_;
};

}  // namespace dtpp
