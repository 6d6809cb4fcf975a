#pragma once
// A sparse convex quadratic program and a solver for it backed by Ipopt (COIN-OR, Debian's
// coinor-libipopt-dev, MUMPS linear solver). The Segway MPC's SQP loop builds one of these per
// iteration (paper: "The MPC uses sequential quadratic programming").
//
//   minimize   0.5 z' P z + q' z
//   subject to z_lower <= z <= z_upper,   g_lower <= G z <= g_upper
//
// Ipopt headers are kept out of this file (pimpl), so users of dtpp_sim do not need them.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

namespace dtpp {

/// Sparse matrix as (row, col, value) triplets; duplicates are not allowed.
struct Triplets {
  std::vector<int> rows, cols;
  std::vector<double> values;
  void add(int r, int c, double v) {
    rows.push_back(r);
    cols.push_back(c);
    values.push_back(v);
  }
  size_t size() const { return values.size(); }
  void clear() {
    rows.clear();
    cols.clear();
    values.clear();
  }
};

struct SparseQp {
  int num_variables = 0;
  int num_constraints = 0;
  Triplets P_lower;  ///< Lower triangle (row >= col) of the symmetric positive semidefinite P.
  Eigen::VectorXd q;
  Triplets G;  ///< num_constraints x num_variables.
  Eigen::VectorXd g_lower, g_upper;
  Eigen::VectorXd z_lower, z_upper;  ///< Use +-kInfinity for free variables.
  static constexpr double kInfinity = 1e20;
};

struct QpSettings {
  int max_iterations = 100;  ///< Deterministic bound on the work of one solve.
  double tolerance = 1e-6;   ///< Ipopt `tol` (scaled KKT error).
  /// Wall-clock limit of one solve [s]; 0 disables it. A limit makes results depend on the
  /// machine's speed, so tests and benchmarks leave it off and rely on max_iterations.
  double max_cpu_time = 0.0;
  /// Start from the caller's primal and dual guess (interior-point warm start).
  bool warm_start = true;
  /// Ipopt's Mehrotra predictor-corrector mode (`mehrotra_algorithm`), meant for convex QPs.
  bool mehrotra = true;
};

enum class QpStatus {
  kSolved,            ///< Converged to `tolerance`.
  kSolvedAcceptable,  ///< Converged to Ipopt's looser "acceptable" level.
  kInfeasible,        ///< Ipopt detected local infeasibility.
  kIterationLimit,
  kTimeLimit,
  kError,  ///< Any other Ipopt failure (numerical trouble, invalid problem).
};
const char* qpStatusName(QpStatus s);
inline bool qpSucceeded(QpStatus s) {
  return s == QpStatus::kSolved || s == QpStatus::kSolvedAcceptable;
}

/// Primal-dual point (solution or warm start) in Ipopt's convention.
struct QpPoint {
  Eigen::VectorXd z;            ///< Primal variables.
  Eigen::VectorXd lambda;       ///< Constraint multipliers.
  Eigen::VectorXd bound_lower;  ///< Multipliers of z >= z_lower (>= 0).
  Eigen::VectorXd bound_upper;  ///< Multipliers of z <= z_upper (>= 0).
  bool valid(int n, int m) const {
    return z.size() == n && lambda.size() == m && bound_lower.size() == n &&
           bound_upper.size() == n;
  }
};

struct QpResult {
  QpStatus status = QpStatus::kError;
  int iterations = 0;
  double objective = 0.0;
  QpPoint solution;  ///< Filled whenever Ipopt returned a point (also on failure).
};

class IpoptQpSolver {
 public:
  explicit IpoptQpSolver(const QpSettings& settings = QpSettings());
  ~IpoptQpSolver();
  IpoptQpSolver(const IpoptQpSolver&) = delete;
  IpoptQpSolver& operator=(const IpoptQpSolver&) = delete;

  /// Solves `qp`; `warm` (if non-null and of matching size, and warm starts are on) is the
  /// starting point. Never throws for a solver failure (see QpResult::status); throws
  /// std::invalid_argument for inconsistent dimensions and std::runtime_error if Ipopt cannot be
  /// initialised.
  QpResult solve(const SparseQp& qp, const QpPoint* warm = nullptr);

  const QpSettings& settings() const { return settings_; }

 private:
  struct Impl;
  QpSettings settings_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dtpp
