#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <stdexcept>

#include "dtpp/sim/sparse_qp.hpp"

namespace dtpp {

const char* qpStatusName(QpStatus s) {
  switch (s) {
    case QpStatus::kSolved:
      return "solved";
    case QpStatus::kSolvedAcceptable:
      return "solved_acceptable";
    case QpStatus::kInfeasible:
      return "infeasible";
    case QpStatus::kIterationLimit:
      return "iteration_limit";
    case QpStatus::kTimeLimit:
      return "time_limit";
    case QpStatus::kError:
      return "error";
  }
  return "?";
}

namespace {

using Ipopt::Index;
using Ipopt::Number;

// The QP seen by Ipopt as a (convex) NLP with constant derivatives.
class QpTnlp : public Ipopt::TNLP {
 public:
  QpTnlp() = default;
  void bind(const SparseQp* qp, const QpPoint* warm, QpResult* out) {
    qp_ = qp;
    warm_ = warm;
    out_ = out;
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = qp_->num_variables;
    m = qp_->num_constraints;
    nnz_jac_g = static_cast<Index>(qp_->G.size());
    nnz_h_lag = static_cast<Index>(qp_->P_lower.size());
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    for (Index i = 0; i < n; ++i) {
      x_l[i] = qp_->z_lower[i];
      x_u[i] = qp_->z_upper[i];
    }
    for (Index i = 0; i < m; ++i) {
      g_l[i] = qp_->g_lower[i];
      g_u[i] = qp_->g_upper[i];
    }
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L, Number* z_U,
                          Index m, bool init_lambda, Number* lambda) override {
    const bool have = warm_ != nullptr;
    for (Index i = 0; init_x && i < n; ++i) {
      // Ipopt pushes the point into the bounds' interior itself.
      x[i] = have ? warm_->z[i] : 0.0;
    }
    for (Index i = 0; init_z && i < n; ++i) {
      z_L[i] = have ? warm_->bound_lower[i] : 0.0;
      z_U[i] = have ? warm_->bound_upper[i] : 0.0;
    }
    for (Index i = 0; init_lambda && i < m; ++i) lambda[i] = have ? warm_->lambda[i] : 0.0;
    return true;
  }

  bool eval_f(Index, const Number* x, bool, Number& obj_value) override {
    double f = 0.0;
    const Triplets& P = qp_->P_lower;
    for (size_t k = 0; k < P.size(); ++k) {
      const double prod = P.values[k] * x[P.rows[k]] * x[P.cols[k]];
      f += P.rows[k] == P.cols[k] ? 0.5 * prod : prod;
    }
    for (Index i = 0; i < qp_->num_variables; ++i) f += qp_->q[i] * x[i];
    obj_value = f;
    return true;
  }

  bool eval_grad_f(Index n, const Number* x, bool, Number* grad_f) override {
    for (Index i = 0; i < n; ++i) grad_f[i] = qp_->q[i];
    const Triplets& P = qp_->P_lower;
    for (size_t k = 0; k < P.size(); ++k) {
      grad_f[P.rows[k]] += P.values[k] * x[P.cols[k]];
      if (P.rows[k] != P.cols[k]) grad_f[P.cols[k]] += P.values[k] * x[P.rows[k]];
    }
    return true;
  }

  bool eval_g(Index, const Number* x, bool, Index m, Number* g) override {
    for (Index i = 0; i < m; ++i) g[i] = 0.0;
    const Triplets& G = qp_->G;
    for (size_t k = 0; k < G.size(); ++k) g[G.rows[k]] += G.values[k] * x[G.cols[k]];
    return true;
  }

  bool eval_jac_g(Index, const Number*, bool, Index, Index, Index* iRow, Index* jCol,
                  Number* values) override {
    const Triplets& G = qp_->G;
    if (values == nullptr) {
      for (size_t k = 0; k < G.size(); ++k) {
        iRow[k] = G.rows[k];
        jCol[k] = G.cols[k];
      }
    } else {
      for (size_t k = 0; k < G.size(); ++k) values[k] = G.values[k];
    }
    return true;
  }

  bool eval_h(Index, const Number*, bool, Number obj_factor, Index, const Number*, bool, Index,
              Index* iRow, Index* jCol, Number* values) override {
    const Triplets& P = qp_->P_lower;
    if (values == nullptr) {
      for (size_t k = 0; k < P.size(); ++k) {
        iRow[k] = P.rows[k];
        jCol[k] = P.cols[k];
      }
    } else {
      for (size_t k = 0; k < P.size(); ++k) values[k] = obj_factor * P.values[k];
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number* z_L,
                         const Number* z_U, Index m, const Number*, const Number* lambda,
                         Number obj_value, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    out_->objective = obj_value;
    out_->solution.z = Eigen::Map<const Eigen::VectorXd>(x, n);
    out_->solution.bound_lower = Eigen::Map<const Eigen::VectorXd>(z_L, n);
    out_->solution.bound_upper = Eigen::Map<const Eigen::VectorXd>(z_U, n);
    out_->solution.lambda = Eigen::Map<const Eigen::VectorXd>(lambda, m);
    switch (status) {
      case Ipopt::SUCCESS:
        out_->status = QpStatus::kSolved;
        break;
      case Ipopt::STOP_AT_ACCEPTABLE_POINT:
        out_->status = QpStatus::kSolvedAcceptable;
        break;
      case Ipopt::LOCAL_INFEASIBILITY:
        out_->status = QpStatus::kInfeasible;
        break;
      case Ipopt::MAXITER_EXCEEDED:
        out_->status = QpStatus::kIterationLimit;
        break;
      case Ipopt::CPUTIME_EXCEEDED:
        out_->status = QpStatus::kTimeLimit;
        break;
      default:
        out_->status = QpStatus::kError;
    }
  }

 private:
  const SparseQp* qp_ = nullptr;
  const QpPoint* warm_ = nullptr;
  QpResult* out_ = nullptr;
};

}  // namespace

struct IpoptQpSolver::Impl {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
  Ipopt::SmartPtr<QpTnlp> nlp;
  // Sparsity structure of the last solve: when it repeats, Ipopt's ReOptimizeTNLP reuses its
  // internal structures.
  int n = -1, m = -1;
  std::vector<int> p_rows, p_cols, g_rows, g_cols;
  bool sameStructure(const SparseQp& qp) const {
    return qp.num_variables == n && qp.num_constraints == m && qp.P_lower.rows == p_rows &&
           qp.P_lower.cols == p_cols && qp.G.rows == g_rows && qp.G.cols == g_cols;
  }
};

IpoptQpSolver::IpoptQpSolver(const QpSettings& settings)
    : settings_(settings), impl_(std::make_unique<Impl>()) {
  // IpoptApplicationFactory returns a reference-counted object owned by the SmartPtr.
  impl_->app = IpoptApplicationFactory();
  Ipopt::OptionsList& o = *impl_->app->Options();
  o.SetStringValue("sb", "yes");  // no banner on stdout
  o.SetIntegerValue("print_level", 0);
  o.SetStringValue("hessian_constant", "yes");
  o.SetStringValue("jac_c_constant", "yes");
  o.SetStringValue("jac_d_constant", "yes");
  o.SetStringValue("mu_strategy", "adaptive");
  // The MPC's KKT systems are small and well scaled: MUMPS' matching/scaling pass costs more
  // than it gains.
  o.SetIntegerValue("mumps_permuting_scaling", 0);
  o.SetIntegerValue("mumps_scaling", 0);
  // Mehrotra's predictor-corrector: Ipopt's mode for convex QPs (fewer iterations after a
  // change of the boxes).
  if (settings.mehrotra) o.SetStringValue("mehrotra_algorithm", "yes");
  o.SetIntegerValue("max_iter", settings.max_iterations);
  o.SetNumericValue("tol", settings.tolerance);
  o.SetNumericValue("acceptable_tol", std::max(1e-4, 100.0 * settings.tolerance));
  o.SetNumericValue("max_cpu_time", settings.max_cpu_time > 0.0 ? settings.max_cpu_time : 1e6);
  if (settings.warm_start) {
    o.SetStringValue("warm_start_init_point", "yes");
    o.SetNumericValue("warm_start_bound_push", 1e-6);
    o.SetNumericValue("warm_start_bound_frac", 1e-6);
    o.SetNumericValue("warm_start_slack_bound_push", 1e-6);
    o.SetNumericValue("warm_start_slack_bound_frac", 1e-6);
    o.SetNumericValue("warm_start_mult_bound_push", 1e-6);
    o.SetNumericValue("mu_init", 1e-4);
  }
  if (impl_->app->Initialize() != Ipopt::Solve_Succeeded) {
    throw std::runtime_error("IpoptQpSolver: Ipopt failed to initialise");
  }
}

IpoptQpSolver::~IpoptQpSolver() = default;

QpResult IpoptQpSolver::solve(const SparseQp& qp, const QpPoint* warm) {
  const int n = qp.num_variables, m = qp.num_constraints;
  if (qp.q.size() != n || qp.z_lower.size() != n || qp.z_upper.size() != n ||
      qp.g_lower.size() != m || qp.g_upper.size() != m) {
    throw std::invalid_argument("IpoptQpSolver::solve: vector sizes do not match the dimensions");
  }
  for (size_t k = 0; k < qp.P_lower.size(); ++k) {
    if (qp.P_lower.rows[k] < qp.P_lower.cols[k] || qp.P_lower.rows[k] >= n ||
        qp.P_lower.cols[k] < 0) {
      throw std::invalid_argument("IpoptQpSolver::solve: P_lower entry outside the lower triangle");
    }
  }
  for (size_t k = 0; k < qp.G.size(); ++k) {
    if (qp.G.rows[k] < 0 || qp.G.rows[k] >= m || qp.G.cols[k] < 0 || qp.G.cols[k] >= n) {
      throw std::invalid_argument("IpoptQpSolver::solve: G entry out of range");
    }
  }
  const QpPoint* start =
      (settings_.warm_start && warm != nullptr && warm->valid(n, m)) ? warm : nullptr;
  impl_->app->Options()->SetStringValue("warm_start_init_point", start ? "yes" : "no");
  QpResult result;
  Impl& im = *impl_;
  Ipopt::ApplicationReturnStatus status;
  if (Ipopt::IsValid(im.nlp) && im.sameStructure(qp)) {
    im.nlp->bind(&qp, start, &result);
    status = im.app->ReOptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(Ipopt::GetRawPtr(im.nlp)));
  } else {
    im.nlp = new QpTnlp();  // reference-counted, owned by the SmartPtr
    im.nlp->bind(&qp, start, &result);
    im.n = n;
    im.m = m;
    im.p_rows = qp.P_lower.rows;
    im.p_cols = qp.P_lower.cols;
    im.g_rows = qp.G.rows;
    im.g_cols = qp.G.cols;
    status = im.app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(Ipopt::GetRawPtr(im.nlp)));
  }
  im.nlp->bind(nullptr, nullptr, nullptr);
  Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = impl_->app->Statistics();
  if (Ipopt::IsValid(stats)) result.iterations = stats->IterationCount();
  if (status == Ipopt::Solve_Succeeded) result.status = QpStatus::kSolved;
  if (status == Ipopt::Infeasible_Problem_Detected) result.status = QpStatus::kInfeasible;
  return result;
}

}  // namespace dtpp
