#pragma once
// Segway MPC of the paper (Section VI, eq. (MPC)): track the high-level waypoint x* with the
// axle position kept in the state box C (current cell U next cell) and, from the terminal index
// on, in the terminal box C_f (next cell), inputs in U = [-u_max, u_max]^2. The design follows
// the authors' code (robot_models.md section 2): horizon N = 40 at dt = 0.05 s, prediction with
// the reduced 7-state model re-linearized about the previous plan shifted by one step,
// a shrinking terminal index, and a fallback when a solve fails.
//
// Position boxes are soft by default (exact penalty, see box_penalty_l1).
//
// Solution method: sequential quadratic programming. Each iteration linearizes the model along
// the current guess, discretizes it exactly for a zero-order-hold input, and solves the QP of
// that linearization. With sqp_iterations = 1 this is the real-time iteration of the authors'
// code; more iterations re-linearize about the new plan. Two QP back ends solve the same QP:
//  - kSlsqp (default): the dynamics are eliminated (CondensedQp, inputs only) and NLopt's SLSQP
//    solves it with working-set screening (SlsqpQpSolver), warm-started from the shifted plan
//    and its active rows;
//  - kIpopt: the sparse QP in (x_0..x_N, u_0..u_{N-1}) with Ipopt (IpoptQpSolver).
//
// Fallback when the QP fails (infeasible, iteration or time limit): apply the next input of the
// last successful plan (the shifted plan) for up to fallback_plan_steps steps, then the LQR
// balance law (BalanceController) holding the robot where the plan ran out.

#include <Eigen/Core>
#include <array>
#include <memory>
#include <vector>

#include "dtpp/sim/balance_controller.hpp"
#include "dtpp/sim/condensed_qp.hpp"
#include "dtpp/sim/segway_model.hpp"
#include "dtpp/sim/sim_types.hpp"
#include "dtpp/sim/slsqp_qp_solver.hpp"
#include "dtpp/sim/sparse_qp.hpp"

namespace dtpp {

enum class MpcQpBackend {
  kSlsqp,  ///< Condensed QP, NLopt SLSQP with working-set screening (fast; default).
  kIpopt,  ///< Sparse QP, Ipopt interior point (the reference implementation).
};
const char* mpcQpBackendName(MpcQpBackend b);

struct SegwayMpcParams {
  int horizon = 40;           ///< N, prediction steps.
  double dt = 0.05;           ///< Control period = prediction step [s].
  double input_limit = 15.0;  ///< |u_i| <= input_limit (the set U).
  /// Diagonal stage weight Q on (X, Y, theta, v, theta_dot, psi - psi_eq, psi_dot) (segway_sim
  /// tuning) and terminal weight Q_f for stages k >= N_term.
  std::array<double, 7> Q{0.1, 0.1, 0.0, 0.0, 10.0, 1.0, 10.0};
  std::array<double, 7> Qf{100.0, 100.0, 0.0, 1.0, 100.0, 100.0, 200.0};
  std::array<double, 2> R{0.1, 0.1};
  double Q_rate = 0.1;  ///< Weight on ||u_k - u_{k-1}||^2 (and u_0 - previous input).
  double Q_diff = 1.0;  ///< Weight on (u_{1,k} - u_{2,k})^2.
  /// Symmetric bounds on (v, theta_dot, psi - psi_eq, psi_dot) for k >= 1 (theta is free).
  // psi: 0.5 rad instead of the reference 6.2832, which admits plans that flip the robot over
  // when the horizon is short (see docs/simulator.md).
  std::array<double, 4> state_bounds{5.0, 31.416, 0.5, 31.416};
  /// Tightening e of the boxes for k >= 1: X/Y margin [m] and the margins of state_bounds.
  double box_tightening = 0.02;
  std::array<double, 4> bound_tightening{0.1, 0.3, 0.1, 0.3};
  /// Decrement the terminal index N_term by one per control step (down to
  /// min_terminal_horizon) after each new command, so the deadline to reach C_f stays fixed in
  /// time (segway_sim main.launch). Off: N_term = N always.
  bool shrink_terminal_horizon = true;
  /// Exact-penalty softening of the position boxes: stage k >= 1 may leave its box by a slack
  /// s_k >= 0 at cost box_penalty_l1 s_k + box_penalty_l2 s_k^2. With an l1 weight above the
  /// constraint multipliers the solution is the hard-constrained one whenever that is feasible;
  /// when it is not (the robot was pushed out of C) the QP still has a solution that returns to
  /// the box as fast as the dynamics allow. box_penalty_l1 = 0 gives hard boxes (the authors'
  /// code), where an infeasible QP triggers the fallback.
  double box_penalty_l1 = 1e4;
  double box_penalty_l2 = 1e4;
  int min_terminal_horizon = 2;
  int sqp_iterations = 1;
  MpcQpBackend backend = MpcQpBackend::kSlsqp;
  QpSettings qp;                 ///< Ipopt back end.
  SlsqpSettings slsqp;           ///< SLSQP back end (needs box_penalty_l2 > 0 when boxes are soft).
  int fallback_plan_steps = 10;  ///< Steps of the shifted previous plan before the balance law.
  BalanceParams balance;
};

enum class MpcStatus {
  kSolved,       ///< Fresh solution applied.
  kShiftedPlan,  ///< Solve failed; next input of the last good plan applied.
  kBalance,      ///< Solve failed and no plan left; LQR balance law applied.
};
const char* mpcStatusName(MpcStatus s);

struct MpcStepResult {
  SegwayModel::Input u = SegwayModel::Input::Zero();  ///< Command to apply for one period.
  MpcStatus status = MpcStatus::kBalance;
  QpStatus qp_status = QpStatus::kError;  ///< Status of the last QP of this step.
  int qp_iterations = 0;   ///< Ipopt iterations or SLSQP evaluations, summed over SQP iterations.
  int terminal_index = 0;  ///< N_term used.
  double solve_seconds = 0.0;  ///< Wall time of this step (statistics only; never used).
};

class SegwayMpc {
 public:
  /// Throws std::invalid_argument for a horizon < 2, dt <= 0, a negative limit, or soft boxes
  /// with box_penalty_l2 <= 0 on the SLSQP back end.
  SegwayMpc(const SegwayModel& model, const SegwayMpcParams& params);
  ~SegwayMpc();

  /// Installs a high-level command; a new `sequence` resets N_term to N.
  void setCommand(const RobotCommand& command);
  const RobotCommand& command() const { return command_; }

  /// One control step from the measured state (SegwayModel order, absolute psi).
  MpcStepResult step(const SegwayModel::State& x_measured);

  /// Forgets the plan, warm start and previous input (the next step starts cold).
  void reset();

  /// Last successful plan: N+1 states and N inputs (empty before the first success).
  const std::vector<SegwayModel::State>& plannedStates() const { return plan_x_; }
  const std::vector<SegwayModel::Input>& plannedInputs() const { return plan_u_; }
  const SegwayMpcParams& params() const { return params_; }

 private:
  SegwayModel::State goalState() const;  ///< x_g: the waypoint, upright (psi = psi_eq).
  /// Ad_k, Bd_k, cd_k: the model linearized at (lin_x_[k], lin_u_[k]), zero-order hold over dt.
  void discreteDynamics(int k, SegwayModel::StateMatrix* Ad, SegwayModel::InputMatrix* Bd,
                        SegwayModel::State* cd) const;
  /// The soft box rows of stage variable block b (slack column sk, first row `row`).
  void addSoftBoxRows(const Box2& box, int b, int sk, int row);
  void buildQp(const SegwayModel::State& x0, int n_term);
  void buildCondensedQp(const SegwayModel::State& x0, int n_term);
  bool solveOnce(const SegwayModel::State& x0, int n_term, MpcStepResult* out);
  bool solveSparse(const SegwayModel::State& x0, int n_term, MpcStepResult* out);
  bool solveCondensed(const SegwayModel::State& x0, int n_term, MpcStepResult* out);
  void shiftWarmStart();

  SegwayModel model_;
  SegwayMpcParams params_;
  IpoptQpSolver solver_;
  BalanceController balance_;
  RobotCommand command_;
  bool have_command_ = false;
  int n_term_;
  // Linearization trajectory (x_bar, u_bar) and last good plan.
  std::vector<SegwayModel::State> lin_x_;
  std::vector<SegwayModel::Input> lin_u_;
  std::vector<SegwayModel::State> plan_x_;
  std::vector<SegwayModel::Input> plan_u_;
  int plan_age_ = 0;  ///< Control steps since plan_x_/plan_u_ were computed.
  bool balancing_ = false;
  SegwayModel::Input u_prev_ = SegwayModel::Input::Zero();
  SparseQp qp_;
  QpPoint warm_;
  bool have_warm_ = false;
  SlsqpQpSolver slsqp_;
  CondensedQp cqp_;
  Eigen::VectorXd warm_u_;      ///< SLSQP start point (shifted plan); empty = cold.
  std::vector<int> warm_rows_;  ///< SLSQP working set of the last solve, shifted.
};

}  // namespace dtpp
