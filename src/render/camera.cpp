#include "dtpp/render/camera.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace dtpp {
namespace {

constexpr double kPitchLimit = 1.5707963267948966 - 1e-4;

Eigen::Matrix4d lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                       const Eigen::Vector3d& up) {
  const Eigen::Vector3d f = (target - eye).normalized();
  const Eigen::Vector3d s = f.cross(up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Eigen::Matrix4d lensShift(const Eigen::Vector2d& shift) {
  // x_ndc' = x_ndc + shift.x, i.e. x_clip' = x_clip + shift.x * w_clip.
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  t(0, 3) = shift.x();
  t(1, 3) = shift.y();
  return t;
}

Eigen::Vector3d orbitDirection(const CameraParams& c) {
  const double pitch = std::clamp(c.pitch, -kPitchLimit, kPitchLimit);
  return {std::cos(pitch) * std::cos(c.yaw), std::cos(pitch) * std::sin(c.yaw), std::sin(pitch)};
}

std::array<Eigen::Vector3d, 8> corners(const Eigen::AlignedBox3d& box) {
  std::array<Eigen::Vector3d, 8> out;
  for (int i = 0; i < 8; ++i) out[i] = box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i));
  return out;
}

// Projected extent in NDC of the box corners (with the camera's lens shift); false if a corner is
// behind or too close to the eye.
bool ndcExtent(const CameraParams& camera, double aspect, const std::array<Eigen::Vector3d, 8>& pts,
               Eigen::Vector2d& lo, Eigen::Vector2d& hi) {
  const CameraMatrices m = cameraMatrices(camera, aspect, 1.0);
  const Eigen::Matrix4d pv = m.projection * m.view;
  lo = Eigen::Vector2d::Constant(1e300);
  hi = Eigen::Vector2d::Constant(-1e300);
  for (const Eigen::Vector3d& p : pts) {
    const Eigen::Vector4d clip = pv * p.homogeneous();
    if (clip.w() <= 1e-6) return false;
    const Eigen::Vector2d ndc = clip.head<2>() / clip.w();
    lo = lo.cwiseMin(ndc);
    hi = hi.cwiseMax(ndc);
  }
  return true;
}

}  // namespace

CameraMatrices cameraMatrices(const CameraParams& camera, double aspect, double scene_radius) {
  CameraMatrices out;
  const double r = std::max(scene_radius, 1e-3);
  if (camera.mode == CameraMode::kOrbit) {
    const double d = std::max(camera.distance, 1e-3);
    out.eye = camera.focal_point + d * orbitDirection(camera);
    out.view = lookAt(out.eye, camera.focal_point, Eigen::Vector3d::UnitZ());
    const double near = std::max(d - 2.0 * r, 0.01 * d);
    const double far = d + 2.0 * r;
    const double f = 1.0 / std::tan(0.5 * std::clamp(camera.fov_y, 1e-3, 3.1));
    Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
    p(0, 0) = f / aspect;
    p(1, 1) = f;
    p(2, 2) = (far + near) / (near - far);
    p(2, 3) = 2.0 * far * near / (near - far);
    p(3, 2) = -1.0;
    out.projection = lensShift(camera.lens_shift) * p;
  } else {
    const double height = 4.0 * r + 1.0;
    out.eye = camera.focal_point + Eigen::Vector3d(0, 0, height);
    out.view = lookAt(out.eye, camera.focal_point, Eigen::Vector3d::UnitY());
    const double hh = std::max(camera.ortho_half_height, 1e-6), hw = hh * aspect;
    const double near = 0.01, far = height + 4.0 * r;
    Eigen::Matrix4d p = Eigen::Matrix4d::Identity();
    p(0, 0) = 1.0 / hw;
    p(1, 1) = 1.0 / hh;
    p(2, 2) = -2.0 / (far - near);
    p(2, 3) = -(far + near) / (far - near);
    out.projection = lensShift(camera.lens_shift) * p;
  }
  return out;
}

Eigen::Vector2d projectToPixel(const CameraParams& camera, int width, int height,
                               const Eigen::Vector3d& point, double* depth) {
  const double aspect = static_cast<double>(width) / height;
  const CameraMatrices m = cameraMatrices(camera, aspect, 1.0);
  const Eigen::Vector4d eye_p = m.view * point.homogeneous();
  if (depth) *depth = -eye_p.z();
  const Eigen::Vector4d clip = m.projection * eye_p;
  const Eigen::Vector2d ndc = clip.head<2>() / clip.w();
  return {(ndc.x() + 1.0) * 0.5 * width, (1.0 - ndc.y()) * 0.5 * height};
}

CameraParams fitCamera(CameraParams camera, const Eigen::AlignedBox3d& box, int width, int height,
                       const PixelRect& region, double margin) {
  if (box.isEmpty() || width <= 0 || height <= 0) return camera;
  const double aspect = static_cast<double>(width) / height;
  const auto pts = corners(box);
  // The region in NDC and the size the box may take in it.
  const Eigen::Vector2d r_lo(2.0 * region.x0 / width - 1.0, 1.0 - 2.0 * region.y1 / height);
  const Eigen::Vector2d r_hi(2.0 * region.x1 / width - 1.0, 1.0 - 2.0 * region.y0 / height);
  const Eigen::Vector2d target = (r_hi - r_lo) * std::max(0.0, 1.0 - 2.0 * margin);
  camera.lens_shift.setZero();
  Eigen::Vector2d lo, hi;
  if (camera.mode == CameraMode::kOrbit) {
    const double radius = std::max(0.5 * box.diagonal().norm(), 1e-3);
    auto fits = [&](double d) {
      camera.distance = d;
      if (!ndcExtent(camera, aspect, pts, lo, hi)) return false;
      const Eigen::Vector2d size = hi - lo;
      return size.x() <= target.x() && size.y() <= target.y();
    };
    // The projected size shrinks monotonically with the distance once the box is in front of the
    // eye, so bisection finds the closest distance that fits.
    double d_lo = 1e-3 * radius, d_hi = 1e4 * radius;
    for (int i = 0; i < 80; ++i) {
      const double mid = 0.5 * (d_lo + d_hi);
      (fits(mid) ? d_hi : d_lo) = mid;
    }
    camera.distance = d_hi;
    ndcExtent(camera, aspect, pts, lo, hi);
  } else {
    const Eigen::Vector3d size = box.sizes();
    camera.ortho_half_height =
        std::max({size.x() / (aspect * target.x()), size.y() / target.y(), 1e-6});
    ndcExtent(camera, aspect, pts, lo, hi);
  }
  camera.lens_shift = 0.5 * (r_lo + r_hi) - 0.5 * (lo + hi);
  return camera;
}

}  // namespace dtpp
