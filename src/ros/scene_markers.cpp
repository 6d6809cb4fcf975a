#include "dtpp/ros/scene_markers.hpp"

#include <algorithm>
#include <cmath>

#include "dtpp/core/error.hpp"
#include "dtpp/ros/ros_names.hpp"

namespace dtpp {
namespace {

bool startsWith(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

std::string cellText(const Cell& c) {
  return "[" + std::to_string(c.x) + ", " + std::to_string(c.y) + "]";
}

// The legend label buildGridScene gives a robot, so snapshots read like dtpp_render's pictures.
std::string robotLegendLabel(const RobotView& rb) {
  std::string label =
      "R" + std::to_string(rb.id) + (rb.kind == RobotKind::kSegway ? " segway" : " turtlebot");
  label += rb.commitment ? " \u2192 task " + std::to_string(*rb.commitment) : " \u00b7 idle";
  return label;
}

SceneMarker textMarker(int id, const Eigen::Vector3d& at, double height, const std::string& s,
                       const Rgba& color) {
  SceneMarker m;
  m.ns = kSceneInfoNs;
  m.id = id;
  m.type = MarkerType::kTextViewFacing;
  m.position = at;
  m.scale = Eigen::Vector3d::Constant(height);
  m.text = s;
  m.color = color;
  return m;
}

void checkTruthSize(const GridWorld& w, const std::vector<bool>& true_blocked) {
  if (static_cast<int>(true_blocked.size()) != w.numUncertain())
    throw InputError(
        "scene", "true_blocked", std::to_string(true_blocked.size()) + " values",
        "needs one value per uncertain cell (" + std::to_string(w.numUncertain()) + ")");
}

// A red cross on the top face of every truly blocked uncertain cell's block (visible through a
// translucent block and on an opaque one), or nothing when no cell is blocked.
std::optional<SceneMarker> truthMarker(const GridWorld& w, double cs, const Eigen::Vector2d& origin,
                                       const SceneStyle& style,
                                       const std::vector<bool>& true_blocked) {
  checkTruthSize(w, true_blocked);
  SceneMarker cross;
  cross.ns = kTruthNs;
  cross.type = MarkerType::kLineList;
  cross.scale = Eigen::Vector3d::Constant(0.05 * cs);
  cross.color = SceneColors::obstacle();
  const double z = std::max(0.01, style.block_height) * cs + 0.012 * cs, r = 0.28 * cs;
  for (int i = 0; i < w.numUncertain(); ++i) {
    if (!true_blocked[i]) continue;
    const Eigen::Vector3d c =
        cellCenter(w.uncertainCell(i), cs, z) + Eigen::Vector3d(origin.x(), origin.y(), 0.0);
    cross.points.insert(cross.points.end(),
                        {c + Eigen::Vector3d(-r, -r, 0), c + Eigen::Vector3d(r, r, 0),
                         c + Eigen::Vector3d(-r, r, 0), c + Eigen::Vector3d(r, -r, 0)});
  }
  if (cross.points.empty()) return std::nullopt;
  return cross;
}

}  // namespace

SceneLayer layerOfNamespace(const std::string& ns) {
  if (startsWith(ns, "robot_") || startsWith(ns, "commitment") || ns == "next_cells" ||
      ns == "next_moves" || ns == kLegendNs)
    return SceneLayer::kRobots;
  if (startsWith(ns, "goal")) return SceneLayer::kTasks;
  return SceneLayer::kWorld;
}

std::vector<SceneMarker> sceneLayerMarkers(const GridSceneState& st,
                                           const std::set<SceneLayer>& layers,
                                           const SceneStyle& style,
                                           const std::vector<bool>& true_blocked) {
  const GridWorld& w = st.world;
  if (!true_blocked.empty() && static_cast<int>(true_blocked.size()) != w.numUncertain())
    throw InputError(
        "scene", "true_blocked", std::to_string(true_blocked.size()) + " values",
        "needs one value per uncertain cell (" + std::to_string(w.numUncertain()) + ")");
  const Scene scene = buildGridScene(st, style);
  std::map<AgentId, const RobotView*> robots;
  for (const RobotView& rb : st.robots) robots[rb.id] = &rb;

  std::vector<SceneMarker> out;
  for (const SceneMarker& m : scene.markers) {
    if (!layers.count(layerOfNamespace(m.ns))) continue;
    out.push_back(m);
    if (m.ns == "robot_footprints") {
      auto it = robots.find(m.id);
      if (it == robots.end()) continue;
      SceneMarker label = textMarker(m.id, m.position, 0.15 * st.cell_size,
                                     robotLegendLabel(*it->second), m.color.withAlpha(1.0f));
      label.ns = kLegendNs;
      out.push_back(label);
    }
  }
  if (!layers.count(SceneLayer::kWorld)) return out;

  const double cs = st.cell_size;
  if (!true_blocked.empty()) {
    std::optional<SceneMarker> cross = truthMarker(w, cs, st.origin, style, true_blocked);
    if (cross) out.push_back(*cross);
  }
  // Title north of the grid, where the default oblique view (from the south) reads it.
  const double north = st.origin.y() + w.height() * cs + 0.6 * cs;
  const double mid_x = st.origin.x() + 0.5 * w.width() * cs;
  out.push_back(
      textMarker(0, {mid_x, north, 0.7 * cs}, 0.35 * cs, scene.title, scene.overlay.text));
  if (!scene.subtitle.empty())
    out.push_back(
        textMarker(1, {mid_x, north, 0.25 * cs}, 0.2 * cs, scene.subtitle, scene.overlay.text));
  return out;
}

std::vector<SceneMarker> truthLayerMarkers(const Scenario& scenario,
                                           const std::vector<bool>& true_blocked,
                                           const SceneStyle& style) {
  std::optional<SceneMarker> cross =
      truthMarker(scenario.world, scenario.cell_size,
                  {scenario.frame.origin_x, scenario.frame.origin_y}, style, true_blocked);
  if (!cross) return {};
  return {*cross};
}

GridSceneState liveSceneState(const Scenario& scenario, const std::vector<double>& belief,
                              const std::vector<LiveRobot>& robots,
                              const std::vector<TaskView>& tasks, Time t) {
  GridSceneState st;
  st.world = scenario.world;
  st.cell_size = scenario.cell_size;
  st.origin = {scenario.frame.origin_x, scenario.frame.origin_y};
  st.t = t;
  st.name = scenario.name;
  st.belief = belief;
  if (st.belief.empty())
    for (int i = 0; i < scenario.world.numUncertain(); ++i)
      st.belief.push_back(scenario.world.priorBlocked(i));
  const double cs = scenario.cell_size;
  for (const LiveRobot& lr : robots) {
    const std::string field = "robot " + std::to_string(lr.id);
    const AgentSpec* spec = scenario.agent(lr.id);
    if (!spec)
      throw InputError("scene", field, std::to_string(lr.id),
                       "no agent of scenario '" + scenario.source_file + "' has this id");
    RobotView rv;
    rv.id = lr.id;
    rv.kind = parseRobotKind(spec->kind, scenario.source_file, "agents.kind");
    rv.color_index = static_cast<int>(spec - scenario.agents.data());
    rv.commitment = lr.commitment;
    if (lr.position) {
      rv.position = *lr.position;
    } else if (lr.cell) {
      if (!scenario.world.inside(*lr.cell))
        throw InputError("scene", field + ".cell", cellText(*lr.cell), "is outside the grid");
      rv.position = cellCenter(*lr.cell, cs).head<2>() + st.origin;
    } else {
      throw InputError("scene", field, "", "needs a cell or a position");
    }
    if (lr.next_cell && scenario.world.inside(*lr.next_cell)) rv.next_cell = lr.next_cell;
    if (lr.yaw) {
      rv.yaw = *lr.yaw;
    } else if (rv.next_cell) {
      const Eigen::Vector2d d = cellCenter(*rv.next_cell, cs).head<2>() + st.origin - rv.position;
      if (d.norm() > 1e-9) rv.yaw = std::atan2(d.y(), d.x());
    }
    st.robots.push_back(rv);
  }
  for (const TaskView& tv : tasks) {
    for (const Cell& c : tv.goal)
      if (!scenario.world.inside(c))
        throw InputError("scene", "task " + std::to_string(tv.id) + ".goal", cellText(c),
                         "is outside the grid");
    st.tasks.push_back(tv);
  }
  return st;
}

std::vector<double> beliefMarginals(const Belief& belief, int num_uncertain) {
  std::vector<double> p;
  for (int i = 0; i < num_uncertain; ++i) p.push_back(blockedMarginal(belief, i));
  return p;
}

std::vector<TaskView> taskViews(const std::map<TaskId, ActiveTask>& tasks, Time t) {
  std::vector<TaskView> views;
  for (const auto& [id, task] : tasks) views.push_back({id, task.task.goal, task.task.tf - t, {}});
  return views;
}

std::vector<TaskView> taskViews(const std::map<TaskId, ActiveTask>& tasks, Time t,
                                const GridWorld& world, const Belief& belief) {
  std::vector<TaskView> views = taskViews(tasks, t);
  for (TaskView& v : views) {
    const std::vector<int>& candidates = tasks.at(v.id).task.goal_candidates;
    if (candidates.empty()) continue;
    v.goal_belief.assign(v.goal.size(), 1.0);
    for (int j : candidates) {
      if (j < 0 || j >= world.numGoalCandidates()) continue;  // checked on admission already
      v.goal.push_back(world.goalCandidate(j).cell);
      v.goal_belief.push_back(blockedMarginal(belief, world.numUncertain() + j));
    }
  }
  return views;
}

visualization_msgs::Marker toMarkerMsg(const SceneMarker& m, const ros::Time& stamp) {
  visualization_msgs::Marker msg;
  msg.header.frame_id = ros_names::kMapFrame;
  msg.header.stamp = stamp;
  msg.ns = m.ns;
  msg.id = m.id;
  msg.type = static_cast<int>(m.type);
  msg.action = visualization_msgs::Marker::ADD;
  msg.pose.position.x = m.position.x();
  msg.pose.position.y = m.position.y();
  msg.pose.position.z = m.position.z();
  msg.pose.orientation.x = m.orientation.x();
  msg.pose.orientation.y = m.orientation.y();
  msg.pose.orientation.z = m.orientation.z();
  msg.pose.orientation.w = m.orientation.w();
  msg.scale.x = m.scale.x();
  msg.scale.y = m.scale.y();
  msg.scale.z = m.scale.z();
  msg.color.r = m.color.r;
  msg.color.g = m.color.g;
  msg.color.b = m.color.b;
  msg.color.a = m.color.a;
  msg.points.reserve(m.points.size());
  for (const Eigen::Vector3d& p : m.points) {
    geometry_msgs::Point q;
    q.x = p.x();
    q.y = p.y();
    q.z = p.z();
    msg.points.push_back(q);
  }
  msg.colors.reserve(m.colors.size());
  for (const Rgba& c : m.colors) {
    std_msgs::ColorRGBA q;
    q.r = c.r;
    q.g = c.g;
    q.b = c.b;
    q.a = c.a;
    msg.colors.push_back(q);
  }
  msg.text = m.text;
  msg.frame_locked = false;
  return msg;
}

std::optional<SceneMarker> fromMarkerMsg(const visualization_msgs::Marker& msg) {
  if (msg.type < static_cast<int>(MarkerType::kArrow) ||
      msg.type > static_cast<int>(MarkerType::kTriangleList))
    return std::nullopt;
  SceneMarker m;
  m.ns = msg.ns;
  m.id = msg.id;
  m.type = static_cast<MarkerType>(msg.type);
  m.position = {msg.pose.position.x, msg.pose.position.y, msg.pose.position.z};
  m.orientation = Eigen::Quaterniond(msg.pose.orientation.w, msg.pose.orientation.x,
                                     msg.pose.orientation.y, msg.pose.orientation.z);
  // rviz treats an all-zero quaternion as identity (with a warning); so do we.
  if (m.orientation.coeffs().norm() < 1e-9) m.orientation = Eigen::Quaterniond::Identity();
  m.orientation.normalize();
  m.scale = {msg.scale.x, msg.scale.y, msg.scale.z};
  m.color = {msg.color.r, msg.color.g, msg.color.b, msg.color.a};
  m.points.reserve(msg.points.size());
  for (const geometry_msgs::Point& p : msg.points) m.points.emplace_back(p.x, p.y, p.z);
  m.colors.reserve(msg.colors.size());
  for (const std_msgs::ColorRGBA& c : msg.colors) m.colors.push_back({c.r, c.g, c.b, c.a});
  m.text = msg.text;
  return m;
}

visualization_msgs::MarkerArray MarkerLayer::update(const std::vector<SceneMarker>& markers,
                                                    const ros::Time& stamp) {
  visualization_msgs::MarkerArray out;
  std::set<std::pair<std::string, int>> now;
  for (const SceneMarker& m : markers) now.insert({m.ns, m.id});
  for (const auto& key : shown_) {
    if (now.count(key)) continue;
    visualization_msgs::Marker del;
    del.header.frame_id = ros_names::kMapFrame;
    del.header.stamp = stamp;
    del.ns = key.first;
    del.id = key.second;
    del.action = visualization_msgs::Marker::DELETE;
    out.markers.push_back(del);
  }
  for (const SceneMarker& m : markers) out.markers.push_back(toMarkerMsg(m, stamp));
  shown_ = std::move(now);
  return out;
}

visualization_msgs::MarkerArray MarkerLayer::clear(const ros::Time& stamp) {
  return update({}, stamp);
}

}  // namespace dtpp
