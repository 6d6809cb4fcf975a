#pragma once
// Solves a CondensedQp with NLopt's SLSQP (Debian's libnlopt-dev) and working-set screening.
//
// Why SLSQP solves a QP exactly here: in the variables y = L' u (H = L L'), the objective is
// 0.5 |y|^2 + g' y, whose Hessian is the identity, which is exactly SLSQP's initial quasi-Newton
// matrix. Its first subproblem is therefore the QP itself (constraints are linear), the full
// step is accepted, the BFGS update keeps the identity, and the next iteration confirms a zero
// step: 2-4 evaluations in practice.
//
// Why screening: an MPC QP has hundreds of bound rows of which only a handful are active. SLSQP's
// subproblem solver (least-distance programming, NNLS) costs grow with the rows it is given, so
// the solver passes only a working set W (the rows active in the previous solve, plus any row
// violated at the start point), checks every row at the solution and adds the violated ones,
// until none is violated. A point that is optimal for a relaxation and feasible for the full
// problem is optimal for the full problem, so the answer is that of the full QP.

#include <Eigen/Core>
#include <vector>

#include "dtpp/sim/condensed_qp.hpp"
#include "dtpp/sim/sparse_qp.hpp"

namespace dtpp {

struct SlsqpSettings {
  int max_rounds = 12;          ///< Screening rounds (each is one SLSQP run) before giving up.
  int max_evaluations = 30;     ///< SLSQP objective evaluations per round (bounds the work).
  double tolerance = 1e-10;     ///< SLSQP relative tolerance on the objective and the point.
  double feasibility = 1e-6;    ///< A row is violated when it is off by more than this.
  double active_margin = 1e-5;  ///< A row within this of its bound stays in the next W.
};

struct SlsqpResult {
  QpStatus status = QpStatus::kError;
  Eigen::VectorXd u;             ///< Inputs (filled whenever SLSQP returned a point).
  Eigen::VectorXd x;             ///< S u + s at the solution.
  std::vector<double> slack;     ///< One per soft group (0 for groups never screened in).
  std::vector<int> working_set;  ///< Rows active at the solution (warm start of the next solve).
  int rounds = 0;                ///< Screening rounds used.
  int evaluations = 0;           ///< SLSQP evaluations summed over rounds.
  double objective = 0.0;        ///< Full objective, penalties included.
};

class SlsqpQpSolver {
 public:
  explicit SlsqpQpSolver(const SlsqpSettings& settings = SlsqpSettings()) : settings_(settings) {}

  /// `u_start` (size n, may be empty) is the start point, `warm_set` the initial working set.
  /// Never throws for a solver failure (status says it); throws std::invalid_argument for an
  /// inconsistent problem (CondensedQp::validate).
  SlsqpResult solve(const CondensedQp& qp, const Eigen::VectorXd& u_start,
                    const std::vector<int>& warm_set) const;

  const SlsqpSettings& settings() const { return settings_; }

 private:
  SlsqpSettings settings_;
};

}  // namespace dtpp
