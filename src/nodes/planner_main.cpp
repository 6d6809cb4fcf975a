// planner_node: rosrun dtpp planner_node _robot_id:=2 _scenario:=FILE [_lcm_url:=...]
// Node name: planner_<robot_id> when started with _robot_id:=N and no __name (so rosrun gives
// every robot its own name), else what roslaunch or __name:= says.
// Exit status: 0 done, 2 bad parameter, 3 digest mismatches, 4 not admitted in time (joining),
// 5 dropped by the team, 6 another planner drives this robot (or took this node's name), 7 the
// ROS master is gone, 8 the simulator is gone, 130 Ctrl-C or SIGTERM, 1 other errors;
// ~die_at_step (debug) ends the process at once with 9.
#include <ros/ros.h>

#include <cstdlib>
#include <cstring>
#include <string>

#include "dtpp/comm/transport_error.hpp"
#include "dtpp/core/error.hpp"
#include "dtpp/ros/planner_node.hpp"
#include "dtpp/ros/planner_watchdog.hpp"
#include "dtpp/ros/robot_claim.hpp"
#include "dtpp/runtime/planner_runtime.hpp"

namespace {

// "planner_<id>" for a `_robot_id:=<id>` argument (digits only), else "planner_node".
std::string defaultNodeName(int argc, char** argv) {
  const char* prefix = "_robot_id:=";
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], prefix, std::strlen(prefix)) != 0) continue;
    const std::string id = argv[i] + std::strlen(prefix);
    if (!id.empty() && id.find_first_not_of("0123456789") == std::string::npos)
      return "planner_" + id;
  }
  return "planner_node";
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, defaultNodeName(argc, argv), ros::init_options::NoSigintHandler);
  dtpp::installStopSignalHandlers();  // Ctrl-C stops the planning loop, not only roscpp
  ros::NodeHandle nh, pnh("~");
  ros::AsyncSpinner spinner(
      1);  // observation, odometry and task callbacks beside the planning loop
  spinner.start();
  try {
    dtpp::PlannerNode node(nh, pnh);
    return node.run();
  } catch (const dtpp::RuntimeDeath& e) {
    ROS_WARN("planner_node: %s (~die_at_step): exiting without cleanup", e.what());
    std::_Exit(9);  // like a crash: no destructor, no goodbye message
  } catch (const dtpp::InputError& e) {
    ROS_FATAL("%s", e.what());
    return 2;
  } catch (const dtpp::DuplicateRobot& e) {
    ROS_FATAL("%s: %s", ros::this_node::getName().c_str(), e.what());
    return 6;
  } catch (const dtpp::TeamTimeout& e) {
    ROS_FATAL("team time-out: %s", e.what());
    return 4;
  } catch (const dtpp::TeamExcluded& e) {
    ROS_FATAL("excluded from the team: %s", e.what());
    return 5;
  } catch (const std::exception& e) {
    ROS_FATAL("planner_node: %s", e.what());
    return 1;
  }
}
