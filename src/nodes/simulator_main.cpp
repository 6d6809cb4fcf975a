// simulator_node: rosrun dtpp simulator_node _scenario:=FILE _seed:=1
//   [_segway_config:=launch_scripts/config/segway.yaml] [_turtlebot_config:=...]
// The physics simulator (ODE + Segway MPC + turtlebot PID) behind the robot interface.
#include <ros/ros.h>

#include <atomic>
#include <csignal>

#include "dtpp/core/error.hpp"
#include "dtpp/ros/physics_simulator_node.hpp"

namespace {
std::atomic<bool> g_stop{false};
// Own SIGINT handler: the node logs its totals before ROS shuts down.
void onSigint(int) {
  g_stop = true;
}
}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "simulator", ros::init_options::NoSigintHandler);
  std::signal(SIGINT, onSigint);
  ros::NodeHandle nh, pnh("~");
  int status = 0;
  try {
    dtpp::PhysicsSimulatorNode node(nh, pnh);
    status = node.run(&g_stop);
  } catch (const dtpp::InputError& e) {
    ROS_FATAL("%s", e.what());
    status = 2;
  } catch (const std::exception& e) {
    ROS_FATAL("simulator_node: %s", e.what());
    status = 1;
  }
  ros::shutdown();
  return status;
}
