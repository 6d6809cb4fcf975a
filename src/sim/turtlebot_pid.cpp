#include "dtpp/sim/turtlebot_pid.hpp"

#include <algorithm>
#include <cmath>

namespace dtpp {

TurtlebotPid::TurtlebotPid(const TurtlebotParams& platform, const TurtlebotPidParams& params)
    : platform_(platform), p_(params) {}

void TurtlebotPid::setCommand(const RobotCommand& command) {
  const Eigen::Vector2d t = command.terminal_box.shrunk(p_.target_margin).clamp(command.waypoint);
  if (!have_target_ || command.sequence != sequence_ || (t - target_).norm() > 1e-9) {
    arrived_ = false;
    have_prev_ = false;
    int_alpha_ = int_rho_ = 0.0;
  }
  target_ = t;
  sequence_ = command.sequence;
  have_target_ = true;
}

Eigen::Vector2d TurtlebotPid::step(const Eigen::Vector3d& pose) {
  if (!have_target_) return {0.0, 0.0};
  const double T = p_.control_period;
  const Eigen::Vector2d d = target_ - pose.head<2>();
  const double rho = d.norm();
  if (arrived_ && rho > 3.0 * p_.arrive_tolerance) arrived_ = false;
  if (!arrived_ && rho < p_.arrive_tolerance) arrived_ = true;
  if (arrived_) {
    have_prev_ = false;
    int_alpha_ = int_rho_ = 0.0;
    return {0.0, 0.0};
  }
  const double alpha = std::remainder(std::atan2(d.y(), d.x()) - pose.z(), 2.0 * M_PI);
  // Derivative on the measurement: alpha_dot ~ -theta_dot and rho_dot from successive rho
  // (no kick when the target changes, because have_prev_ is reset then).
  double dtheta = 0.0, drho = 0.0;
  if (have_prev_) {
    dtheta = std::remainder(pose.z() - prev_theta_, 2.0 * M_PI) / T;
    drho = (rho - prev_rho_) / T;
  }
  prev_theta_ = pose.z();
  prev_rho_ = rho;
  have_prev_ = true;

  double omega = p_.kp_heading * alpha + p_.ki_heading * int_alpha_ - p_.kd_heading * dtheta;
  const bool turning_in_place = std::abs(alpha) > p_.heading_gate;
  double v = turning_in_place
                 ? 0.0
                 : (p_.kp_distance * rho + p_.ki_distance * int_rho_ + p_.kd_distance * drho) *
                       std::cos(alpha);
  v = std::max(0.0, v);
  const Eigen::Vector2d sat = saturateTwist(platform_, v, omega);
  // Anti-windup: integrate only while the output is not saturated.
  if (std::abs(sat.y() - omega) < 1e-12) {
    int_alpha_ = std::clamp(int_alpha_ + alpha * T, -p_.integral_limit, p_.integral_limit);
  }
  if (!turning_in_place && std::abs(sat.x() - v) < 1e-12) {
    int_rho_ = std::clamp(int_rho_ + rho * T, -p_.integral_limit, p_.integral_limit);
  }
  return sat;
}

}  // namespace dtpp
