#include "dtpp/render/grid_scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "dtpp/core/error.hpp"
#include "dtpp/render/robot_markers.hpp"

namespace dtpp {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct ThemeColors {
  Rgba background, grid, free_tile, label, halo, panel, panel_border, neutral;
};

ThemeColors themeColors(Theme theme) {
  if (theme == Theme::kPaper)
    return {rgba8(255, 255, 255), rgba8(140, 140, 146, 170), rgba8(222, 224, 228),
            rgba8(20, 20, 24),    rgba8(255, 255, 255, 220), rgba8(255, 255, 255, 235),
            rgba8(150, 150, 155), rgba8(90, 90, 95)};
  return {rgba8(48, 48, 48),    rgba8(160, 160, 164, 128), rgba8(120, 122, 126),
          rgba8(255, 255, 255), rgba8(0, 0, 0, 210),       rgba8(28, 28, 32, 220),
          rgba8(110, 110, 118), rgba8(200, 200, 205)};
}

std::string formatBelief(double p) {
  char buf[16];
  std::snprintf(buf, sizeof(buf), "%.2f", p);
  return buf;
}

SceneMarker marker(const std::string& ns, int id, MarkerType type) {
  SceneMarker m;
  m.ns = ns;
  m.id = id;
  m.type = type;
  return m;
}

SceneMarker text(const std::string& ns, int id, const Eigen::Vector3d& at, double height,
                 const std::string& s, const Rgba& color) {
  SceneMarker m = marker(ns, id, MarkerType::kTextViewFacing);
  m.position = at;
  m.scale = {height, height, height};
  m.text = s;
  m.color = color;
  return m;
}

// Closed square outline of a cell, inset by `inset` metres, at height z.
SceneMarker cellOutline(const std::string& ns, int id, const Cell& c, double cs, double inset,
                        double z, double width, const Rgba& color) {
  SceneMarker m = marker(ns, id, MarkerType::kLineStrip);
  const double x0 = c.x * cs + inset, x1 = (c.x + 1) * cs - inset;
  const double y0 = c.y * cs + inset, y1 = (c.y + 1) * cs - inset;
  m.points = {{x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}, {x0, y0, z}};
  m.scale = {width, width, width};
  m.color = color;
  return m;
}

// A flat pentagonal prism (the paper's goal marker) as a triangle list.
SceneMarker pentagon(const std::string& ns, int id, const Eigen::Vector3d& c, double radius,
                     double height, const Rgba& color) {
  SceneMarker m = marker(ns, id, MarkerType::kTriangleList);
  m.position = c;
  m.color = color;
  std::vector<Eigen::Vector3d> ring;
  for (int i = 0; i < 5; ++i) {
    const double a = kPi / 2 + 2 * kPi * i / 5;
    ring.emplace_back(radius * std::cos(a), radius * std::sin(a), 0.0);
  }
  const Eigen::Vector3d top(0, 0, height);
  for (int i = 0; i < 5; ++i) {
    const Eigen::Vector3d& a = ring[i];
    const Eigen::Vector3d& b = ring[(i + 1) % 5];
    m.points.insert(m.points.end(), {top, a + top, b + top});  // top face
    m.points.insert(m.points.end(), {a, b, b + top});          // side
    m.points.insert(m.points.end(), {a, b + top, a + top});
  }
  return m;
}

double robotScale(RobotKind kind, double cell_size) {
  const double footprint = kind == RobotKind::kSegway ? kSegwayFootprint : kTurtlebotFootprint;
  // Schematic rather than true scale: the footprint fills about 70 % of a cell, so both kinds
  // read clearly at any zoom.
  return 0.7 * cell_size / footprint;
}

}  // namespace

RobotKind parseRobotKind(const std::string& kind, const std::string& source,
                         const std::string& field) {
  if (kind == "segway") return RobotKind::kSegway;
  if (kind == "turtlebot") return RobotKind::kTurtlebot;
  throw InputError(source, field, kind, "must be 'segway' or 'turtlebot'");
}

Theme parseTheme(const std::string& name, const std::string& source, const std::string& field) {
  if (name == "rviz") return Theme::kRviz;
  if (name == "paper") return Theme::kPaper;
  throw InputError(source, field, name, "must be 'rviz' or 'paper'");
}

Eigen::Vector3d cellCenter(const Cell& c, double cell_size, double z) {
  return {(c.x + 0.5) * cell_size, (c.y + 0.5) * cell_size, z};
}

namespace {
// Moves every marker, the ground grid and the focus box by `d`.
void translateScene(Scene& scene, const Eigen::Vector3d& d) {
  for (SceneMarker& m : scene.markers) m.position += d;
  scene.grid.center += d;
  if (scene.focus) scene.focus->translate(d);
}
Scene buildGridSceneAtZero(const GridSceneState& st, const SceneStyle& style);
}  // namespace

Scene buildGridScene(const GridSceneState& st, const SceneStyle& style) {
  if (st.origin.isZero()) return buildGridSceneAtZero(st, style);
  // Built with cell [0, 0] at the map origin (robots moved there too), then placed at st.origin.
  GridSceneState local = st;
  for (RobotView& rb : local.robots) rb.position -= st.origin;
  local.origin.setZero();
  Scene scene = buildGridSceneAtZero(local, style);
  translateScene(scene, Eigen::Vector3d(st.origin.x(), st.origin.y(), 0.0));
  return scene;
}

namespace {

void checkBelief(const GridSceneState& st) {
  const GridWorld& w = st.world;
  if (static_cast<int>(st.belief.size()) != w.numUncertain())
    throw InputError(
        "scene", "belief", std::to_string(st.belief.size()) + " values",
        "needs one value per uncertain cell (" + std::to_string(w.numUncertain()) + ")");
  for (double b : st.belief)
    if (!(b >= 0.0 && b <= 1.0))
      throw InputError("scene", "belief", std::to_string(b), "must be in [0, 1]");
}

// Background, overlay colours and the ground grid.
Scene emptyScene(const GridWorld& w, double cs, const ThemeColors& tc, const SceneStyle& style) {
  Scene scene;
  scene.background = tc.background;
  scene.overlay.text = tc.label;
  scene.overlay.text_halo = tc.halo;
  scene.overlay.panel = tc.panel;
  scene.overlay.panel_border = tc.panel_border;
  scene.grid.cell_size = cs;
  scene.grid.cell_count_x = w.width() + 2 * style.grid_margin_cells;
  scene.grid.cell_count_y = w.height() + 2 * style.grid_margin_cells;
  scene.grid.center = {0.5 * w.width() * cs, 0.5 * w.height() * cs, 0.0};
  scene.grid.color = tc.grid;
  return scene;
}

void appendCells(std::vector<SceneMarker>& out, const GridWorld& w, double cs, double block_h,
                 const ThemeColors& tc) {
  // Floor tiles of the world's cells (a thin slab whose top sits just under the ground grid).
  SceneMarker tiles = marker("cells", 0, MarkerType::kCubeList);
  tiles.scale = {0.98 * cs, 0.98 * cs, 0.02 * cs};
  tiles.color = tc.free_tile;
  for (int y = 0; y < w.height(); ++y)
    for (int x = 0; x < w.width(); ++x)
      if (w.kind({x, y}) != CellKind::kObstacle)
        tiles.points.push_back(cellCenter({x, y}, cs, -0.013 * cs));
  if (!tiles.points.empty()) out.push_back(tiles);

  SceneMarker obstacles = marker("obstacles", 0, MarkerType::kCubeList);
  obstacles.scale = {0.98 * cs, 0.98 * cs, block_h};
  obstacles.color = SceneColors::obstacle();
  for (int y = 0; y < w.height(); ++y)
    for (int x = 0; x < w.width(); ++x)
      if (w.kind({x, y}) == CellKind::kObstacle)
        obstacles.points.push_back(cellCenter({x, y}, cs, 0.5 * block_h));
  if (!obstacles.points.empty()) out.push_back(obstacles);
}

void appendUncertain(std::vector<SceneMarker>& out, const GridSceneState& st, double cs,
                     double block_h, const ThemeColors& tc, const SceneStyle& style) {
  const GridWorld& w = st.world;
  // Uncertain cells: a block whose opacity is P(blocked), and an outline that stays visible
  // when the belief is near zero.
  for (int i = 0; i < w.numUncertain(); ++i) {
    const Cell& c = w.uncertainCell(i);
    const float belief = static_cast<float>(st.belief[i]);
    out.push_back(cellOutline("uncertain_outline", i, c, cs, 0.04 * cs, 0.004 * cs, 0.04 * cs,
                              SceneColors::uncertain().withAlpha(0.9f)));
    if (belief > 0.004f) {
      SceneMarker block = marker("uncertain", i, MarkerType::kCube);
      block.position = cellCenter(c, cs, 0.5 * block_h);
      block.scale = {0.96 * cs, 0.96 * cs, block_h};
      block.color = SceneColors::uncertain().withAlpha(belief);
      out.push_back(block);
    }
    if (style.belief_labels)
      out.push_back(text("belief", i, cellCenter(c, cs, block_h + 0.18 * cs), 0.17 * cs,
                         formatBelief(belief), tc.label));
  }
}

void appendGoals(std::vector<SceneMarker>& out, const GridSceneState& st, double cs,
                 const ThemeColors& tc, const SceneStyle& style) {
  // Goals: a tinted tile and a pentagon on every goal cell, the steps left above the first.
  for (const TaskView& task : st.tasks) {
    int k = 0;
    for (const Cell& c : task.goal) {
      const float p = k < static_cast<int>(task.goal_belief.size())
                          ? static_cast<float>(std::clamp(task.goal_belief[k], 0.0, 1.0))
                          : 1.0f;
      SceneMarker tint = marker("goal_tiles", task.id * 1000 + k, MarkerType::kCube);
      tint.position = cellCenter(c, cs, 0.004 * cs);
      tint.scale = {0.96 * cs, 0.96 * cs, 0.006 * cs};
      tint.color = SceneColors::goal().withAlpha(0.32f * p);
      out.push_back(tint);
      out.push_back(pentagon("goals", task.id * 1000 + k, cellCenter(c, cs, 0.004 * cs), 0.3 * cs,
                             0.06 * cs,
                             p < 1.0f ? SceneColors::goal().withAlpha(p) : SceneColors::goal()));
      ++k;
    }
    if (style.goal_labels && !task.goal.empty()) {
      Eigen::Vector3d centre = Eigen::Vector3d::Zero();
      for (const Cell& c : task.goal) centre += cellCenter(c, cs);
      centre /= static_cast<double>(task.goal.size());
      out.push_back(text("goal_time_left", task.id, centre + Eigen::Vector3d(0, 0, 0.45 * cs),
                         0.3 * cs, std::to_string(task.time_left), tc.label));
      // Offset north as well as up, so the two labels stay apart in a top-down view too.
      out.push_back(text("goal_task_id", task.id, centre + Eigen::Vector3d(0, 0.4 * cs, 1.0 * cs),
                         0.15 * cs, "task " + std::to_string(task.id), tc.label));
    }
  }
}

// The line from a robot to the goal cell of its task nearest to it: where it is heading.
void appendCommitment(std::vector<SceneMarker>& out, const RobotView& rb, const Rgba& col,
                      const std::map<TaskId, const TaskView*>& tasks_by_id, double cs) {
  const Eigen::Vector3d base(rb.position.x(), rb.position.y(), 0.0);
  auto it = tasks_by_id.find(*rb.commitment);
  if (it != tasks_by_id.end() && !it->second->goal.empty()) {
    // To the goal cell nearest to the robot: that is where it is heading.
    Eigen::Vector3d best = cellCenter(it->second->goal.front(), cs);
    for (const Cell& c : it->second->goal) {
      const Eigen::Vector3d p = cellCenter(c, cs);
      if ((p - base).norm() < (best - base).norm()) best = p;
    }
    SceneMarker line = marker("commitments", rb.id, MarkerType::kLineStrip);
    const double z = 0.07 * cs;
    line.points = {base + Eigen::Vector3d(0, 0, z), best + Eigen::Vector3d(0, 0, z)};
    line.scale = Eigen::Vector3d::Constant(0.05 * cs);
    line.color = col.withAlpha(0.95f);
    out.push_back(line);
    SceneMarker end = marker("commitment_ends", rb.id, MarkerType::kSphere);
    end.position = best + Eigen::Vector3d(0, 0, z);
    end.scale = Eigen::Vector3d::Constant(0.14 * cs);
    end.color = col;
    out.push_back(end);
  }
}

void appendNextCell(std::vector<SceneMarker>& out, const RobotView& rb, const Rgba& col,
                    double cs) {
  const Eigen::Vector3d base(rb.position.x(), rb.position.y(), 0.0);
  const Eigen::Vector3d target = cellCenter(*rb.next_cell, cs);
  const Eigen::Vector3d d = target - base;
  if (d.head<2>().norm() > 0.25 * cs) {
    out.push_back(
        cellOutline("next_cells", rb.id, *rb.next_cell, cs, 0.09 * cs, 0.01 * cs, 0.055 * cs, col));
    SceneMarker arrow = marker("next_moves", rb.id, MarkerType::kArrow);
    const Eigen::Vector3d dir = d.normalized();
    const double z = 0.035 * cs;
    arrow.points = {base + 0.3 * cs * dir + Eigen::Vector3d(0, 0, z),
                    target - 0.18 * cs * dir + Eigen::Vector3d(0, 0, z)};
    arrow.scale = {0.07 * cs, 0.18 * cs, 0.2 * cs};
    arrow.color = col;
    out.push_back(arrow);
  }
}

// Footprint, body and label of a robot; returns the height of its top.
double appendRobotBody(std::vector<SceneMarker>& out, const RobotView& rb, const Rgba& col,
                       double cs, const ThemeColors& tc, const SceneStyle& style) {
  const Eigen::Vector3d base(rb.position.x(), rb.position.y(), 0.0);
  SceneMarker foot = marker("robot_footprints", rb.id, MarkerType::kCylinder);
  foot.position = base + Eigen::Vector3d(0, 0, 0.006 * cs);
  foot.scale = {0.78 * cs, 0.78 * cs, 0.008 * cs};
  foot.color = col.withAlpha(0.4f);
  out.push_back(foot);
  const std::string ns = "robot_" + std::to_string(rb.id);
  const double s = robotScale(rb.kind, cs);
  const double top = rb.kind == RobotKind::kSegway
                         ? appendSegwayMarkers(out, ns, 0, rb.position, rb.yaw, col, s)
                         : appendTurtlebotMarkers(out, ns, 0, rb.position, rb.yaw, col, s);
  if (style.robot_labels)
    out.push_back(text("robot_ids", rb.id, base + Eigen::Vector3d(0, 0.5 * cs, top + 0.2 * cs),
                       0.2 * cs, "R" + std::to_string(rb.id), tc.label));
  return top;
}

void appendLegend(Scene& scene, const GridSceneState& st, const ThemeColors& tc,
                  const SceneStyle& style) {
  const GridWorld& w = st.world;
  auto& lg = scene.legend;
  bool any_obstacle = false;
  for (int y = 0; y < w.height() && !any_obstacle; ++y)
    for (int x = 0; x < w.width() && !any_obstacle; ++x)
      any_obstacle = w.kind({x, y}) == CellKind::kObstacle;
  if (any_obstacle) lg.push_back({LegendSwatch::kBox, SceneColors::obstacle(), "known obstacle"});
  if (w.numUncertain() > 0)
    lg.push_back({LegendSwatch::kOpacityRamp, SceneColors::uncertain(),
                  "uncertain cell, opacity = P(blocked)"});
  if (!st.tasks.empty())
    lg.push_back({LegendSwatch::kPentagon, SceneColors::goal(), "goal, number = steps left to tf"});
  if (style.commitments)
    lg.push_back({LegendSwatch::kLine, tc.neutral, "commitment: robot \u2192 task goal"});
  if (style.next_cells) lg.push_back({LegendSwatch::kOutline, tc.neutral, "planned next cell"});
  if (!st.robots.empty()) {
    lg.push_back({LegendSwatch::kHeader, tc.label, "Robots"});
    for (const RobotView& rb : st.robots) {
      std::string label =
          "R" + std::to_string(rb.id) + (rb.kind == RobotKind::kSegway ? " segway" : " turtlebot");
      label += rb.commitment ? " \u2192 task " + std::to_string(*rb.commitment) : " \u00b7 idle";
      lg.push_back({LegendSwatch::kDisc, robotColor(rb.color_index), label});
    }
  }
}

Scene buildGridSceneAtZero(const GridSceneState& st, const SceneStyle& style) {
  checkBelief(st);
  const GridWorld& w = st.world;
  const double cs = st.cell_size;
  const ThemeColors tc = themeColors(style.theme);
  Scene scene = emptyScene(w, cs, tc, style);
  auto& out = scene.markers;
  const double block_h = std::max(0.01, style.block_height) * cs;
  appendCells(out, w, cs, block_h, tc);
  appendUncertain(out, st, cs, block_h, tc, style);
  appendGoals(out, st, cs, tc, style);

  // Robots, their commitment lines and planned next cells.
  std::map<TaskId, const TaskView*> tasks_by_id;
  for (const TaskView& t : st.tasks) tasks_by_id[t.id] = &t;
  double tallest = block_h;
  for (const RobotView& rb : st.robots) {
    const Rgba col = robotColor(rb.color_index);
    if (style.commitments && rb.commitment) appendCommitment(out, rb, col, tasks_by_id, cs);
    if (style.next_cells && rb.next_cell) appendNextCell(out, rb, col, cs);
    tallest = std::max(tallest, appendRobotBody(out, rb, col, cs, tc, style));
  }

  scene.focus = Eigen::AlignedBox3d(Eigen::Vector3d(0, 0, 0),
                                    Eigen::Vector3d(w.width() * cs, w.height() * cs, tallest));
  scene.title = style.title.empty() ? "t = " + std::to_string(st.t) : style.title;
  scene.subtitle = st.name;
  if (style.legend) appendLegend(scene, st, tc, style);
  return scene;
}
}  // namespace

CameraParams defaultGridCamera(const GridSceneState& state, CameraMode mode) {
  CameraParams c;
  c.mode = mode;
  c.focal_point = {state.origin.x() + 0.5 * state.world.width() * state.cell_size,
                   state.origin.y() + 0.5 * state.world.height() * state.cell_size, 0.0};
  c.auto_fit = true;
  return c;
}

}  // namespace dtpp
