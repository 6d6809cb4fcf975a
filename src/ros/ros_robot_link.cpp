#include "dtpp/ros/ros_robot_link.hpp"

#include "dtpp/ros/conversions.hpp"
#include "dtpp/ros/ros_names.hpp"

namespace dtpp {

RosRobotLink::RosRobotLink(ros::NodeHandle& nh, AgentId id, const MapFrame& frame)
    : id_(id), frame_(frame) {
  using namespace ros_names;
  // Latched: a simulator that starts after the planner still gets the current command.
  command_pub_ = nh.advertise<dtpp::RobotCommand>(robotTopic(id, kCommandLeaf), 10, true);
  observation_sub_ =
      nh.subscribe(robotTopic(id, kObservationLeaf), 50, &RosRobotLink::onObservation, this);
}

void RosRobotLink::command(Time t, const Cell& from, ActionId action, const Cell& target) {
  dtpp::RobotCommand m = ros_conv::makeCommand(id_, t, from, action, target, frame_);
  m.header.stamp = ros::Time::now();
  command_pub_.publish(m);
}

void RosRobotLink::onObservation(const dtpp::Observation::ConstPtr& msg) {
  if (msg->robot_id != id_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  arrivals_[msg->step] = {msg->step, ros_conv::fromMsg(msg->cell),
                          static_cast<ObsId>(msg->observation)};
  while (arrivals_.size() > 16) arrivals_.erase(arrivals_.begin());
}

std::optional<RobotArrival> RosRobotLink::arrival(Time t) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = arrivals_.find(t);
  if (it == arrivals_.end()) return std::nullopt;
  return it->second;
}

}  // namespace dtpp
