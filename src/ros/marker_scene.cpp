#include "dtpp/ros/marker_scene.hpp"

#include <algorithm>
#include <cmath>

#include "dtpp/ros/scene_markers.hpp"

namespace dtpp {
namespace {

// The theme's colours as buildGridScene uses them, read from a one-cell scene so that live
// snapshots and dtpp_render's pictures cannot drift apart.
struct ThemeLook {
  Scene scene;
  Rgba neutral;
};

ThemeLook themeLook(Theme theme) {
  GridSceneState st;
  st.world = GridWorld(1, 1, {CellKind::kFree}, {false}, {0.5});
  SceneStyle style;
  style.theme = theme;
  ThemeLook look{buildGridScene(st, style), rgba8(200, 200, 205)};
  for (const LegendEntry& e : look.scene.legend)
    if (e.swatch == LegendSwatch::kLine) look.neutral = e.color;
  return look;
}

// The namespace a legend entry stands for: the part before the first '/'. Planner nodes publish
// the task layer per robot ("goals/robot_2", plannerTaskMarkerNamespace), trace_player "goals".
std::string legendNamespace(const std::string& ns) {
  return ns.substr(0, ns.find('/'));
}

}  // namespace

void MarkerStore::add(const SceneMarker& marker, const ros::Time& expires) {
  markers_[{marker.ns, marker.id}] = {marker, expires};
  ++version_;
}

void MarkerStore::erase(const std::string& ns, int id) {
  if (markers_.erase({ns, id})) ++version_;
}

void MarkerStore::clear() {
  if (!markers_.empty()) ++version_;
  markers_.clear();
}

bool MarkerStore::expire(const ros::Time& now) {
  bool dropped = false;
  for (auto it = markers_.begin(); it != markers_.end();) {
    if (!it->second.expires.isZero() && it->second.expires < now) {
      it = markers_.erase(it);
      dropped = true;
    } else {
      ++it;
    }
  }
  if (dropped) ++version_;
  return dropped;
}

std::vector<SceneMarker> MarkerStore::markers() const {
  std::vector<SceneMarker> out;
  out.reserve(markers_.size());
  for (const auto& [key, entry] : markers_) out.push_back(entry.marker);
  return out;
}

Scene sceneFromMarkers(const std::vector<SceneMarker>& markers, const MarkerSceneOptions& options) {
  const ThemeLook look = themeLook(options.theme);
  Scene scene;
  scene.background = look.scene.background;
  scene.overlay = look.scene.overlay;
  scene.grid.color = look.scene.grid.color;

  std::map<std::string, int> ns_count;
  std::vector<const SceneMarker*> footprints;
  std::map<int, std::string> labels;  // robot id -> legend label
  Eigen::AlignedBox3d world, solid;
  double cell_size = 0.0;
  for (const SceneMarker& m : markers) {
    if (m.ns == kSceneInfoNs) {
      (m.id == 0 ? scene.title : scene.subtitle) = m.text;
      continue;
    }
    if (m.ns == kLegendNs) {  // legend rows, not drawn in 3D
      labels[m.id] = m.text;
      continue;
    }
    scene.markers.push_back(m);
    ++ns_count[legendNamespace(m.ns)];
    if (m.ns == "robot_footprints") footprints.push_back(&m);
    if (m.type != MarkerType::kTextViewFacing) solid.extend(markerBounds({m}));
    if ((m.ns == "cells" || m.ns == "obstacles") && m.type == MarkerType::kCubeList &&
        m.scale.x() > 0.0) {
      const double cs = m.scale.x() / 0.98;  // buildGridScene's tiles fill 98 % of a cell
      cell_size = std::max(cell_size, cs);
      for (const Eigen::Vector3d& p : m.points) {
        world.extend(Eigen::Vector3d(p.x() - 0.5 * cs, p.y() - 0.5 * cs, 0.0));
        world.extend(Eigen::Vector3d(p.x() + 0.5 * cs, p.y() + 0.5 * cs, 0.0));
      }
    }
  }
  if (world.isEmpty()) {
    world = markerBounds(scene.markers);
    cell_size = 1.0;
  }
  if (!world.isEmpty()) {
    const Eigen::Vector3d size = world.sizes();
    scene.grid.cell_size = cell_size;
    scene.grid.cell_count_x =
        static_cast<int>(std::lround(size.x() / cell_size)) + 2 * options.grid_margin_cells;
    scene.grid.cell_count_y =
        static_cast<int>(std::lround(size.y() / cell_size)) + 2 * options.grid_margin_cells;
    scene.grid.center = {world.center().x(), world.center().y(), 0.0};
    const double top = solid.isEmpty() ? 0.0 : std::max(0.0, solid.max().z());
    scene.focus = Eigen::AlignedBox3d(Eigen::Vector3d(world.min().x(), world.min().y(), 0.0),
                                      Eigen::Vector3d(world.max().x(), world.max().y(), top));
  } else {
    scene.grid.enabled = false;
  }

  if (options.legend) {
    auto& lg = scene.legend;
    if (ns_count.count("obstacles"))
      lg.push_back({LegendSwatch::kBox, SceneColors::obstacle(), "known obstacle"});
    if (ns_count.count("uncertain_outline"))
      lg.push_back({LegendSwatch::kOpacityRamp, SceneColors::uncertain(),
                    "uncertain cell, opacity = P(blocked)"});
    if (ns_count.count(kTruthNs))
      lg.push_back({LegendSwatch::kLine, SceneColors::obstacle(), "cross: truly blocked"});
    if (ns_count.count("goals"))
      lg.push_back(
          {LegendSwatch::kPentagon, SceneColors::goal(), "goal, number = steps left to tf"});
    if (ns_count.count("commitments"))
      lg.push_back({LegendSwatch::kLine, look.neutral, "commitment: robot \u2192 task goal"});
    if (ns_count.count("next_cells"))
      lg.push_back({LegendSwatch::kOutline, look.neutral, "planned next cell"});
    if (!footprints.empty()) {
      lg.push_back({LegendSwatch::kHeader, scene.overlay.text, "Robots"});
      for (const SceneMarker* f : footprints)
        lg.push_back({LegendSwatch::kDisc, f->color.withAlpha(1.0f),
                      labels.count(f->id) ? labels[f->id] : "R" + std::to_string(f->id)});
    }
  }
  return scene;
}

CameraParams defaultMarkerCamera(const Scene& scene, CameraMode mode) {
  CameraParams c;
  c.mode = mode;
  if (scene.focus && !scene.focus->isEmpty())
    c.focal_point = {scene.focus->center().x(), scene.focus->center().y(), 0.0};
  c.auto_fit = true;
  return c;
}

}  // namespace dtpp
