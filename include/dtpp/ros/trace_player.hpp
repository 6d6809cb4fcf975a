#pragma once
// trace_player: replays a dtpp_run trace (JSON Lines, docs/render.md "Trace format read") onto
// /dtpp/markers at a given rate, so a recorded run can be watched in rviz (rviz/dtpp.rviz) or
// captured by snapshot_node. Every frame is the same set of markers dtpp_render draws for that
// step (scene_markers.hpp). Parameters: docs/render_live.md.

#include <ros/ros.h>
#include <visualization_msgs/MarkerArray.h>

#include <vector>

#include "dtpp/core/types.hpp"
#include "dtpp/ros/scene_markers.hpp"

namespace dtpp {

class TracePlayer {
 public:
  /// Loads the scenario and the trace and builds every frame up front, so a bad trace fails
  /// before anything is published. Throws InputError naming the file, field and value.
  TracePlayer(ros::NodeHandle& nh, ros::NodeHandle& private_nh);

  /// Steps that will be played, in order.
  const std::vector<Time>& steps() const { return steps_; }

 private:
  void onTimer(const ros::WallTimerEvent&);

  std::vector<Time> steps_;
  std::vector<std::vector<SceneMarker>> frames_;
  MarkerLayer layer_;
  size_t next_ = 0;
  bool loop_ = false;
  ros::Publisher pub_;
  ros::WallTimer timer_;
};

}  // namespace dtpp
