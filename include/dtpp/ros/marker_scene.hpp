#pragma once
// The reverse of scene_markers.hpp, for snapshot_node: keeps what an rviz MarkerArray display
// would show (latest marker per (ns, id), DELETE, DELETEALL, lifetimes) and assembles the
// renderer's Scene from it, with the overlays rviz shows in panels rebuilt from the markers:
// title and subtitle from the `scene_info` texts, the ground grid and framing from the world's
// floor tiles and obstacles, the legend from the namespaces present and the robots' `legend`
// labels. Units: metres, map frame; time in ROS time.

#include <ros/time.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "dtpp/render/grid_scene.hpp"
#include "dtpp/render/scene.hpp"

namespace dtpp {

class MarkerStore {
 public:
  /// ADD / MODIFY: replaces the marker (ns, id). `expires` zero means never.
  void add(const SceneMarker& marker, const ros::Time& expires);
  /// DELETE of one marker (no effect if absent).
  void erase(const std::string& ns, int id);
  /// DELETEALL (rviz: every marker of the display).
  void clear();
  /// Drops markers whose lifetime ended before `now`; true if any was dropped.
  bool expire(const ros::Time& now);

  /// The markers, ordered by (ns, id) (deterministic drawing order).
  std::vector<SceneMarker> markers() const;
  bool empty() const { return markers_.empty(); }
  size_t size() const { return markers_.size(); }
  /// Increases on every change; lets a timer skip unchanged scenes.
  unsigned long version() const { return version_; }

 private:
  struct Entry {
    SceneMarker marker;
    ros::Time expires;
  };
  std::map<std::pair<std::string, int>, Entry> markers_;
  unsigned long version_ = 0;
};

struct MarkerSceneOptions {
  Theme theme = Theme::kRviz;  ///< Background, grid and overlay colours.
  bool legend = true;
  int grid_margin_cells = 2;
};

/// The Scene of the stored markers. Markers of `scene_info` become the title (id 0) and the
/// subtitle (id 1) and are not drawn in 3D. The world box (from the `cells` and `obstacles`
/// cube lists; else all markers) sets the ground grid (cell size = tile size / 0.98, as
/// buildGridScene makes them) and the focus box. The legend entries come from the namespaces
/// present, each matched on its part before '/' (a planner's "goals/robot_2" counts as "goals").
Scene sceneFromMarkers(const std::vector<SceneMarker>& markers, const MarkerSceneOptions& options);

/// The default camera for such a scene: rviz's Orbit view (or TopDownOrtho) looking at the
/// centre of the scene's focus box, auto-fitted (like defaultGridCamera).
CameraParams defaultMarkerCamera(const Scene& scene, CameraMode mode);

}  // namespace dtpp
