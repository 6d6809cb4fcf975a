// snapshot_node: rosrun dtpp snapshot_node _output_dir:=DIR [_period:=1.0] [_width:=1280] ...
// then `rosservice call /snapshot_node/snap` for a picture on request.
#include <ros/ros.h>

#include "dtpp/core/error.hpp"
#include "dtpp/ros/snapshot_node.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "snapshot_node");
  ros::NodeHandle nh, pnh("~");
  try {
    dtpp::SnapshotNode node(nh, pnh);
    ros::spin();
    node.snapOnExit();
  } catch (const dtpp::InputError& e) {
    ROS_FATAL("%s", e.what());
    return 2;
  } catch (const std::exception& e) {
    ROS_FATAL("snapshot_node: %s", e.what());
    return 1;
  }
  return 0;
}
