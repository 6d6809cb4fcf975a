// trace_player: rosrun dtpp trace_player _scenario:=S.yaml _trace:=T.jsonl [_rate:=2] [_loop:=true]
#include <ros/ros.h>

#include "dtpp/core/error.hpp"
#include "dtpp/ros/trace_player.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "trace_player");
  ros::NodeHandle nh, pnh("~");
  try {
    dtpp::TracePlayer player(nh, pnh);
    ros::spin();
  } catch (const dtpp::InputError& e) {
    ROS_FATAL("%s", e.what());
    return 2;
  } catch (const std::exception& e) {
    ROS_FATAL("trace_player: %s", e.what());
    return 1;
  }
  return 0;
}
