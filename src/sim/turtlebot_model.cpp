#include "dtpp/sim/turtlebot_model.hpp"

#include <algorithm>
#include <cmath>

namespace dtpp {

WheelRates wheelRatesFromTwist(const TurtlebotParams& p, double v, double omega) {
  return {(v + omega * p.wheel_separation / 2.0) / p.wheel_radius,
          (v - omega * p.wheel_separation / 2.0) / p.wheel_radius};
}

Eigen::Vector2d twistFromWheelRates(const TurtlebotParams& p, const WheelRates& w) {
  return {p.wheel_radius * (w.right + w.left) / 2.0,
          p.wheel_radius * (w.right - w.left) / p.wheel_separation};
}

Eigen::Vector2d saturateTwist(const TurtlebotParams& p, double v, double omega) {
  v = std::clamp(v, -p.max_linear_speed, p.max_linear_speed);
  omega = std::clamp(omega, -p.max_angular_speed, p.max_angular_speed);
  if (p.limit_wheel_rim_speed) {
    const double rim = std::abs(v) + std::abs(omega) * p.wheel_separation / 2.0;
    if (rim > p.max_linear_speed) {
      const double s = p.max_linear_speed / rim;
      v *= s;
      omega *= s;
    }
  }
  return {v, omega};
}

Eigen::Vector3d unicycleStep(const Eigen::Vector3d& s, double v, double omega, double dt) {
  return {s.x() + dt * v * std::cos(s.z()), s.y() + dt * v * std::sin(s.z()), s.z() + dt * omega};
}

}  // namespace dtpp
