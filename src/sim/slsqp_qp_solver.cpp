#include "dtpp/sim/slsqp_qp_solver.hpp"

#include <nlopt.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

namespace dtpp {

void CondensedQp::validate() const {
  const int n = numInputs(), m = numStateRows();
  const bool ok = H.rows() == n && H.cols() == n && S.rows() == m && S.cols() == n &&
                  x_lo.size() == m && x_hi.size() == m && static_cast<int>(x_group.size()) == m &&
                  u_lo.size() == n && u_hi.size() == n;
  if (!ok) throw std::invalid_argument("CondensedQp: inconsistent dimensions");
  for (int g : x_group) {
    if (g < -1 || g >= static_cast<int>(groups.size()))
      throw std::invalid_argument("CondensedQp: group id out of range");
  }
  for (const SoftGroup& g : groups) {
    if (!(g.l2 > 0.0) || g.l1 < 0.0)
      throw std::invalid_argument("CondensedQp: soft groups need l2 > 0 and l1 >= 0");
  }
}

namespace {

// The subproblem of one screening round in the scaled variables v = (y, z): y = L' u, and
// z_k = sqrt(2 l2) t_g for each soft group screened in. Objective 0.5 |v|^2 + c' v, constraints
// A v <= b, bounds z >= 0.
struct Subproblem {
  Eigen::VectorXd c;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> A;
  Eigen::VectorXd b;
};

double objective(unsigned n, const double* v, double* grad, void* data) {
  const auto* p = static_cast<const Subproblem*>(data);
  const Eigen::Map<const Eigen::VectorXd> V(v, n);
  if (grad) Eigen::Map<Eigen::VectorXd>(grad, n) = V + p->c;
  return 0.5 * V.squaredNorm() + p->c.dot(V);
}

void constraints(unsigned m, double* out, unsigned n, const double* v, double* grad, void* data) {
  const auto* p = static_cast<const Subproblem*>(data);
  const Eigen::Map<const Eigen::VectorXd> V(v, n);
  Eigen::Map<Eigen::VectorXd>(out, m) = p->A * V - p->b;
  if (grad) {
    Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(grad, m, n) =
        p->A;
  }
}

constexpr double kInf = std::numeric_limits<double>::infinity();

class Screening {
 public:
  Screening(const CondensedQp& qp, const SlsqpSettings& settings)
      : qp_(qp), settings_(settings), llt_(qp.H) {}

  bool factorized() const { return llt_.info() == Eigen::Success; }

  // Value of row r at inputs u (x = S u + s given), and its bounds.
  double rowValue(int r, const Eigen::VectorXd& u, const Eigen::VectorXd& x) const {
    return r < qp_.numStateRows() ? x[r] : u[r - qp_.numStateRows()];
  }
  double lower(int r) const {
    return r < qp_.numStateRows() ? qp_.x_lo[r] : qp_.u_lo[r - qp_.numStateRows()];
  }
  double upper(int r) const {
    return r < qp_.numStateRows() ? qp_.x_hi[r] : qp_.u_hi[r - qp_.numStateRows()];
  }
  int group(int r) const { return r < qp_.numStateRows() ? qp_.x_group[r] : -1; }

  // Violation of row r beyond its (softened) bounds.
  double violation(int r, const Eigen::VectorXd& u, const Eigen::VectorXd& x,
                   const std::vector<double>& slack) const {
    const int g = group(r);
    const double t = g >= 0 ? slack[g] : 0.0;
    const double val = rowValue(r, u, x);
    return std::max({0.0, lower(r) - t - val, val - upper(r) - t});
  }

  // Row r as a function of y = L' u: coefficients L^{-1} a_r and offset.
  Eigen::VectorXd scaledRow(int r) const {
    const int n = qp_.numInputs();
    Eigen::VectorXd a = r < qp_.numStateRows() ? Eigen::VectorXd(qp_.S.row(r).transpose())
                                               : Eigen::VectorXd::Unit(n, r - qp_.numStateRows());
    llt_.matrixL().solveInPlace(a);
    return a;
  }

  Subproblem build(const std::vector<int>& rows, const std::vector<int>& groups) const {
    const int n = qp_.numInputs();
    const int nv = n + static_cast<int>(groups.size());
    Subproblem p;
    p.c = Eigen::VectorXd::Zero(nv);
    p.c.head(n) = llt_.matrixL().solve(qp_.f);
    for (size_t k = 0; k < groups.size(); ++k) {
      const SoftGroup& g = qp_.groups[groups[k]];
      p.c[n + k] = g.l1 / std::sqrt(2.0 * g.l2);
    }
    int count = 0;
    for (int r : rows) count += std::isfinite(lower(r)) + std::isfinite(upper(r));
    p.A = decltype(p.A)::Zero(count, nv);
    p.b.resize(count);
    int i = 0;
    for (int r : rows) {
      const Eigen::VectorXd a = scaledRow(r);
      const double off = r < qp_.numStateRows() ? qp_.s[r] : 0.0;
      const int g = group(r);
      const auto gk = std::find(groups.begin(), groups.end(), g);
      const double tscale =
          g >= 0 ? 1.0 / std::sqrt(2.0 * qp_.groups[g].l2) : 0.0;  // t_g = z / sqrt(2 l2)
      if (std::isfinite(upper(r))) {                               // a'u + off - t <= hi
        p.A.row(i).head(n) = a.transpose();
        if (g >= 0) p.A(i, n + (gk - groups.begin())) = -tscale;
        p.b[i++] = upper(r) - off;
      }
      if (std::isfinite(lower(r))) {  // lo - a'u - off - t <= 0
        p.A.row(i).head(n) = -a.transpose();
        if (g >= 0) p.A(i, n + (gk - groups.begin())) = -tscale;
        p.b[i++] = off - lower(r);
      }
    }
    return p;
  }

  // One SLSQP run; returns the NLopt result and fills v.
  nlopt_result run(Subproblem& p, Eigen::VectorXd* v, int* evaluations) const {
    const int nv = static_cast<int>(p.c.size());
    const int n = qp_.numInputs();
    nlopt_opt opt = nlopt_create(NLOPT_LD_SLSQP, static_cast<unsigned>(nv));
    if (!opt) return NLOPT_OUT_OF_MEMORY;
    std::vector<double> lb(nv, -HUGE_VAL);
    std::fill(lb.begin() + n, lb.end(), 0.0);
    nlopt_set_lower_bounds(opt, lb.data());
    nlopt_set_min_objective(opt, objective, &p);
    const int m = static_cast<int>(p.b.size());
    if (m > 0) {
      const std::vector<double> tol(m, 0.01 * settings_.feasibility);
      nlopt_add_inequality_mconstraint(opt, static_cast<unsigned>(m), constraints, &p, tol.data());
    }
    // Relative tests: objective values reach 1e4 and more, where an absolute 1e-9 is below
    // round-off and SLSQP would run on until its evaluation limit.
    nlopt_set_ftol_rel(opt, settings_.tolerance);
    nlopt_set_xtol_rel(opt, settings_.tolerance);
    nlopt_set_maxeval(opt, settings_.max_evaluations);
    for (int k = n; k < nv; ++k) (*v)[k] = std::max(0.0, (*v)[k]);
    double f = 0.0;
    const nlopt_result res = nlopt_optimize(opt, v->data(), &f);
    *evaluations += nlopt_get_numevals(opt);
    nlopt_destroy(opt);
    return res;
  }

  const CondensedQp& qp() const { return qp_; }
  const Eigen::LLT<Eigen::MatrixXd>& llt() const { return llt_; }

 private:
  const CondensedQp& qp_;
  const SlsqpSettings& settings_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
};

QpStatus statusOf(nlopt_result r) {
  switch (r) {
    case NLOPT_SUCCESS:
    case NLOPT_STOPVAL_REACHED:
    case NLOPT_FTOL_REACHED:
    case NLOPT_XTOL_REACHED:
      return QpStatus::kSolved;
    case NLOPT_MAXEVAL_REACHED:
      return QpStatus::kIterationLimit;
    case NLOPT_MAXTIME_REACHED:
      return QpStatus::kTimeLimit;
    case NLOPT_ROUNDOFF_LIMITED:  // SLSQP's "inconsistent linearized constraints"
      return QpStatus::kInfeasible;
    default:
      return QpStatus::kError;
  }
}

// The solution, its objective and the rows active within `active_margin` (the next warm set).
void fillSolution(const CondensedQp& qp, const Screening& sc, double active_margin,
                  const std::set<int>& W, const Eigen::VectorXd& u, const Eigen::VectorXd& x,
                  const std::vector<double>& slack, SlsqpResult* out) {
  out->u = u;
  out->x = x;
  out->slack = slack;
  out->objective = 0.5 * u.dot(qp.H * u) + qp.f.dot(u);
  for (size_t g = 0; g < qp.groups.size(); ++g)
    out->objective += qp.groups[g].l1 * slack[g] + qp.groups[g].l2 * slack[g] * slack[g];
  for (int r : W) {
    const int g = sc.group(r);
    const double t = g >= 0 ? slack[g] : 0.0;
    const double val = sc.rowValue(r, u, x);
    if (val - (sc.lower(r) - t) < active_margin || (sc.upper(r) + t) - val < active_margin)
      out->working_set.push_back(r);
  }
}

}  // namespace

SlsqpResult SlsqpQpSolver::solve(const CondensedQp& qp, const Eigen::VectorXd& u_start,
                                 const std::vector<int>& warm_set) const {
  qp.validate();
  SlsqpResult out;
  const Screening sc(qp, settings_);
  if (!sc.factorized()) return out;  // H not positive definite: kError
  const int n = qp.numInputs();
  const int rows = qp.numRows();
  std::vector<double> slack(qp.groups.size(), 0.0);

  Eigen::VectorXd u =
      u_start.size() == n ? u_start : Eigen::VectorXd(sc.llt().solve(-qp.f));  // unconstrained
  std::set<int> W;
  for (int r : warm_set) {
    if (r >= 0 && r < rows) W.insert(r);
  }
  Eigen::VectorXd x = qp.S * u + qp.s;
  for (int r = 0; r < rows; ++r) {
    if (sc.violation(r, u, x, slack) > settings_.feasibility) W.insert(r);
  }

  Eigen::VectorXd y = sc.llt().matrixL().transpose() * u;
  for (out.rounds = 1; out.rounds <= settings_.max_rounds; ++out.rounds) {
    const std::vector<int> wrows(W.begin(), W.end());
    std::set<int> gset;
    for (int r : wrows) {
      if (sc.group(r) >= 0) gset.insert(sc.group(r));
    }
    const std::vector<int> groups(gset.begin(), gset.end());
    Subproblem p = sc.build(wrows, groups);
    Eigen::VectorXd v = Eigen::VectorXd::Zero(n + static_cast<int>(groups.size()));
    v.head(n) = y;
    for (size_t k = 0; k < groups.size(); ++k)
      v[n + k] = slack[groups[k]] * std::sqrt(2.0 * qp.groups[groups[k]].l2);
    if (p.b.size() == 0) {
      v = -p.c;  // no row screened in: the unconstrained minimizer, exactly
      out.status = QpStatus::kSolved;
    } else {
      out.status = statusOf(sc.run(p, &v, &out.evaluations));
    }
    y = v.head(n);
    u = sc.llt().matrixL().transpose().solve(y);
    std::fill(slack.begin(), slack.end(), 0.0);
    for (size_t k = 0; k < groups.size(); ++k)
      slack[groups[k]] = v[n + k] / std::sqrt(2.0 * qp.groups[groups[k]].l2);
    x = qp.S * u + qp.s;
    if (!qpSucceeded(out.status)) break;
    // A screened-in row still violated means SLSQP met its stopping test on an inconsistent
    // subproblem (it returns a least-violation point then): the QP is infeasible.
    bool added = false, inconsistent = false;
    for (int r = 0; r < rows; ++r) {
      if (sc.violation(r, u, x, slack) <= settings_.feasibility) continue;
      if (W.count(r)) {
        inconsistent = true;
      } else {
        W.insert(r);
        added = true;
      }
    }
    if (inconsistent) {
      out.status = QpStatus::kInfeasible;
      break;
    }
    if (!added) break;
    if (out.rounds == settings_.max_rounds) out.status = QpStatus::kIterationLimit;
  }
  out.rounds = std::min(out.rounds, settings_.max_rounds);

  fillSolution(qp, sc, settings_.active_margin, W, u, x, slack, &out);
  return out;
}

}  // namespace dtpp
