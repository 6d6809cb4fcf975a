#include "dtpp/ros/snapshot_node.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <regex>

#include "dtpp/core/error.hpp"
#include "dtpp/ros/param_loader.hpp"
#include "dtpp/ros/ros_names.hpp"
#include "dtpp/ros/scene_markers.hpp"

namespace dtpp {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

// First free number after the highest existing PREFIX_NNNN.png, so a restarted node never
// overwrites the pictures of an earlier run.
int nextFreeIndex(const std::string& dir, const std::string& prefix) {
  namespace fs = std::filesystem;
  const std::regex pattern(prefix + "_([0-9]+)\\.png");
  int next = 0;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    std::smatch m;
    const std::string name = entry.path().filename().string();
    if (std::regex_match(name, m, pattern)) next = std::max(next, std::stoi(m[1].str()) + 1);
  }
  return next;
}

}  // namespace

SnapshotNode::SnapshotNode(ros::NodeHandle& nh, ros::NodeHandle& pnh) : tf_listener_(tf_buffer_) {
  const ParamLoader p(pnh);
  fixed_frame_ = p.get<std::string>("fixed_frame", ros_names::kMapFrame);
  output_dir_ = p.get<std::string>("output_dir", "dtpp_snapshots");
  prefix_ = p.get<std::string>("prefix", "snapshot");
  if (prefix_.empty() || prefix_.find('/') != std::string::npos ||
      !std::regex_match(prefix_, std::regex("[A-Za-z0-9_.-]+")))
    p.fail("prefix", prefix_, "must be a non-empty file name of letters, digits, '_', '.', '-'");
  const double period = p.getInRange("period", 0.0, 0.0, 86400.0);
  only_changed_ = p.get<bool>("only_changed", true);
  snap_on_exit_ = p.get<bool>("snap_on_exit", true);

  RenderOptions ro;
  ro.width = p.get<int>("width", 1280);
  ro.height = p.get<int>("height", 720);
  if (ro.width < 1 || ro.width > 8192) p.fail("width", std::to_string(ro.width), "must be 1..8192");
  if (ro.height < 1 || ro.height > 8192)
    p.fail("height", std::to_string(ro.height), "must be 1..8192");
  ro.supersample = p.get<int>("supersample", 2);
  if (ro.supersample < 1 || ro.supersample > 4)
    p.fail("supersample", std::to_string(ro.supersample), "must be 1..4");
  ro.text_scale = p.getInRange("text_scale", 1.0, 0.1, 10.0);
  ro.font_path = p.get<std::string>("font", ro.font_path);
  ro.bold_font_path = p.get<std::string>("bold_font", ro.bold_font_path);
  scene_options_.legend = p.get<bool>("legend", true);
  ro.legend = scene_options_.legend;
  const std::string theme = p.get<std::string>("theme", "rviz");
  scene_options_.theme = parseTheme(theme, ros::this_node::getName(), "~theme");

  const std::string view = p.get<std::string>("view", "oblique");
  if (view == "oblique")
    view_ = CameraMode::kOrbit;
  else if (view == "top")
    view_ = CameraMode::kTopDown;
  else
    p.fail("view", view, "must be 'oblique' or 'top'");
  yaw_ = p.getInRange("yaw_deg", -77.3493, -360.0, 360.0) * kDegToRad;
  pitch_ = p.getInRange("pitch_deg", 51.5662, 0.01, 90.0) * kDegToRad;
  fov_ = p.getInRange("fov_deg", 45.0, 5.0, 150.0) * kDegToRad;
  distance_ = p.getInRange("distance", 0.0, 0.0, 1e6);
  if (pnh.hasParam("focus_x") || pnh.hasParam("focus_y") || pnh.hasParam("focus_z")) {
    has_focus_ = true;
    focus_ = {p.get<double>("focus_x", 0.0), p.get<double>("focus_y", 0.0),
              p.get<double>("focus_z", 0.0)};
  }

  std::error_code ec;
  std::filesystem::create_directories(output_dir_, ec);
  if (!std::filesystem::is_directory(output_dir_))
    p.fail("output_dir", output_dir_, "cannot create the directory");
  next_index_ = nextFreeIndex(output_dir_, prefix_);

  renderer_ = std::make_unique<OffscreenRenderer>(ro);
  markers_sub_ = nh.subscribe(ros_names::kMarkersTopic, 20, &SnapshotNode::onMarkers, this);
  snap_srv_ = pnh.advertiseService("snap", &SnapshotNode::onSnap, this);
  if (period > 0.0) timer_ = nh.createTimer(ros::Duration(period), &SnapshotNode::onTimer, this);
  ROS_INFO("snapshot_node: %dx%d, %s, writing %s/%s_NNNN.png from %04d%s", ro.width, ro.height,
           renderer_->glRenderer().c_str(), output_dir_.c_str(), prefix_.c_str(), next_index_,
           period > 0.0 ? (", every " + std::to_string(period) + " s").c_str() : "");
}

bool SnapshotNode::toFixedFrame(const visualization_msgs::Marker& msg, SceneMarker& marker) {
  const std::string& frame = msg.header.frame_id;
  if (frame.empty() || frame == fixed_frame_ || frame == "/" + fixed_frame_) return true;
  try {
    // The latest transform, as rviz does for markers that are not frame-locked once time passed.
    const geometry_msgs::Transform tf =
        tf_buffer_.lookupTransform(fixed_frame_, frame, ros::Time(0)).transform;
    const Eigen::Quaterniond q(tf.rotation.w, tf.rotation.x, tf.rotation.y, tf.rotation.z);
    marker.position = q.normalized() * marker.position +
                      Eigen::Vector3d(tf.translation.x, tf.translation.y, tf.translation.z);
    marker.orientation = q.normalized() * marker.orientation;
    return true;
  } catch (const tf2::TransformException& e) {
    ROS_WARN_THROTTLE(5.0, "snapshot_node: marker %s/%d skipped: %s", msg.ns.c_str(), msg.id,
                      e.what());
    return false;
  }
}

void SnapshotNode::onMarkers(const visualization_msgs::MarkerArray::ConstPtr& msg) {
  const ros::Time now = ros::Time::now();
  for (const visualization_msgs::Marker& m : msg->markers) {
    switch (m.action) {
      case visualization_msgs::Marker::ADD: {  // ADD == MODIFY
        std::optional<SceneMarker> sm = fromMarkerMsg(m);
        if (!sm) {
          ROS_WARN_THROTTLE(5.0, "snapshot_node: marker %s/%d has unknown type %d", m.ns.c_str(),
                            m.id, m.type);
          break;
        }
        if (!toFixedFrame(m, *sm)) break;
        store_.add(*sm, m.lifetime.isZero() ? ros::Time() : now + m.lifetime);
        break;
      }
      case visualization_msgs::Marker::DELETE:
        store_.erase(m.ns, m.id);
        break;
      case visualization_msgs::Marker::DELETEALL:
        store_.clear();
        break;
      default:
        ROS_WARN_THROTTLE(5.0, "snapshot_node: marker %s/%d has unknown action %d", m.ns.c_str(),
                          m.id, m.action);
    }
  }
}

CameraParams SnapshotNode::camera(const Scene& scene) const {
  CameraParams c = defaultMarkerCamera(scene, view_);
  c.yaw = yaw_;
  c.pitch = pitch_;
  c.fov_y = fov_;
  if (has_focus_) c.focal_point = focus_;
  if (distance_ > 0.0) {
    c.distance = distance_;
    c.ortho_half_height = distance_;
    c.auto_fit = false;
  }
  return c;
}

std::string SnapshotNode::snap() {
  store_.expire(ros::Time::now());
  if (store_.empty()) throw std::runtime_error("no markers on /dtpp/markers yet");
  const auto start = std::chrono::steady_clock::now();
  const Scene scene = sceneFromMarkers(store_.markers(), scene_options_);
  const RenderResult result = renderer_->render(scene, camera(scene));
  char name[64];
  std::snprintf(name, sizeof(name), "_%04d.png", next_index_);
  const std::string path = (std::filesystem::path(output_dir_) / (prefix_ + name)).string();
  writePng(path, result.image);
  ++next_index_;
  snapped_version_ = store_.version();
  snapped_once_ = true;
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  ROS_INFO("snapshot_node: wrote %s (%zu markers, %.0f ms)", path.c_str(), scene.markers.size(),
           ms);
  return path;
}

std::string SnapshotNode::snapOnExit() {
  if (!snap_on_exit_ || store_.empty()) return "";
  if (snapped_once_ && store_.version() == snapped_version_) return "";
  try {
    return snap();
  } catch (const std::exception& e) {
    ROS_ERROR("snapshot_node: final snapshot failed: %s", e.what());
    return "";
  }
}

void SnapshotNode::onTimer(const ros::TimerEvent&) {
  store_.expire(ros::Time::now());
  if (store_.empty()) {
    ROS_INFO_THROTTLE(10.0, "snapshot_node: waiting for markers on /dtpp/markers");
    return;
  }
  if (only_changed_ && snapped_once_ && store_.version() == snapped_version_) return;
  try {
    snap();
  } catch (const std::exception& e) {
    ROS_ERROR_THROTTLE(5.0, "snapshot_node: %s", e.what());
  }
}

bool SnapshotNode::onSnap(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  try {
    res.message = snap();
    res.success = true;
  } catch (const std::exception& e) {
    res.success = false;
    res.message = e.what();
  }
  return true;
}

}  // namespace dtpp
