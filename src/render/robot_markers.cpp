#include "dtpp/render/robot_markers.hpp"

#include <cmath>

namespace dtpp {
namespace {

constexpr double kHalfPi = 1.5707963267948966;

const Rgba kTyre = rgba8(38, 38, 42);
const Rgba kMetal = rgba8(170, 172, 178);
const Rgba kDark = rgba8(62, 62, 68);
const Rgba kLamp = rgba8(255, 250, 225);

// Helper that places parts in the robot's body frame (x forward, y left, z up).
class Body {
 public:
  Body(std::vector<SceneMarker>& out, const std::string& ns, int first_id, const Eigen::Vector2d& p,
       double yaw, double scale)
      : out_(out), ns_(ns), id_(first_id), p_(p), yaw_(yaw), s_(scale) {}

  void add(MarkerType type, const Eigen::Vector3d& at, const Eigen::Vector3d& size,
           const Rgba& color, const Eigen::Quaterniond& local = Eigen::Quaterniond::Identity()) {
    SceneMarker m;
    m.ns = ns_;
    m.id = id_++;
    m.type = type;
    const Eigen::Quaterniond q(Eigen::AngleAxisd(yaw_, Eigen::Vector3d::UnitZ()));
    m.position = Eigen::Vector3d(p_.x(), p_.y(), 0.0) + q * (s_ * at);
    m.orientation = q * local;
    m.scale = s_ * size;
    m.color = color;
    out_.push_back(m);
  }
  // A cylinder whose axis is the body's y axis (wheels, axles, handlebars).
  void addLateralCylinder(const Eigen::Vector3d& at, double diameter, double length,
                          const Rgba& color) {
    add(MarkerType::kCylinder, at, {diameter, diameter, length}, color,
        Eigen::Quaterniond(Eigen::AngleAxisd(kHalfPi, Eigen::Vector3d::UnitX())));
  }

 private:
  std::vector<SceneMarker>& out_;
  std::string ns_;
  int id_;
  Eigen::Vector2d p_;
  double yaw_, s_;
};

}  // namespace

double appendSegwayMarkers(std::vector<SceneMarker>& out, const std::string& ns, int first_id,
                           const Eigen::Vector2d& position, double yaw, const Rgba& color,
                           double scale) {
  Body b(out, ns, first_id, position, yaw, scale);
  // Wheels: radius r = 0.195 m on a 0.5 m track (robot_models.md, Segway parameters).
  const double r = 0.195, track = 0.5, tyre_w = 0.085;
  for (int side = -1; side <= 1; side += 2) {
    b.addLateralCylinder({0, side * 0.5 * track, r}, 2 * r, tyre_w, kTyre);
    b.addLateralCylinder({0, side * (0.5 * track + 0.01), r}, 0.95 * r, tyre_w, kMetal);
  }
  // Platform between the wheels, the upright body on it, steering column and handlebar.
  b.add(MarkerType::kCube, {0, 0, 0.17}, {0.30, track - tyre_w - 0.02, 0.08}, kDark);
  b.add(MarkerType::kCube, {-0.01, 0, 0.48}, {0.24, 0.34, 0.54}, color);
  b.add(MarkerType::kCube, {0.125, 0, 0.62}, {0.02, 0.16, 0.07}, kLamp);  // front: heading
  b.add(MarkerType::kCylinder, {0.02, 0, 0.92}, {0.05, 0.05, 0.34}, kMetal);
  b.addLateralCylinder({0.02, 0, 1.09}, 0.045, 0.52, kMetal);
  for (int side = -1; side <= 1; side += 2)
    b.addLateralCylinder({0.02, side * 0.23, 1.09}, 0.06, 0.1, kTyre);
  return scale * 1.12;
}

double appendTurtlebotMarkers(std::vector<SceneMarker>& out, const std::string& ns, int first_id,
                              const Eigen::Vector2d& position, double yaw, const Rgba& color,
                              double scale) {
  Body b(out, ns, first_id, position, yaw, scale);
  // Kobuki base: a 0.354 m disc about 0.09 m high, then two plates on four standoffs.
  const double d = 0.354;
  b.add(MarkerType::kCylinder, {0, 0, 0.012}, {d * 0.9, d * 0.9, 0.024}, kTyre);
  b.add(MarkerType::kCylinder, {0, 0, 0.06}, {d, d, 0.075}, color);
  b.add(MarkerType::kCube, {0.15, 0, 0.1}, {0.035, 0.12, 0.02}, kLamp);  // front: heading
  const double post_r = 0.125, plate_d = 0.33;
  for (int k = 0; k < 4; ++k) {
    const double a = 0.7853981633974483 + k * kHalfPi;
    b.add(MarkerType::kCylinder, {post_r * std::cos(a), post_r * std::sin(a), 0.2},
          {0.014, 0.014, 0.24}, kMetal);
  }
  b.add(MarkerType::kCylinder, {0, 0, 0.19}, {plate_d, plate_d, 0.012}, kDark);
  b.add(MarkerType::kCylinder, {0, 0, 0.32}, {plate_d, plate_d, 0.014}, color);
  return scale * 0.33;
}

}  // namespace dtpp
