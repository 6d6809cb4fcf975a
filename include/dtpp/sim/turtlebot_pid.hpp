#pragma once
// PID waypoint controller of the turtlebots (paper Section VI, "Turtlebot experiment": "a simple
// PID controller as the low-level controller"), with the structure of robot_models.md section 3.3:
// a heading PID on alpha = wrap(atan2(dy, dx) - theta), a distance PID on rho gated by the heading
// error (turn in place while |alpha| > heading_gate, then v * cos(alpha)), derivative on the
// measurement, integrator clamping, saturation to the platform limits, and a latched stop when
// rho < arrive_tolerance.
//
// The target is the command's waypoint x* clamped into the terminal box C_f shrunk by
// target_margin: the high-level step advances when the robot is inside C_f, and the straight
// path from inside the current cell to a point of the next cell stays in C (a convex box).

#include <Eigen/Core>

#include "dtpp/sim/sim_types.hpp"
#include "dtpp/sim/turtlebot_model.hpp"

namespace dtpp {

struct TurtlebotPidParams {
  double control_period = 0.05;  ///< [s]; must be a multiple of the physics step.
  double kp_heading = 4.0, ki_heading = 0.0, kd_heading = 0.05;    ///< omega [rad/s] per rad.
  double kp_distance = 1.5, ki_distance = 0.0, kd_distance = 0.0;  ///< v [m/s] per m.
  double integral_limit = 0.5;     ///< |integral of the error| bound [rad s] and [m s].
  double heading_gate = 0.3;       ///< Turn in place while |alpha| exceeds it [rad].
  double arrive_tolerance = 0.03;  ///< Stop when rho < this [m]; restart beyond 3x.
  double target_margin = 0.15;     ///< Target kept this far inside C_f [m].
};

class TurtlebotPid {
 public:
  TurtlebotPid(const TurtlebotParams& platform, const TurtlebotPidParams& params);

  void setCommand(const RobotCommand& command);
  const Eigen::Vector2d& target() const { return target_; }

  /// One control step from the measured pose (x, y [m], theta [rad]); returns saturated
  /// (v [m/s], omega [rad/s]).
  Eigen::Vector2d step(const Eigen::Vector3d& pose);
  bool arrived() const { return arrived_; }

 private:
  TurtlebotParams platform_;
  TurtlebotPidParams p_;
  Eigen::Vector2d target_ = Eigen::Vector2d::Zero();
  bool have_target_ = false;
  long sequence_ = 0;
  bool arrived_ = false;
  bool have_prev_ = false;
  double prev_theta_ = 0.0, prev_rho_ = 0.0;
  double int_alpha_ = 0.0, int_rho_ = 0.0;
};

}  // namespace dtpp
