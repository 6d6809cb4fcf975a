#pragma once
// Exact zero-order-hold discretization of an affine model x_dot = A x + B u + c: the input is held
// over the sample (as the simulator applies it), so x+ = Ad x + Bd u + cd with
// [Ad Bd cd; 0 I 0; 0 0 1] = expm([A B c; 0 0 0; 0 0 0] dt) (Eigen's matrix exponential).

#include <Eigen/Core>
#include <unsupported/Eigen/MatrixFunctions>

namespace dtpp {

template <int N, int M>
void zohDiscretize(const Eigen::Matrix<double, N, N>& A, const Eigen::Matrix<double, N, M>& B,
                   const Eigen::Matrix<double, N, 1>& c, double dt, Eigen::Matrix<double, N, N>* Ad,
                   Eigen::Matrix<double, N, M>* Bd, Eigen::Matrix<double, N, 1>* cd) {
  constexpr int S = N + M + 1;
  Eigen::Matrix<double, S, S> aug = Eigen::Matrix<double, S, S>::Zero();
  aug.template block<N, N>(0, 0) = A * dt;
  aug.template block<N, M>(0, N) = B * dt;
  aug.template block<N, 1>(0, N + M) = c * dt;
  const Eigen::Matrix<double, S, S> e = aug.exp();
  *Ad = e.template block<N, N>(0, 0);
  *Bd = e.template block<N, M>(0, N);
  *cd = e.template block<N, 1>(0, N + M);
}

}  // namespace dtpp
