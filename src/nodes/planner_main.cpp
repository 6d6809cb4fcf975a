// planner_node: rosrun dtpp planner_node _robot_id:=2 _scenario:=FILE [_lcm_url:=...]
// Exit status: 0 done, 2 bad parameter, 3 digest mismatches, 4 not admitted in time (joining),
// 5 dropped by the team, 1 other errors; ~die_at_step (debug) ends the process at once with 9.
#include <ros/ros.h>

#include <cstdlib>

#include "dtpp/comm/transport_error.hpp"
#include "dtpp/core/error.hpp"
#include "dtpp/ros/planner_node.hpp"
#include "dtpp/runtime/planner_runtime.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "planner_node");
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
