#include "dtpp/render/camera.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace dtpp {
namespace {

TEST(Camera, FocalPointProjectsToTheImageCentre) {
  CameraParams c;
  c.focal_point = {3, 2, 0};
  c.distance = 7;
  const Eigen::Vector2d p = projectToPixel(c, 640, 480, c.focal_point);
  EXPECT_NEAR(p.x(), 320.0, 1e-9);
  EXPECT_NEAR(p.y(), 240.0, 1e-9);
  c.lens_shift = {0.5, 0.0};  // a quarter of the width to the right
  EXPECT_NEAR(projectToPixel(c, 640, 480, c.focal_point).x(), 480.0, 1e-9);
}

TEST(Camera, OrbitEyeAndDepthFollowTheSphericalFormula) {
  CameraParams c;
  c.focal_point = {1, 1, 0};
  c.distance = 5;
  c.yaw = 0.3;
  c.pitch = 0.7;
  const CameraMatrices m = cameraMatrices(c, 1.5, 10);
  const Eigen::Vector3d expected =
      c.focal_point + 5.0 * Eigen::Vector3d(std::cos(0.7) * std::cos(0.3),
                                            std::cos(0.7) * std::sin(0.3), std::sin(0.7));
  EXPECT_NEAR((m.eye - expected).norm(), 0.0, 1e-12);
  double depth = 0;
  projectToPixel(c, 300, 200, c.focal_point, &depth);
  EXPECT_NEAR(depth, 5.0, 1e-9);
  // A point above the focal point appears above it in the image (z is up).
  EXPECT_LT(projectToPixel(c, 300, 200, {1, 1, 1}).y(), 100.0);
}

TEST(Camera, PerspectiveMatchesThePinholeModel) {
  // Eye looking straight down (pitch 90 degrees): a point d_x metres east of the focal point at
  // distance D lands f * d_x / D from the centre, f = (H / 2) / tan(fov / 2).
  CameraParams c;
  c.pitch = 1.5707963267948966;
  c.yaw = -1.5707963267948966;  // +x to the right, +y up in the image
  c.distance = 10;
  c.fov_y = 0.8;
  const double f = 240.0 / std::tan(0.4);
  const Eigen::Vector2d p = projectToPixel(c, 640, 480, {2, 0, 0});
  EXPECT_NEAR(p.x() - 320.0, f * 2.0 / 10.0, 0.05);
  EXPECT_NEAR(p.y(), 240.0, 0.05);
}

TEST(Camera, TopDownIsOrthographicWithXRightYUp) {
  CameraParams c;
  c.mode = CameraMode::kTopDown;
  c.focal_point = {5, 5, 0};
  c.ortho_half_height = 2.0;  // 480 pixels span 4 m: 120 px per metre
  const Eigen::Vector2d a = projectToPixel(c, 640, 480, {6, 5, 0});
  const Eigen::Vector2d b = projectToPixel(c, 640, 480, {5, 6, 3});  // height does not matter
  EXPECT_NEAR(a.x(), 320.0 + 120.0, 1e-9);
  EXPECT_NEAR(a.y(), 240.0, 1e-9);
  EXPECT_NEAR(b.x(), 320.0, 1e-9);
  EXPECT_NEAR(b.y(), 240.0 - 120.0, 1e-9);
}

void expectFits(const CameraParams& c, const Eigen::AlignedBox3d& box, int w, int h,
                const PixelRect& r, double margin) {
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector2d p =
        projectToPixel(c, w, h, box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)));
    x0 = std::min(x0, p.x());
    x1 = std::max(x1, p.x());
    y0 = std::min(y0, p.y());
    y1 = std::max(y1, p.y());
  }
  const double mx = margin * (r.x1 - r.x0), my = margin * (r.y1 - r.y0);
  EXPECT_GE(x0, r.x0 + mx - 0.5);
  EXPECT_LE(x1, r.x1 - mx + 0.5);
  EXPECT_GE(y0, r.y0 + my - 0.5);
  EXPECT_LE(y1, r.y1 - my + 0.5);
  // Tight in at least one direction, and centred in the region.
  const bool tight_x = (x1 - x0) > (r.x1 - r.x0 - 2 * mx) - 1.0;
  const bool tight_y = (y1 - y0) > (r.y1 - r.y0 - 2 * my) - 1.0;
  EXPECT_TRUE(tight_x || tight_y);
  EXPECT_NEAR(0.5 * (x0 + x1), 0.5 * (r.x0 + r.x1), 0.5);
  EXPECT_NEAR(0.5 * (y0 + y1), 0.5 * (r.y0 + r.y1), 0.5);
}

TEST(Camera, FitFramesTheBoxInTheRegion) {
  const Eigen::AlignedBox3d box(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(7, 5, 1));
  const PixelRect region{0, 60, 900, 720};
  for (CameraMode mode : {CameraMode::kOrbit, CameraMode::kTopDown}) {
    CameraParams c;
    c.mode = mode;
    c.focal_point = {3.5, 2.5, 0};
    const CameraParams fitted = fitCamera(c, box, 1280, 720, region, 0.05);
    expectFits(fitted, box, 1280, 720, region, 0.05);
    EXPECT_DOUBLE_EQ(fitted.yaw, c.yaw);
    EXPECT_DOUBLE_EQ(fitted.pitch, c.pitch);
  }
  CameraParams c;
  EXPECT_EQ(fitCamera(c, Eigen::AlignedBox3d(), 100, 100, region).distance, c.distance);
}

}  // namespace
}  // namespace dtpp
