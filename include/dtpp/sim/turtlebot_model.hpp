#pragma once
// TurtleBot differential-drive base (robot_models.md section 3): platform parameters and the
// unicycle (Dubins) model of the paper, x_dot = v cos(theta), y_dot = v sin(theta),
// theta_dot = omega, with the wheel mapping v = r (w_R + w_L) / 2, omega = r (w_R - w_L) / b.
// Defaults are the TurtleBot3 Burger; turtlebot.yaml documents the TurtleBot2 (Kobuki) values.

#include <Eigen/Core>

namespace dtpp {

struct TurtlebotParams {
  double wheel_radius = 0.033;      ///< r [m].
  double wheel_separation = 0.160;  ///< b, wheel to wheel [m].
  double mass = 1.0;                ///< Total mass [kg] (base + two wheels).
  double wheel_mass = 0.0285;       ///< One wheel [kg].
  double base_length = 0.138;       ///< Footprint along the heading [m].
  double base_width = 0.178;        ///< Footprint across the heading [m].
  double base_height = 0.192;       ///< Height [m].
  double ground_clearance = 0.010;  ///< Gap below the base box [m].
  double caster_offset = 0.05;      ///< Casters at +-caster_offset along the heading [m].
  double caster_gap = 0.001;        ///< Front caster's gap above the ground [m] (rear touches).
  double com_offset = -0.01;        ///< CoM position along the heading from the axle [m].
  double max_linear_speed = 0.22;   ///< v_max [m/s].
  double max_angular_speed = 2.84;  ///< omega_max [rad/s].
  /// Scale (v, omega) so that |v| + |omega| b / 2 <= max_linear_speed (per-wheel rim speed
  /// limit; true for the Burger, whose limits are a wheel speed limit).
  bool limit_wheel_rim_speed = true;
  double wheel_max_torque = 1.0;  ///< Motor torque limit [N m] (ODE hinge motor FMax).
  double wheel_friction = 1.0;    ///< Coulomb friction coefficient wheel-ground.
};

struct WheelRates {
  double right = 0.0;  ///< w_R [rad/s], positive = forward.
  double left = 0.0;   ///< w_L [rad/s].
};

/// (v, omega) -> wheel rates.
WheelRates wheelRatesFromTwist(const TurtlebotParams& p, double v, double omega);
/// Wheel rates -> (v, omega).
Eigen::Vector2d twistFromWheelRates(const TurtlebotParams& p, const WheelRates& w);
/// Saturates (v, omega) to the platform limits (and the rim-speed limit when enabled), keeping
/// the ratio v / omega when the rim-speed limit scales both.
Eigen::Vector2d saturateTwist(const TurtlebotParams& p, double v, double omega);
/// One forward-Euler step of the unicycle model; state (x, y, theta).
Eigen::Vector3d unicycleStep(const Eigen::Vector3d& s, double v, double omega, double dt);

}  // namespace dtpp
