#pragma once
// Camera of the offscreen renderer, with the parameters of rviz's view controllers: "Orbit"
// (perspective, the camera on a sphere around a focal point, z up) and "TopDownOrtho"
// (orthographic, looking straight down, +x to the right and +y up in the image).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace dtpp {

enum class CameraMode { kOrbit, kTopDown };

struct CameraParams {
  CameraMode mode = CameraMode::kOrbit;
  Eigen::Vector3d focal_point = Eigen::Vector3d::Zero();  ///< Metres, fixed frame.
  /// Orbit: distance from the focal point to the eye (metres). The eye is at
  /// focal + distance (cos(pitch) cos(yaw), cos(pitch) sin(yaw), sin(pitch)).
  double distance = 10.0;
  double yaw = -1.35;       ///< Orbit: azimuth of the eye about +z from +x (rad).
  double pitch = 0.9;       ///< Orbit: elevation of the eye above the XY plane (rad), in (0, pi/2].
  double fov_y = 0.785398;  ///< Orbit: vertical field of view (rad), rviz's default 45 degrees.
  /// TopDown: half the visible height (metres) at the focal point.
  double ortho_half_height = 5.0;
  /// Offset of the image content in normalized device coordinates (x right, y up, the image
  /// spans [-1, 1]): an off-axis shift that keeps the view direction and moves the picture, used
  /// to leave room for the legend.
  Eigen::Vector2d lens_shift = Eigen::Vector2d::Zero();
  /// Let the renderer choose distance / ortho_half_height and lens_shift so that the scene's
  /// focus box fills the image area the overlays leave free.
  bool auto_fit = true;
};

/// The eye position (metres) and the 4x4 view and projection matrices (OpenGL conventions) for
/// an image of the given aspect ratio width / height. Near and far planes enclose `scene_radius`
/// metres around the focal point.
struct CameraMatrices {
  Eigen::Vector3d eye;
  Eigen::Matrix4d view;
  Eigen::Matrix4d projection;
};
CameraMatrices cameraMatrices(const CameraParams& camera, double aspect, double scene_radius);

/// Where `point` (metres) lands in a width x height image: x from the left edge, y from the top
/// edge, in pixels (pixel (i, j) covers [i, i + 1) x [j, j + 1)). `depth` (optional) receives
/// the distance along the view direction; negative means behind the camera.
Eigen::Vector2d projectToPixel(const CameraParams& camera, int width, int height,
                               const Eigen::Vector3d& point, double* depth = nullptr);

/// A rectangle of the image in pixels: [x0, x1) x [y0, y1).
struct PixelRect {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

/// Returns `camera` with distance (Orbit) or ortho_half_height (TopDown) and lens_shift chosen so
/// that the eight corners of `box` fit `region` of a width x height image with `margin` (fraction
/// of the region, on each side) to spare, and the box's projection is centred in the region.
/// Orientation, focal point and field of view are kept. An empty box leaves the camera unchanged.
CameraParams fitCamera(CameraParams camera, const Eigen::AlignedBox3d& box, int width, int height,
                       const PixelRect& region, double margin = 0.04);

}  // namespace dtpp
