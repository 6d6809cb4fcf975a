#pragma once
// Draws scene markers with OpenGL the way rviz shows them: shapes and shape lists lit, lines as
// camera-facing ribbons, points as camera-facing squares. Private to dtpp_render; the caller has
// a current OSMesa context with the view matrix loaded.

#include <Eigen/Core>

#include "dtpp/render/camera.hpp"
#include "dtpp/render/scene.hpp"

namespace dtpp {

class MarkerDrawer {
 public:
  /// `m`: the camera; `ss`: the supersampling factor (line widths are in output pixels).
  MarkerDrawer(const CameraMatrices& m, int ss);

  int triangles = 0;  ///< Triangles emitted so far.

  /// Draws one marker (current modelview = view). Returns false for unsupported markers.
  bool draw(const SceneMarker& mk);
  /// The ground grid, unlit.
  void groundGrid(const GroundGrid& g);
  /// Distance from the eye along the view direction, for back-to-front sorting.
  double depthOf(const SceneMarker& mk) const;

 private:
  void drawShape(const SceneMarker& mk);
  void drawShapeList(const SceneMarker& mk);
  void drawArrow(const SceneMarker& mk);
  void drawLines(const SceneMarker& mk);
  void drawPoints(const SceneMarker& mk);
  void drawTriangles(const SceneMarker& mk);
  int shape(MarkerType t);
  void ribbon(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Rgba& ca, const Rgba& cb,
              double w);

  const CameraMatrices& m_;
  int ss_;
  Eigen::Vector3d right_, up_;
};

}  // namespace dtpp
