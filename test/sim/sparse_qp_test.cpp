// IpoptQpSolver against closed-form solutions: a box-constrained separable QP (the solution is the
// clipped unconstrained minimizer), an equality-constrained QP (the KKT system solved with Eigen),
// and an infeasible QP.
#include "dtpp/sim/sparse_qp.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

namespace dtpp {
namespace {

SparseQp separableBoxQp(const Eigen::VectorXd& d, const Eigen::VectorXd& c, double lo, double hi) {
  SparseQp qp;
  const int n = static_cast<int>(d.size());
  qp.num_variables = n;
  qp.num_constraints = 0;
  for (int i = 0; i < n; ++i) qp.P_lower.add(i, i, d[i]);
  qp.q = c;
  qp.z_lower = Eigen::VectorXd::Constant(n, lo);
  qp.z_upper = Eigen::VectorXd::Constant(n, hi);
  qp.g_lower.resize(0);
  qp.g_upper.resize(0);
  return qp;
}

TEST(IpoptQpSolver, BoxConstrainedSeparableQpIsTheClippedMinimizer) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> pos(0.5, 5.0), any(-10.0, 10.0);
  Eigen::VectorXd d(20), c(20);
  for (int i = 0; i < 20; ++i) {
    d[i] = pos(rng);
    c[i] = any(rng);
  }
  const SparseQp qp = separableBoxQp(d, c, -1.0, 1.0);
  IpoptQpSolver solver;
  const QpResult r = solver.solve(qp);
  ASSERT_TRUE(qpSucceeded(r.status)) << qpStatusName(r.status);
  for (int i = 0; i < 20; ++i) {
    // Interior point: active bounds are approached to within the complementarity tolerance.
    EXPECT_NEAR(r.solution.z[i], std::clamp(-c[i] / d[i], -1.0, 1.0), 1e-5) << i;
  }
}

TEST(IpoptQpSolver, EqualityConstrainedQpMatchesKkt) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> nd;
  const int n = 8, m = 3;
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j <= i; ++j) L(i, j) = nd(rng);
  const Eigen::MatrixXd P = L * L.transpose() + Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd G(m, n);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j) G(i, j) = nd(rng);
  Eigen::VectorXd q(n), b(m);
  for (int i = 0; i < n; ++i) q[i] = nd(rng);
  for (int i = 0; i < m; ++i) b[i] = nd(rng);

  SparseQp qp;
  qp.num_variables = n;
  qp.num_constraints = m;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j <= i; ++j) qp.P_lower.add(i, j, P(i, j));
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j) qp.G.add(i, j, G(i, j));
  qp.q = q;
  qp.g_lower = qp.g_upper = b;
  qp.z_lower = Eigen::VectorXd::Constant(n, -SparseQp::kInfinity);
  qp.z_upper = Eigen::VectorXd::Constant(n, SparseQp::kInfinity);

  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + m, n + m);
  K.topLeftCorner(n, n) = P;
  K.topRightCorner(n, m) = G.transpose();
  K.bottomLeftCorner(m, n) = G;
  Eigen::VectorXd rhs(n + m);
  rhs << -q, b;
  const Eigen::VectorXd z = K.fullPivLu().solve(rhs).head(n);

  IpoptQpSolver solver;
  const QpResult r = solver.solve(qp);
  ASSERT_TRUE(qpSucceeded(r.status));
  EXPECT_LT((r.solution.z - z).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_NEAR(r.objective, 0.5 * z.dot(P * z) + q.dot(z), 1e-6);

  // A warm start at the solution reproduces it in no more iterations.
  IpoptQpSolver again;
  const QpResult w = again.solve(qp, &r.solution);
  ASSERT_TRUE(qpSucceeded(w.status));
  EXPECT_LT((w.solution.z - z).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LE(w.iterations, r.iterations);
}

TEST(IpoptQpSolver, ReportsInfeasibility) {
  // z0 + z1 = 5 with both in [0, 1].
  SparseQp qp = separableBoxQp(Eigen::Vector2d(1.0, 1.0), Eigen::Vector2d::Zero(), 0.0, 1.0);
  qp.num_constraints = 1;
  qp.G.add(0, 0, 1.0);
  qp.G.add(0, 1, 1.0);
  qp.g_lower = qp.g_upper = Eigen::VectorXd::Constant(1, 5.0);
  QpSettings s;
  s.max_iterations = 200;
  IpoptQpSolver solver(s);
  const QpResult r = solver.solve(qp);
  EXPECT_FALSE(qpSucceeded(r.status)) << qpStatusName(r.status);
}

TEST(IpoptQpSolver, RejectsInconsistentDimensions) {
  SparseQp qp = separableBoxQp(Eigen::Vector2d(1.0, 1.0), Eigen::Vector2d::Zero(), 0.0, 1.0);
  qp.q.resize(3);
  IpoptQpSolver solver;
  EXPECT_THROW(solver.solve(qp), std::invalid_argument);
  SparseQp upper = separableBoxQp(Eigen::Vector2d(1.0, 1.0), Eigen::Vector2d::Zero(), 0.0, 1.0);
  upper.P_lower.add(0, 1, 0.5);  // upper triangle
  EXPECT_THROW(solver.solve(upper), std::invalid_argument);
}

}  // namespace
}  // namespace dtpp
