#pragma once
// RobotLink over ROS: publishes robot_<i>/command, receives robot_<i>/observation (relative
// names, ros_names.hpp).

#include <dtpp/Observation.h>
#include <ros/ros.h>

#include <map>
#include <mutex>
#include <string>

#include "dtpp/core/grid_map.hpp"
#include "dtpp/runtime/robot_link.hpp"

namespace dtpp {

class RosRobotLink : public RobotLink {
 public:
  /// `frame`: the scenario's cell-to-metre mapping (commands are in the map frame).
  RosRobotLink(ros::NodeHandle& nh, AgentId id, const MapFrame& frame);
  void command(Time t, const Cell& from, ActionId action, const Cell& target) override;
  std::optional<RobotArrival> arrival(Time t) override;
  /// Live subscribers of the command topic (the simulator); thread-safe.
  int commandSubscribers() const { return static_cast<int>(command_pub_.getNumSubscribers()); }
  std::string commandTopic() const { return command_pub_.getTopic(); }

 private:
  void onObservation(const dtpp::Observation::ConstPtr& msg);

  AgentId id_;
  MapFrame frame_;
  ros::Publisher command_pub_;
  ros::Subscriber observation_sub_;
  std::mutex mutex_;
  std::map<Time, RobotArrival> arrivals_;
};

}  // namespace dtpp
