// kinematic_simulator_node: rosrun dtpp kinematic_simulator_node _scenario:=FILE _seed:=1
#include <ros/ros.h>

#include "dtpp/core/error.hpp"
#include "dtpp/ros/kinematic_simulator_node.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "kinematic_simulator");
  ros::NodeHandle nh, pnh("~");
  try {
    dtpp::KinematicSimulatorNode node(nh, pnh);
    ros::spin();
  } catch (const dtpp::InputError& e) {
    ROS_FATAL("%s", e.what());
    return 2;
  } catch (const std::exception& e) {
    ROS_FATAL("kinematic_simulator_node: %s", e.what());
    return 1;
  }
  return 0;
}
