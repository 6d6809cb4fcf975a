// planner_node: rosrun dtpp planner_node _robot_id:=2 _scenario:=FILE [_lcm_url:=...]
#include <ros/ros.h>

#include "dtpp/comm/transport_error.hpp"
#include "dtpp/core/error.hpp"
#include "dtpp/ros/planner_node.hpp"
#include "dtpp/runtime/planner_runtime.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "planner_node");
  ros::NodeHandle nh, pnh("~");
  ros::AsyncSpinner spinner(1);  // observation callbacks run beside the planning loop
  spinner.start();
  try {
    dtpp::PlannerNode node(nh, pnh);
    return node.run();
  } catch (const dtpp::InputError& e) {
    ROS_FATAL("%s", e.what());
    return 2;
  } catch (const dtpp::TeamTimeout& e) {
    ROS_FATAL("team time-out: %s", e.what());
    return 4;
  } catch (const std::exception& e) {
    ROS_FATAL("planner_node: %s", e.what());
    return 1;
  }
}
