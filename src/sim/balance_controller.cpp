#include "dtpp/sim/balance_controller.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dtpp/sim/discretization.hpp"

namespace dtpp {

BalanceController::BalanceController(const SegwayModel& model, const BalanceParams& params,
                                     double dt, double input_limit)
    : psi_eq_(model.equilibriumPitch()), input_limit_(input_limit) {
  using M = SegwayModel;
  M::State x_eq = M::State::Zero();
  x_eq[M::kPsi] = psi_eq_;
  M::StateMatrix A7;
  M::InputMatrix B7;
  M::State c7;
  model.linearize(x_eq, M::Input::Zero(), &A7, &B7, &c7);
  // Reduced coordinates z = (p, v, theta_dot, psi, psi_dot); p_dot = v at heading 0.
  const int idx[5] = {-1, M::kV, M::kThetaDot, M::kPsi, M::kPsiDot};
  Eigen::Matrix<double, 5, 5> A = Eigen::Matrix<double, 5, 5>::Zero();
  Eigen::Matrix<double, 5, 2> B = Eigen::Matrix<double, 5, 2>::Zero();
  A(0, 1) = 1.0;
  for (int i = 1; i < 5; ++i) {
    for (int j = 1; j < 5; ++j) A(i, j) = A7(idx[i], idx[j]);
    B.row(i) = B7.row(idx[i]);
  }
  Eigen::Matrix<double, 5, 5> Ad;
  Eigen::Matrix<double, 5, 2> Bd;
  Eigen::Matrix<double, 5, 1> cd;
  zohDiscretize<5, 2>(A, B, Eigen::Matrix<double, 5, 1>::Zero(), dt, &Ad, &Bd, &cd);

  // Discrete Riccati equation by fixed-point iteration (value iteration on the LQR cost).
  const Eigen::Matrix<double, 5, 5> Q = params.Q.asDiagonal();
  const Eigen::Matrix2d R = params.R * Eigen::Matrix2d::Identity();
  Eigen::Matrix<double, 5, 5> P = Q;
  bool converged = false;
  for (int it = 0; it < 100000 && !converged; ++it) {
    const Eigen::Matrix2d S = R + Bd.transpose() * P * Bd;
    const Eigen::Matrix<double, 2, 5> K = S.ldlt().solve(Bd.transpose() * P * Ad);
    const Eigen::Matrix<double, 5, 5> Pn = Q + Ad.transpose() * P * (Ad - Bd * K);
    converged = (Pn - P).cwiseAbs().maxCoeff() <= 1e-10 * std::max(1.0, P.cwiseAbs().maxCoeff());
    P = 0.5 * (Pn + Pn.transpose());
  }
  if (!converged) throw std::runtime_error("BalanceController: Riccati iteration did not converge");
  K_ = (R + Bd.transpose() * P * Bd).ldlt().solve(Bd.transpose() * P * Ad);
}

SegwayModel::Input BalanceController::compute(const SegwayModel::State& x) const {
  using M = SegwayModel;
  const double th = x[M::kTheta];
  Eigen::Matrix<double, 5, 1> z;
  z << (x[M::kX] - hold_.x()) * std::cos(th) + (x[M::kY] - hold_.y()) * std::sin(th), x[M::kV],
      x[M::kThetaDot], x[M::kPsi] - psi_eq_, x[M::kPsiDot];
  M::Input u = -K_ * z;
  for (int i = 0; i < 2; ++i) u[i] = std::clamp(u[i], -input_limit_, input_limit_);
  return u;
}

}  // namespace dtpp
