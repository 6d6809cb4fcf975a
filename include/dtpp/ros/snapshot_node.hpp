#pragma once
// snapshot_node (issue 8, "Live"): renders what rviz would show of /dtpp/markers offscreen
// (OSMesa, no display) to numbered PNGs, on a timer (~period) and on request (service ~snap,
// std_srvs/Trigger, whose message is the PNG's path). Parameters: docs/render_live.md.

#include <ros/ros.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include <memory>
#include <string>

#include "dtpp/render/offscreen_renderer.hpp"
#include "dtpp/ros/marker_scene.hpp"

namespace dtpp {

class SnapshotNode {
 public:
  /// Reads the parameters, creates the output directory and the OSMesa context. Throws
  /// InputError for bad parameters or an output directory that cannot be created, RenderError
  /// if OSMesa fails.
  SnapshotNode(ros::NodeHandle& nh, ros::NodeHandle& private_nh);

  /// Renders the current markers to the next numbered PNG and returns its path. Throws
  /// std::runtime_error if no marker has arrived yet or the PNG cannot be written.
  std::string snap();
  /// The final picture when the node stops (~snap_on_exit), if the scene changed since the
  /// last one; returns the path or an empty string.
  std::string snapOnExit();

 private:
  void onMarkers(const visualization_msgs::MarkerArray::ConstPtr& msg);
  void onTimer(const ros::TimerEvent&);
  bool onSnap(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);
  /// The marker's pose in the fixed frame; false if tf2 has no transform yet.
  bool toFixedFrame(const visualization_msgs::Marker& msg, SceneMarker& marker);
  CameraParams camera(const Scene& scene) const;

  std::string fixed_frame_ = "map";
  std::string output_dir_, prefix_ = "snapshot";
  int next_index_ = 0;
  bool only_changed_ = true, snap_on_exit_ = true;
  MarkerSceneOptions scene_options_;
  CameraMode view_ = CameraMode::kOrbit;
  double yaw_ = -1.35, pitch_ = 0.9, fov_ = 0.785398, distance_ = 0.0;
  bool has_focus_ = false;
  Eigen::Vector3d focus_ = Eigen::Vector3d::Zero();
  std::unique_ptr<OffscreenRenderer> renderer_;
  MarkerStore store_;
  unsigned long snapped_version_ = 0;
  bool snapped_once_ = false;
  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;
  ros::Subscriber markers_sub_;
  ros::ServiceServer snap_srv_;
  ros::Timer timer_;
};

}  // namespace dtpp
