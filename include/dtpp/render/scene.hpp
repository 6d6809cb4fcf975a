#pragma once
// The renderer's input: a scene description that mirrors rviz's displays, so that the offline
// trace renderer and a live snapshot node fill the same structure.
//
//  - `markers` follow visualization_msgs/Marker field for field (type numbers, pose, scale,
//    colour, points, per-point colours, text) in the fixed frame `frame_id` ("map"). A node that
//    receives a MarkerArray transforms each marker into the fixed frame and copies the fields;
//    DELETE / DELETEALL bookkeeping and lifetimes stay in the node.
//  - `grid` is rviz's Grid display, `background` its global background colour.
//  - `title`, `subtitle` and `legend` are 2D overlays drawn on top of the 3D view (rviz would show
//    them in panels).
// Units: metres, radians; colours straight RGBA in [0, 1].

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "dtpp/render/color.hpp"

namespace dtpp {

/// visualization_msgs/Marker::type, same numbers.
enum class MarkerType : int {
  kArrow = 0,
  kCube = 1,
  kSphere = 2,
  kCylinder = 3,
  kLineStrip = 4,
  kLineList = 5,
  kCubeList = 6,
  kSphereList = 7,
  kPoints = 8,
  kTextViewFacing = 9,
  kMeshResource = 10,  ///< Not drawn (no mesh loader); counted in RenderStats::skipped_markers.
  kTriangleList = 11,
};

/// One marker, with rviz's meaning of every field:
///  - kCube, kSphere, kCylinder: centred at the pose; `scale` are the full extents (the cylinder's
///    axis is its local z, diameters scale.x / scale.y, height scale.z).
///  - kArrow: with two `points`, from points[0] to points[1], shaft diameter scale.x, head
///    diameter scale.y, head length scale.z (0 picks 0.23 of the length, like rviz); otherwise
///    along the pose's x axis with length scale.x, width scale.y, height scale.z.
///  - kLineStrip, kLineList: `points` in the marker frame, line width scale.x (metres, drawn as
///    camera-facing ribbons).
///  - kCubeList, kSphereList, kPoints: one element of size `scale` at every point.
///  - kTextViewFacing: `text` centred at the position, scale.z the height of a capital letter.
///  - kTriangleList: `points` taken three at a time, each point multiplied by `scale` first.
/// `colors`, when not empty, gives one colour per point and replaces `color` (rviz does the same).
struct SceneMarker {
  std::string ns;
  int id = 0;
  MarkerType type = MarkerType::kCube;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  Rgba color;
  std::vector<Eigen::Vector3d> points;
  std::vector<Rgba> colors;
  std::string text;
};

/// rviz's Grid display in the XY plane: `cell_count` x `cell_count` cells of `cell_size` metres
/// centred at `center` (rviz's default: 10 cells of 1 m, colour (160, 160, 164), alpha 0.5).
struct GroundGrid {
  bool enabled = true;
  int cell_count_x = 10;
  int cell_count_y = 10;
  double cell_size = 1.0;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Rgba color = rgba8(160, 160, 164, 128);
  double line_width_px = 1.0;  ///< In output pixels.
};

/// How a legend entry's swatch is drawn.
enum class LegendSwatch {
  kHeader,       ///< No swatch: a bold heading.
  kBox,          ///< Filled square.
  kOpacityRamp,  ///< Squares of increasing opacity (uncertain cells: opacity = belief).
  kPentagon,     ///< Goal marker.
  kOutline,      ///< Square outline (planned next cell).
  kLine,         ///< Line segment (commitment line).
  kDisc,         ///< Filled circle (a robot).
};

struct LegendEntry {
  LegendSwatch swatch = LegendSwatch::kBox;
  Rgba color;
  std::string label;
};

/// Colours of the 2D overlays (title, legend, text labels).
struct OverlayStyle {
  Rgba text = rgba8(255, 255, 255);
  Rgba text_halo = rgba8(0, 0, 0, 200);  ///< Outline that keeps labels readable on any colour.
  Rgba panel = rgba8(30, 30, 34, 215);   ///< Legend panel fill.
  Rgba panel_border = rgba8(120, 120, 128, 255);
};

struct Scene {
  std::string frame_id = "map";
  Rgba background = rgba8(48, 48, 48);  ///< rviz's default background.
  GroundGrid grid;
  std::vector<SceneMarker> markers;
  /// Box (metres, fixed frame) that an automatic camera frames; when unset the markers' extent.
  std::optional<Eigen::AlignedBox3d> focus;
  std::string title;
  std::string subtitle;
  std::vector<LegendEntry> legend;
  OverlayStyle overlay;
};

/// Axis-aligned extent of the markers' geometry (positions, points and scales; a conservative box),
/// or an empty box if there are no markers.
Eigen::AlignedBox3d markerBounds(const std::vector<SceneMarker>& markers);

}  // namespace dtpp
