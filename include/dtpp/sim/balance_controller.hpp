#pragma once
// Stabilizing balance law for the Segway: a discrete-time LQR about the upright equilibrium
// (v = 0, theta_dot = 0, psi = psi_eq, psi_dot = 0, robot_models.md section 1.5), with a weak hold
// of the distance travelled along the heading. It is the last fallback of the Segway MPC when
// neither a fresh solve nor the previous plan is available, and it can balance the robot on its
// own (tests use it that way).

#include <Eigen/Core>

#include "dtpp/sim/segway_model.hpp"

namespace dtpp {

struct BalanceParams {
  /// LQR weights on (p, v, theta_dot, psi - psi_eq, psi_dot), p = distance along the heading
  /// from the hold point [m].
  Eigen::Matrix<double, 5, 1> Q =
      (Eigen::Matrix<double, 5, 1>() << 1.0, 1.0, 1.0, 100.0, 10.0).finished();
  double R = 1.0;  ///< Weight on each wheel command.
};

class BalanceController {
 public:
  /// Computes the LQR gain for sample time `dt` [s] (zero-order hold) and input limit
  /// `input_limit` (|u_i|). Throws std::runtime_error if the Riccati iteration does not converge.
  BalanceController(const SegwayModel& model, const BalanceParams& params, double dt,
                    double input_limit);

  /// Sets the point (X, Y) [m] whose distance along the heading the law holds.
  void setHoldPoint(const Eigen::Vector2d& p) { hold_ = p; }
  const Eigen::Vector2d& holdPoint() const { return hold_; }

  /// u = sat(-K (z - z_ref)) for the measured state `x` (SegwayModel state order).
  SegwayModel::Input compute(const SegwayModel::State& x) const;

  /// Gain K (2 x 5) on (p, v, theta_dot, psi - psi_eq, psi_dot).
  const Eigen::Matrix<double, 2, 5>& gain() const { return K_; }

 private:
  double psi_eq_;
  double input_limit_;
  Eigen::Matrix<double, 2, 5> K_;
  Eigen::Vector2d hold_ = Eigen::Vector2d::Zero();
};

}  // namespace dtpp
