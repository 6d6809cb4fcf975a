#include "dtpp/ros/trace_player.hpp"

#include "dtpp/core/error.hpp"
#include "dtpp/core/scenario.hpp"
#include "dtpp/render/trace_scene.hpp"
#include "dtpp/ros/param_loader.hpp"
#include "dtpp/ros/ros_names.hpp"

namespace dtpp {

TracePlayer::TracePlayer(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
  const ParamLoader p(pnh);
  const Scenario scenario = loadScenario(p.requiredString("scenario"));
  const std::string trace_path = p.requiredString("trace");
  const Trace trace = loadTrace(trace_path);
  const double rate = p.getInRange("rate", 1.0, 0.001, 1000.0);
  loop_ = p.get<bool>("loop", false);
  const bool truth = p.get<bool>("truth", false);
  SceneStyle style;
  style.theme =
      parseTheme(p.get<std::string>("theme", "rviz"), ros::this_node::getName(), "~theme");
  style.belief_labels = p.get<bool>("belief_labels", false);
  const int first = p.get<int>("first", trace.records.front().t);
  const int last = p.get<int>("last", trace.records.back().t);
  if (last < first)
    p.fail("last", std::to_string(last),
           "must not be smaller than ~first (" + std::to_string(first) + ")");

  for (size_t i = 0; i < trace.records.size(); ++i) {
    const TraceRecord& rec = trace.records[i];
    if (rec.t < first || rec.t > last) continue;
    const GridSceneState st = sceneStateFromTrace(scenario, trace, i);
    if (truth && static_cast<int>(rec.true_blocked.size()) != scenario.world.numUncertain())
      throw InputError(trace_path + ":" + std::to_string(rec.line), "true_blocked",
                       std::to_string(rec.true_blocked.size()) + " values",
                       "~truth needs one value per uncertain cell");
    frames_.push_back(
        sceneLayerMarkers(st, {SceneLayer::kWorld, SceneLayer::kTasks, SceneLayer::kRobots}, style,
                          truth ? rec.true_blocked : std::vector<bool>{}));
    steps_.push_back(rec.t);
  }
  if (frames_.empty())
    p.fail("first", std::to_string(first),
           "no record of '" + trace_path + "' lies in [~first, ~last] = [" + std::to_string(first) +
               ", " + std::to_string(last) + "]");

  // Latched: rviz or snapshot_node started later still get the current frame (complete, see
  // MarkerLayer).
  pub_ = nh.advertise<visualization_msgs::MarkerArray>(ros_names::kMarkersTopic, 1, true);
  timer_ = nh.createWallTimer(ros::WallDuration(1.0 / rate), &TracePlayer::onTimer, this);
  ROS_INFO("trace_player: %zu steps (t = %d..%d) of %s at %.3g Hz%s", steps_.size(), steps_.front(),
           steps_.back(), trace_path.c_str(), rate, loop_ ? ", looping" : "");
  onTimer(ros::WallTimerEvent());
}

void TracePlayer::onTimer(const ros::WallTimerEvent&) {
  if (next_ >= frames_.size()) {
    if (!loop_) return;
    next_ = 0;
  }
  pub_.publish(layer_.update(frames_[next_], ros::Time::now()));
  ROS_DEBUG("trace_player: t = %d", steps_[next_]);
  if (++next_ == frames_.size() && !loop_) {
    timer_.stop();
    ROS_INFO("trace_player: done, holding t = %d", steps_.back());
  }
}

}  // namespace dtpp
