#include "dtpp/sim/segway_mpc.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "dtpp/sim/discretization.hpp"

namespace dtpp {

const char* mpcStatusName(MpcStatus s) {
  switch (s) {
    case MpcStatus::kSolved:
      return "solved";
    case MpcStatus::kShiftedPlan:
      return "shifted_plan";
    case MpcStatus::kBalance:
      return "balance";
  }
  return "?";
}

const char* mpcQpBackendName(MpcQpBackend b) {
  return b == MpcQpBackend::kSlsqp ? "slsqp" : "ipopt";
}

namespace {

using M = SegwayModel;
constexpr int kNx = M::kNx;
constexpr int kNu = M::kNu;

double wrapToPi(double a) {
  return std::remainder(a, 2.0 * M_PI);
}

// Shifts a stage-major vector of `count` blocks of `width` entries starting at `offset` one block
// towards the front; the last block is kept.
void shiftBlocks(Eigen::VectorXd* v, int offset, int count, int width) {
  for (int k = 0; k + 1 < count; ++k) {
    v->segment(offset + k * width, width) = v->segment(offset + (k + 1) * width, width);
  }
}

// Bounds of a predicted state x_k, k >= 1, whose position must stay in `box`: theta is free, the
// other entries are bounded by state_bounds minus bound_tightening (psi about psi_eq).
void stateBounds(const SegwayMpcParams& p, double psi_eq, const Box2& box, double inf, M::State* lo,
                 M::State* hi) {
  (*lo)[M::kX] = box.x_min;
  (*hi)[M::kX] = box.x_max;
  (*lo)[M::kY] = box.y_min;
  (*hi)[M::kY] = box.y_max;
  (*lo)[M::kTheta] = -inf;
  (*hi)[M::kTheta] = inf;
  const int other[4] = {M::kV, M::kThetaDot, M::kPsi, M::kPsiDot};
  for (int j = 0; j < 4; ++j) {
    const double centre = other[j] == M::kPsi ? psi_eq : 0.0;
    const double half = std::max(0.0, p.state_bounds[j] - p.bound_tightening[j]);
    (*lo)[other[j]] = centre - half;
    (*hi)[other[j]] = centre + half;
  }
}

// Lower triangle of the input part of P (= 2 x the cost): R, the two-wheel difference Q_diff and
// the rate penalty Q_rate, over the stacked inputs (u_0, ..., u_{N-1}).
Triplets inputHessianLower(const SegwayMpcParams& p) {
  Triplets t;
  for (int k = 0; k < p.horizon; ++k) {
    const int rate_terms = (k < p.horizon - 1) ? 2 : 1;  // (u_k - u_{k-1}) and (u_{k+1} - u_k)
    const int i1 = kNu * k, i2 = i1 + 1;
    t.add(i1, i1, 2.0 * (p.R[0] + p.Q_diff + p.Q_rate * rate_terms));
    t.add(i2, i1, -2.0 * p.Q_diff);
    t.add(i2, i2, 2.0 * (p.R[1] + p.Q_diff + p.Q_rate * rate_terms));
    if (k > 0) {
      t.add(i1, i1 - kNu, -2.0 * p.Q_rate);
      t.add(i2, i2 - kNu, -2.0 * p.Q_rate);
    }
  }
  return t;
}

}  // namespace

M::State SegwayMpc::goalState() const {
  M::State x_goal = M::State::Zero();
  x_goal[M::kX] = command_.waypoint.x();
  x_goal[M::kY] = command_.waypoint.y();
  x_goal[M::kPsi] = model_.equilibriumPitch();
  return x_goal;
}

SegwayMpc::SegwayMpc(const SegwayModel& model, const SegwayMpcParams& params)
    : model_(model),
      params_(params),
      solver_(params.qp),
      balance_(model, params.balance, params.dt, params.input_limit),
      n_term_(params.horizon),
      slsqp_(params.slsqp) {
  if (params.horizon < 2) throw std::invalid_argument("SegwayMpc: horizon must be >= 2");
  if (!(params.dt > 0.0)) throw std::invalid_argument("SegwayMpc: dt must be > 0");
  if (!(params.input_limit > 0.0)) throw std::invalid_argument("SegwayMpc: input_limit <= 0");
  if (params.sqp_iterations < 1) throw std::invalid_argument("SegwayMpc: sqp_iterations < 1");
  if (params.min_terminal_horizon < 1 || params.min_terminal_horizon > params.horizon) {
    throw std::invalid_argument("SegwayMpc: min_terminal_horizon outside [1, horizon]");
  }
  const bool soft = params.box_penalty_l1 > 0.0 || params.box_penalty_l2 > 0.0;
  if (params.backend == MpcQpBackend::kSlsqp && soft && !(params.box_penalty_l2 > 0.0)) {
    throw std::invalid_argument("SegwayMpc: the slsqp back end needs box_penalty_l2 > 0");
  }
}

SegwayMpc::~SegwayMpc() = default;

void SegwayMpc::setCommand(const RobotCommand& command) {
  if (!have_command_ || command.sequence != command_.sequence) n_term_ = params_.horizon;
  command_ = command;
  have_command_ = true;
}

void SegwayMpc::reset() {
  lin_x_.clear();
  lin_u_.clear();
  plan_x_.clear();
  plan_u_.clear();
  plan_age_ = 0;
  balancing_ = false;
  have_warm_ = false;
  warm_u_.resize(0);
  warm_rows_.clear();
  u_prev_.setZero();
  n_term_ = params_.horizon;
}

void SegwayMpc::discreteDynamics(int k, M::StateMatrix* Ad, M::InputMatrix* Bd,
                                 M::State* cd) const {
  M::StateMatrix A;
  M::InputMatrix B;
  M::State c;
  model_.linearize(lin_x_[k], lin_u_[k], &A, &B, &c);
  zohDiscretize<kNx, kNu>(A, B, c, params_.dt, Ad, Bd, cd);
}

void SegwayMpc::addSoftBoxRows(const Box2& box, int b, int sk, int row) {
  const double inf = SparseQp::kInfinity;
  SparseQp& qp = qp_;
  const int xy[2] = {M::kX, M::kY};
  const double lo[2] = {box.x_min, box.y_min}, hi[2] = {box.x_max, box.y_max};
  for (int a = 0; a < 2; ++a) {
    qp.G.add(row + 2 * a, b + xy[a], 1.0);  // X - s <= x_max
    qp.G.add(row + 2 * a, sk, -1.0);
    qp.g_lower[row + 2 * a] = -inf;
    qp.g_upper[row + 2 * a] = hi[a];
    qp.G.add(row + 2 * a + 1, b + xy[a], 1.0);  // X + s >= x_min
    qp.G.add(row + 2 * a + 1, sk, 1.0);
    qp.g_lower[row + 2 * a + 1] = lo[a];
    qp.g_upper[row + 2 * a + 1] = inf;
    qp.z_lower[b + xy[a]] = -inf;
    qp.z_upper[b + xy[a]] = inf;
  }
  qp.z_lower[sk] = 0.0;
  qp.z_upper[sk] = inf;
  qp.P_lower.add(sk, sk, 2.0 * params_.box_penalty_l2);
  qp.q[sk] = params_.box_penalty_l1;
}

void SegwayMpc::buildQp(const M::State& x0, int n_term) {
  const int N = params_.horizon;
  const bool soft = params_.box_penalty_l1 > 0.0 || params_.box_penalty_l2 > 0.0;
  const int u0 = kNx * (N + 1);  // index of u_0
  const int s0 = u0 + kNu * N;   // index of the slack of stage 1 (soft boxes only)
  const int n = s0 + (soft ? N : 0);
  const int m_dyn = kNx * N;
  const int m = m_dyn + (soft ? 4 * N : 0);
  const double psi_eq = model_.equilibriumPitch();
  const double inf = SparseQp::kInfinity;
  SparseQp& qp = qp_;
  qp.num_variables = n;
  qp.num_constraints = m;
  qp.P_lower.clear();
  qp.G.clear();
  qp.q = Eigen::VectorXd::Zero(n);
  qp.g_lower.resize(m);
  qp.g_upper.resize(m);
  qp.z_lower.resize(n);
  qp.z_upper.resize(n);

  // Dynamics x_{k+1} - Ad_k x_k - Bd_k u_k = cd_k, linearized along (lin_x_, lin_u_).
  for (int k = 0; k < N; ++k) {
    M::StateMatrix Ad;
    M::InputMatrix Bd;
    M::State cd;
    discreteDynamics(k, &Ad, &Bd, &cd);
    for (int i = 0; i < kNx; ++i) {
      const int row = kNx * k + i;
      qp.G.add(row, kNx * (k + 1) + i, 1.0);
      for (int j = 0; j < kNx; ++j) qp.G.add(row, kNx * k + j, -Ad(i, j));
      for (int j = 0; j < kNu; ++j) qp.G.add(row, u0 + kNu * k + j, -Bd(i, j));
      qp.g_lower[row] = qp.g_upper[row] = cd[i];
    }
  }

  // Cost: sum_{k>=1} (x_k - x_g)' Q_k (x_k - x_g) + u' R u + rate and difference terms; P = 2H.
  const M::State x_goal = goalState();
  for (int k = 1; k <= N; ++k) {
    const std::array<double, 7>& Qk = k >= n_term ? params_.Qf : params_.Q;
    for (int i = 0; i < kNx; ++i) {
      const int idx = kNx * k + i;
      qp.P_lower.add(idx, idx, 2.0 * Qk[i]);
      qp.q[idx] = -2.0 * Qk[i] * x_goal[i];
    }
  }
  const Triplets input_cost = inputHessianLower(params_);
  for (size_t e = 0; e < input_cost.size(); ++e)
    qp.P_lower.add(u0 + input_cost.rows[e], u0 + input_cost.cols[e], input_cost.values[e]);
  qp.q.segment<kNu>(u0) = -2.0 * params_.Q_rate * u_prev_;

  // Bounds: x_0 fixed to the measurement; boxes C (k < N_term) and C_f (k >= N_term) tightened,
  // as variable bounds (hard) or as rows with a slack (soft).
  qp.z_lower.segment<kNx>(0) = x0;
  qp.z_upper.segment<kNx>(0) = x0;
  const Box2 stage = command_.state_box.shrunk(params_.box_tightening);
  const Box2 terminal = command_.terminal_box.shrunk(params_.box_tightening);
  for (int k = 1; k <= N; ++k) {
    const Box2& box = k >= n_term ? terminal : stage;
    const int b = kNx * k;
    M::State lo, hi;
    stateBounds(params_, psi_eq, box, inf, &lo, &hi);
    qp.z_lower.segment<kNx>(b) = lo;
    qp.z_upper.segment<kNx>(b) = hi;
    if (soft) addSoftBoxRows(box, b, s0 + k - 1, m_dyn + 4 * (k - 1));
  }
  qp.z_lower.segment(u0, kNu * N).setConstant(-params_.input_limit);
  qp.z_upper.segment(u0, kNu * N).setConstant(params_.input_limit);
}

bool SegwayMpc::solveOnce(const M::State& x0, int n_term, MpcStepResult* out) {
  return params_.backend == MpcQpBackend::kSlsqp ? solveCondensed(x0, n_term, out)
                                                 : solveSparse(x0, n_term, out);
}

bool SegwayMpc::solveSparse(const M::State& x0, int n_term, MpcStepResult* out) {
  buildQp(x0, n_term);
  if (have_warm_) warm_.z.segment<kNx>(0) = x0;
  const QpResult r = solver_.solve(qp_, have_warm_ ? &warm_ : nullptr);
  out->qp_status = r.status;
  out->qp_iterations += r.iterations;
  if (!qpSucceeded(r.status)) return false;
  const int N = params_.horizon;
  const int u0 = kNx * (N + 1);
  plan_x_.resize(N + 1);
  plan_u_.resize(N);
  for (int k = 0; k <= N; ++k) plan_x_[k] = r.solution.z.segment<kNx>(kNx * k);
  for (int k = 0; k < N; ++k) plan_u_[k] = r.solution.z.segment<kNu>(u0 + kNu * k);
  warm_ = r.solution;
  have_warm_ = true;
  return true;
}

void SegwayMpc::shiftWarmStart() {
  const int N = params_.horizon;
  if (params_.backend == MpcQpBackend::kSlsqp) {
    shiftBlocks(&warm_u_, 0, N, kNu);
    // Row ids: x_k entry i is kNx (k - 1) + i, input j of stage k is kNx N + kNu k + j.
    std::vector<int> shifted;
    for (int r : warm_rows_) {
      const int back = r < kNx * N ? kNx : kNu;
      const int first = r < kNx * N ? 0 : kNx * N;
      if (r - back >= first) shifted.push_back(r - back);
    }
    warm_rows_ = shifted;
    return;
  }
  shiftBlocks(&warm_.z, 0, N + 1, kNx);
  shiftBlocks(&warm_.z, kNx * (N + 1), N, kNu);
  shiftBlocks(&warm_.bound_lower, 0, N + 1, kNx);
  shiftBlocks(&warm_.bound_lower, kNx * (N + 1), N, kNu);
  shiftBlocks(&warm_.bound_upper, 0, N + 1, kNx);
  shiftBlocks(&warm_.bound_upper, kNx * (N + 1), N, kNu);
  shiftBlocks(&warm_.lambda, 0, N, kNx);
  if (warm_.z.size() > kNx * (N + 1) + kNu * N) {  // soft boxes: slacks and their rows
    const int s0 = kNx * (N + 1) + kNu * N;
    shiftBlocks(&warm_.z, s0, N, 1);
    shiftBlocks(&warm_.bound_lower, s0, N, 1);
    shiftBlocks(&warm_.bound_upper, s0, N, 1);
    shiftBlocks(&warm_.lambda, kNx * N, N, 4);
  }
}

void SegwayMpc::buildCondensedQp(const M::State& x0, int n_term) {
  const int N = params_.horizon;
  const int n = kNu * N;
  const bool soft = params_.box_penalty_l1 > 0.0 || params_.box_penalty_l2 > 0.0;
  const double psi_eq = model_.equilibriumPitch();
  const double inf = std::numeric_limits<double>::infinity();
  CondensedQp& qp = cqp_;
  qp.S.setZero(kNx * N, n);
  qp.s.resize(kNx * N);
  qp.H.setZero(n, n);
  qp.f.setZero(n);
  qp.x_lo.resize(kNx * N);
  qp.x_hi.resize(kNx * N);
  qp.x_group.assign(kNx * N, -1);
  qp.groups.assign(soft ? N : 0, SoftGroup{params_.box_penalty_l1, params_.box_penalty_l2});
  qp.u_lo.setConstant(n, -params_.input_limit);
  qp.u_hi.setConstant(n, params_.input_limit);

  const M::State x_goal = goalState();
  const Box2 stage = command_.state_box.shrunk(params_.box_tightening);
  const Box2 terminal = command_.terminal_box.shrunk(params_.box_tightening);

  // Forward elimination x_{k+1} = Ad_k x_k + Bd_k u_k + cd_k: only the first kNu k columns of
  // S_k are non-zero, which the block products exploit.
  Eigen::Matrix<double, kNx, Eigen::Dynamic> Sk =
      Eigen::Matrix<double, kNx, Eigen::Dynamic>::Zero(kNx, n);
  M::State sk = x0;
  for (int k = 0; k < N; ++k) {
    M::StateMatrix Ad;
    M::InputMatrix Bd;
    M::State cd;
    discreteDynamics(k, &Ad, &Bd, &cd);
    const int cols = kNu * k;
    if (cols > 0) Sk.leftCols(cols) = (Ad * Sk.leftCols(cols)).eval();
    Sk.middleCols<kNu>(cols) = Bd;
    sk = Ad * sk + cd;
    const int used = cols + kNu;
    const int row = kNx * k;  // rows of x_{k+1}
    qp.S.block(row, 0, kNx, used) = Sk.leftCols(used);
    qp.s.segment<kNx>(row) = sk;

    // Cost (x - x_g)' Q (x - x_g) of x_{k+1}: H += S' 2Q S, f += S' 2Q (s - x_g).
    const std::array<double, 7>& Qk = k + 1 >= n_term ? params_.Qf : params_.Q;
    Eigen::Matrix<double, kNx, 1> q2;
    for (int i = 0; i < kNx; ++i) q2[i] = 2.0 * Qk[i];
    const Eigen::MatrixXd QS = q2.asDiagonal() * Sk.leftCols(used);
    qp.H.topLeftCorner(used, used).noalias() += Sk.leftCols(used).transpose() * QS;
    qp.f.head(used).noalias() += QS.transpose() * (sk - x_goal);

    // Bounds of x_{k+1}.
    M::State lo, hi;
    stateBounds(params_, psi_eq, k + 1 >= n_term ? terminal : stage, inf, &lo, &hi);
    qp.x_lo.segment<kNx>(row) = lo;
    qp.x_hi.segment<kNx>(row) = hi;
    if (soft) qp.x_group[row + M::kX] = qp.x_group[row + M::kY] = k;
  }
  const Triplets input_cost = inputHessianLower(params_);
  for (size_t e = 0; e < input_cost.size(); ++e) {
    const int r = input_cost.rows[e], c = input_cost.cols[e];
    qp.H(r, c) += input_cost.values[e];
    if (r != c) qp.H(c, r) += input_cost.values[e];
  }
  qp.f.head<kNu>() -= 2.0 * params_.Q_rate * u_prev_;
}

bool SegwayMpc::solveCondensed(const M::State& x0, int n_term, MpcStepResult* out) {
  buildCondensedQp(x0, n_term);
  const SlsqpResult r = slsqp_.solve(cqp_, warm_u_, warm_rows_);
  out->qp_status = r.status;
  out->qp_iterations += r.evaluations;
  if (!qpSucceeded(r.status)) return false;
  const int N = params_.horizon;
  plan_x_.resize(N + 1);
  plan_u_.resize(N);
  plan_x_[0] = x0;
  for (int k = 1; k <= N; ++k) plan_x_[k] = r.x.segment<kNx>(kNx * (k - 1));
  for (int k = 0; k < N; ++k) plan_u_[k] = r.u.segment<kNu>(kNu * k);
  warm_u_ = r.u;
  warm_rows_ = r.working_set;
  return true;
}

MpcStepResult SegwayMpc::step(const M::State& x_measured) {
  const auto wall_start = std::chrono::steady_clock::now();
  const int N = params_.horizon;
  MpcStepResult out;
  M::State x0 = x_measured;
  if (!have_command_) {
    // Hold: a box of one default cell around the current position.
    RobotCommand hold;
    hold.waypoint = x0.head<2>();
    hold.state_box = hold.terminal_box = {x0[0] - 0.5, x0[0] + 0.5, x0[1] - 0.5, x0[1] + 0.5};
    setCommand(hold);
  }
  if (lin_x_.empty()) {
    lin_x_.assign(N + 1, x0);
    lin_u_.assign(N, M::Input::Zero());
  } else {
    // Keep theta continuous with the linearization trajectory (the model's theta is unbounded).
    x0[M::kTheta] = lin_x_[0][M::kTheta] + wrapToPi(x0[M::kTheta] - lin_x_[0][M::kTheta]);
  }
  lin_x_[0] = x0;
  out.terminal_index = n_term_;

  bool ok = false;
  for (int it = 0; it < params_.sqp_iterations; ++it) {
    ok = solveOnce(x0, n_term_, &out);
    if (!ok) break;
    if (it + 1 < params_.sqp_iterations) {
      lin_x_ = plan_x_;  // re-linearize about the new plan (full SQP iteration)
      lin_u_ = plan_u_;
    }
  }

  if (ok) {
    out.status = MpcStatus::kSolved;
    out.u = plan_u_[0];
    plan_age_ = 0;
    balancing_ = false;
    // Next linearization: this plan shifted by one step (robot_models.md section 2.2).
    for (int k = 0; k < N; ++k) lin_x_[k] = plan_x_[k + 1];
    lin_x_[N] = plan_x_[N];
    for (int k = 0; k + 1 < N; ++k) lin_u_[k] = plan_u_[k + 1];
    lin_u_[N - 1] = plan_u_[N - 1];
    shiftWarmStart();
  } else {
    const int max_age = std::min(params_.fallback_plan_steps, N - 1);
    if (!balancing_ && !plan_u_.empty() && plan_age_ < max_age) {
      ++plan_age_;
      out.status = MpcStatus::kShiftedPlan;
      out.u = plan_u_[plan_age_];
      // Keep linearizing about the remainder of the stored plan.
      for (int k = 0; k <= N; ++k) lin_x_[k] = plan_x_[std::min(N, k + plan_age_ + 1)];
      for (int k = 0; k < N; ++k) lin_u_[k] = plan_u_[std::min(N - 1, k + plan_age_ + 1)];
    } else {
      if (!balancing_) balance_.setHoldPoint(x0.head<2>());
      balancing_ = true;
      out.status = MpcStatus::kBalance;
      out.u = balance_.compute(x0);
      lin_x_.assign(N + 1, x0);
      lin_u_.assign(N, M::Input::Zero());
      have_warm_ = false;
      warm_u_.resize(0);
      warm_rows_.clear();
    }
  }
  u_prev_ = out.u;
  if (params_.shrink_terminal_horizon) {
    n_term_ = std::max(params_.min_terminal_horizon, n_term_ - 1);
  }
  out.solve_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return out;
}

}  // namespace dtpp
