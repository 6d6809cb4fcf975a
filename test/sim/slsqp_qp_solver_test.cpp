// SlsqpQpSolver against independent truth:
//  - brute force over active sets on small hard-constrained QPs (a strictly convex QP's optimum is
//    the equality-constrained optimum of its active set, so the best feasible candidate is it);
//  - Ipopt (IpoptQpSolver) on the equivalent sparse QP, with soft groups, at MPC-like sizes;
//  - infeasible problems are reported, not returned as solutions.
#include "dtpp/sim/slsqp_qp_solver.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <random>

namespace dtpp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

CondensedQp randomQp(std::mt19937_64& rng, int n, int m, double box, bool soft) {
  std::normal_distribution<double> nd;
  std::uniform_real_distribution<double> width(0.2, 1.5);
  CondensedQp qp;
  Eigen::MatrixXd B(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) B(i, j) = nd(rng);
  qp.H = B * B.transpose() + 0.5 * Eigen::MatrixXd::Identity(n, n);
  qp.f.resize(n);
  for (int i = 0; i < n; ++i) qp.f[i] = 3.0 * nd(rng);
  qp.S.resize(m, n);
  qp.s.resize(m);
  qp.x_lo.resize(m);
  qp.x_hi.resize(m);
  qp.x_group.assign(m, -1);
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < n; ++j) qp.S(i, j) = nd(rng);
    qp.s[i] = nd(rng);
    qp.x_lo[i] = -width(rng);
    qp.x_hi[i] = width(rng);
    if (i % 5 == 4) qp.x_lo[i] = -kInf;  // one-sided rows
    if (soft && i % 2 == 0) qp.x_group[i] = i / 4;
  }
  if (soft) qp.groups.assign((m + 3) / 4, SoftGroup{5.0, 2.0});
  qp.u_lo = Eigen::VectorXd::Constant(n, -box);
  qp.u_hi = Eigen::VectorXd::Constant(n, box);
  return qp;
}

double objective(const CondensedQp& qp, const Eigen::VectorXd& u) {
  return 0.5 * u.dot(qp.H * u) + qp.f.dot(u);
}

// Rows as a_i' u in [lo_i, hi_i] (state rows then input bounds).
struct Rows {
  Eigen::MatrixXd A;
  Eigen::VectorXd lo, hi;
};
Rows rowsOf(const CondensedQp& qp) {
  const int n = qp.numInputs(), m = qp.numStateRows();
  Rows r;
  r.A.resize(m + n, n);
  r.A << qp.S, Eigen::MatrixXd::Identity(n, n);
  r.lo.resize(m + n);
  r.hi.resize(m + n);
  r.lo << qp.x_lo - qp.s, qp.u_lo;
  r.hi << qp.x_hi - qp.s, qp.u_hi;
  return r;
}

// Enumerates every choice of (inactive, at lower, at upper) per row with at most n active rows.
double bruteForce(const CondensedQp& qp, Eigen::VectorXd* best_u) {
  const Rows R = rowsOf(qp);
  const int n = qp.numInputs(), rows = static_cast<int>(R.lo.size());
  double best = kInf;
  std::vector<int> side(rows, 0);
  long combos = 1;
  for (int i = 0; i < rows; ++i) combos *= 3;
  for (long c = 0; c < combos; ++c) {
    long v = c;
    int active = 0;
    bool valid = true;
    for (int i = 0; i < rows; ++i) {
      side[i] = static_cast<int>(v % 3);
      v /= 3;
      if (side[i] == 1 && !std::isfinite(R.lo[i])) valid = false;
      if (side[i] == 2 && !std::isfinite(R.hi[i])) valid = false;
      active += side[i] != 0;
    }
    if (!valid || active > n) continue;
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + active, n + active);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n + active);
    K.topLeftCorner(n, n) = qp.H;
    rhs.head(n) = -qp.f;
    int k = 0;
    for (int i = 0; i < rows; ++i) {
      if (side[i] == 0) continue;
      K.block(n + k, 0, 1, n) = R.A.row(i);
      K.block(0, n + k, n, 1) = R.A.row(i).transpose();
      rhs[n + k] = side[i] == 1 ? R.lo[i] : R.hi[i];
      ++k;
    }
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(K);
    if (!lu.isInvertible()) continue;
    const Eigen::VectorXd sol = lu.solve(rhs);
    const Eigen::VectorXd u = sol.head(n);
    const Eigen::VectorXd a = R.A * u;
    bool feasible = true;
    for (int i = 0; i < rows; ++i) feasible &= a[i] >= R.lo[i] - 1e-9 && a[i] <= R.hi[i] + 1e-9;
    if (feasible && objective(qp, u) < best) {
      best = objective(qp, u);
      *best_u = u;
    }
  }
  return best;
}

// The same QP for Ipopt: variables (u, t), soft rows split into their two one-sided halves.
SparseQp sparseOf(const CondensedQp& qp) {
  const int n = qp.numInputs(), m = qp.numStateRows();
  const int ng = static_cast<int>(qp.groups.size());
  SparseQp sp;
  sp.num_variables = n + ng;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j <= i; ++j) sp.P_lower.add(i, j, qp.H(i, j));
  sp.q = Eigen::VectorXd::Zero(n + ng);
  sp.q.head(n) = qp.f;
  for (int g = 0; g < ng; ++g) {
    sp.P_lower.add(n + g, n + g, 2.0 * qp.groups[g].l2);
    sp.q[n + g] = qp.groups[g].l1;
  }
  std::vector<double> lo, hi;
  const double big = SparseQp::kInfinity;
  auto add = [&](int i, double sign_t, double l, double h) {
    const int row = static_cast<int>(lo.size());
    for (int j = 0; j < n; ++j) sp.G.add(row, j, qp.S(i, j));
    if (sign_t != 0.0) sp.G.add(row, n + qp.x_group[i], sign_t);
    lo.push_back(std::isfinite(l) ? l : -big);
    hi.push_back(std::isfinite(h) ? h : big);
  };
  for (int i = 0; i < m; ++i) {
    const double l = qp.x_lo[i] - qp.s[i], h = qp.x_hi[i] - qp.s[i];
    if (qp.x_group[i] < 0) {
      add(i, 0.0, l, h);
    } else {
      if (std::isfinite(h)) add(i, -1.0, -kInf, h);  // a'u - t <= h
      if (std::isfinite(l)) add(i, +1.0, l, kInf);   // a'u + t >= l
    }
  }
  sp.num_constraints = static_cast<int>(lo.size());
  sp.g_lower = Eigen::Map<Eigen::VectorXd>(lo.data(), lo.size());
  sp.g_upper = Eigen::Map<Eigen::VectorXd>(hi.data(), hi.size());
  sp.z_lower.resize(n + ng);
  sp.z_upper.resize(n + ng);
  sp.z_lower << qp.u_lo, Eigen::VectorXd::Zero(ng);
  sp.z_upper << qp.u_hi, Eigen::VectorXd::Constant(ng, big);
  return sp;
}

TEST(SlsqpQpSolver, MatchesBruteForceOverActiveSets) {
  std::mt19937_64 rng(2024);
  const SlsqpQpSolver solver;
  int feasible = 0, constrained = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const int n = 2 + trial % 2;
    const CondensedQp qp = randomQp(rng, n, 4, 1.0, false);
    Eigen::VectorXd u_bf;
    const double best = bruteForce(qp, &u_bf);
    const SlsqpResult r = solver.solve(qp, Eigen::VectorXd(), {});
    if (!std::isfinite(best)) {
      EXPECT_FALSE(qpSucceeded(r.status)) << "trial " << trial << ": infeasible QP 'solved'";
      continue;
    }
    ++feasible;
    constrained += !r.working_set.empty();
    ASSERT_TRUE(qpSucceeded(r.status)) << "trial " << trial << " " << qpStatusName(r.status);
    EXPECT_NEAR(r.objective, best, 1e-7 * (1.0 + std::abs(best))) << "trial " << trial;
    EXPECT_LT((r.u - u_bf).norm(), 1e-5) << "trial " << trial;
  }
  EXPECT_GT(feasible, 60);     // the family exercises both cases
  EXPECT_GT(constrained, 40);  // and mostly active constraints
}

TEST(SlsqpQpSolver, MatchesIpoptOnMpcSizedQpsWithSoftGroups) {
  std::mt19937_64 rng(77);
  const SlsqpQpSolver solver;
  QpSettings s;
  s.tolerance = 1e-10;
  s.warm_start = false;
  s.max_iterations = 500;
  IpoptQpSolver ipopt(s);
  int compared = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const CondensedQp qp = randomQp(rng, 40, 120, 2.0, true);
    const SparseQp sp = sparseOf(qp);
    const QpResult ref = ipopt.solve(sp);
    const SlsqpResult r = solver.solve(qp, Eigen::VectorXd(), {});
    if (!qpSucceeded(ref.status)) {
      EXPECT_FALSE(qpSucceeded(r.status)) << "trial " << trial;
      continue;
    }
    ASSERT_TRUE(qpSucceeded(r.status)) << "trial " << trial << " " << qpStatusName(r.status);
    ++compared;
    const double scale = 1.0 + std::abs(ref.objective);
    EXPECT_NEAR(r.objective, ref.objective, 1e-6 * scale) << "trial " << trial;
    EXPECT_LT((r.u - ref.solution.z.head(40)).norm(), 1e-4 * (1.0 + r.u.norm()))
        << "trial " << trial;
    // The working set is what SLSQP saw: far fewer rows than the 160 of the problem.
    EXPECT_LT(r.working_set.size(), 80u);
  }
  EXPECT_GE(compared, 8);
}

TEST(SlsqpQpSolver, WarmStartGivesTheSameSolution) {
  std::mt19937_64 rng(5);
  const SlsqpQpSolver solver;
  const CondensedQp qp = randomQp(rng, 20, 60, 1.0, true);
  const SlsqpResult cold = solver.solve(qp, Eigen::VectorXd(), {});
  ASSERT_TRUE(qpSucceeded(cold.status));
  const SlsqpResult warm = solver.solve(qp, cold.u, cold.working_set);
  ASSERT_TRUE(qpSucceeded(warm.status));
  EXPECT_EQ(warm.rounds, 1);  // the working set is already complete
  EXPECT_LT((warm.u - cold.u).norm(), 1e-6);
}

TEST(SlsqpQpSolver, ReportsInfeasibleProblems) {
  CondensedQp qp;
  qp.H = Eigen::MatrixXd::Identity(2, 2);
  qp.f = Eigen::VectorXd::Zero(2);
  qp.S = Eigen::MatrixXd(1, 2);
  qp.S << 1.0, 1.0;
  qp.s = Eigen::VectorXd::Zero(1);
  qp.x_lo = Eigen::VectorXd::Constant(1, 5.0);  // u1 + u2 >= 5 with |u_i| <= 1
  qp.x_hi = Eigen::VectorXd::Constant(1, kInf);
  qp.x_group = {-1};
  qp.u_lo = Eigen::VectorXd::Constant(2, -1.0);
  qp.u_hi = Eigen::VectorXd::Constant(2, 1.0);
  const SlsqpResult r = SlsqpQpSolver().solve(qp, Eigen::VectorXd(), {});
  EXPECT_FALSE(qpSucceeded(r.status)) << qpStatusName(r.status);
  // Softened, the same row is satisfiable at a price: u = (1, 1), slack 3.
  qp.x_group = {0};
  qp.groups = {SoftGroup{10.0, 1.0}};
  const SlsqpResult s = SlsqpQpSolver().solve(qp, Eigen::VectorXd(), {});
  ASSERT_TRUE(qpSucceeded(s.status));
  EXPECT_NEAR(s.u[0], 1.0, 1e-6);
  EXPECT_NEAR(s.u[1], 1.0, 1e-6);
  EXPECT_NEAR(s.slack[0], 3.0, 1e-6);
}

TEST(SlsqpQpSolver, RejectsInconsistentProblems) {
  CondensedQp qp;
  qp.H = Eigen::MatrixXd::Identity(2, 2);
  qp.f = Eigen::VectorXd::Zero(3);
  EXPECT_THROW(SlsqpQpSolver().solve(qp, Eigen::VectorXd(), {}), std::invalid_argument);
}

}  // namespace
}  // namespace dtpp
