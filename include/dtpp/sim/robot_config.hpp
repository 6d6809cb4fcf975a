#pragma once
// Robot configuration files: launch_scripts/config/segway.yaml and turtlebot.yaml. Every field is
// optional (missing fields keep the defaults of the parameter structs, which are the values in
// robot_models.md); a present field must have the right type and a valid value, and unknown
// fields are errors, so a typo never goes unnoticed. See docs/simulator.md for the layout.

#include <string>

#include "dtpp/sim/segway_model.hpp"
#include "dtpp/sim/segway_mpc.hpp"
#include "dtpp/sim/turtlebot_model.hpp"
#include "dtpp/sim/turtlebot_pid.hpp"

namespace dtpp {

/// How the Segway is built in ODE (the reduced model's parameters are in SegwayParams).
struct SegwayBodyParams {
  /// Wheel inertia about a diameter [kg m^2]; the reduced model neglects it, so it is small.
  double wheel_diameter_inertia = 0.005;
  /// Collision hull around chassis and wheels (collides with robots and obstacles, not the
  /// ground): depth along the heading, width across, extent below and above the axle [m].
  double hull_depth = 0.39;
  double hull_width = 0.6;
  double hull_bottom = 0.16;
  double hull_top = 1.0;
  /// Sphere at the top of the hull that lands on the ground when the robot falls [m].
  double head_radius = 0.1;
  /// Saturation of each wheel command in the simulator, |u_i| <= motor_input_limit
  /// (segway_sim main.launch umax = 20; the MPC's own limit is mpc.input_limit = 15).
  double motor_input_limit = 20.0;
  double wheel_friction = 1.0;  ///< Coulomb friction coefficient wheel-ground.
  /// A Segway whose |psi - psi_eq| exceeds this [rad] is reported as fallen.
  double fall_pitch = 0.7;
};

struct SegwayConfig {
  SegwayParams model;
  SegwayBodyParams body;
  SegwayMpcParams mpc;
};

struct TurtlebotConfig {
  TurtlebotParams platform;
  TurtlebotPidParams pid;
};

/// Loads a file; throws InputError naming the file, the field (dotted path) and the value.
SegwayConfig loadSegwayConfig(const std::string& path);
TurtlebotConfig loadTurtlebotConfig(const std::string& path);
/// The same from YAML text; `source` names it in error messages.
SegwayConfig parseSegwayConfig(const std::string& yaml_text, const std::string& source);
TurtlebotConfig parseTurtlebotConfig(const std::string& yaml_text, const std::string& source);

}  // namespace dtpp
