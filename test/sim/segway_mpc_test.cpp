// Segway MPC and balance law in closed loop with the reduced nonlinear model (RK4 at 1 kHz, input
// held for the control period): the plant is the model itself, so these tests isolate the
// controller from ODE. Physics-in-the-loop tests are in physics_world_test.cpp.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "dtpp/sim/balance_controller.hpp"
#include "dtpp/sim/discretization.hpp"
#include "dtpp/sim/segway_mpc.hpp"

namespace dtpp {
namespace {

using M = SegwayModel;

M::State restAt(const SegwayModel& m, double x, double y, double theta = 0.0) {
  M::State s = M::State::Zero();
  s << x, y, theta, 0.0, 0.0, m.equilibriumPitch(), 0.0;
  return s;
}

M::State simulate(const SegwayModel& m, M::State x, const M::Input& u, double T) {
  const int n = static_cast<int>(std::lround(T / 0.001));
  for (int i = 0; i < n; ++i) x = m.rk4Step(x, u, 0.001);
  return x;
}

TEST(ZohDiscretization, MatchesTheExactSolutionOfAScalarSystem) {
  // x_dot = a x + b u + c: x(dt) = e^{a dt} x + (e^{a dt} - 1)/a (b u + c).
  Eigen::Matrix<double, 1, 1> A, B, c, Ad, Bd, cd;
  A << -2.0;
  B << 3.0;
  c << 0.5;
  zohDiscretize<1, 1>(A, B, c, 0.1, &Ad, &Bd, &cd);
  const double e = std::exp(-0.2);
  EXPECT_NEAR(Ad(0), e, 1e-14);
  EXPECT_NEAR(Bd(0), (e - 1.0) / -2.0 * 3.0, 1e-14);
  EXPECT_NEAR(cd(0), (e - 1.0) / -2.0 * 0.5, 1e-14);
}

TEST(BalanceController, ClosedLoopIsStableAndBalancesTheNonlinearModel) {
  SegwayModel m;
  BalanceController lqr(m, BalanceParams(), 0.05, 15.0);
  // Linear check: the discrete closed loop of the 5-state model has spectral radius < 1.
  M::StateMatrix A7;
  M::InputMatrix B7;
  M::State c7;
  m.linearize(restAt(m, 0, 0), M::Input::Zero(), &A7, &B7, &c7);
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
  zohDiscretize<5, 2>(A, B, Eigen::Matrix<double, 5, 1>::Zero(), 0.05, &Ad, &Bd, &cd);
  const Eigen::Matrix<double, 5, 5> closed = Ad - Bd * lqr.gain();
  EXPECT_LT(closed.eigenvalues().cwiseAbs().maxCoeff(), 0.999);
  EXPECT_GT(Ad.eigenvalues().cwiseAbs().maxCoeff(), 1.1);  // open loop is unstable

  // Nonlinear: released 0.15 rad forward of upright, it recovers and holds its place.
  M::State x = restAt(m, 0.5, 0.5);
  x[M::kPsi] += 0.15;
  lqr.setHoldPoint({0.5, 0.5});
  for (int k = 0; k < 200; ++k) x = simulate(m, x, lqr.compute(x), 0.05);
  // Pitch settles fast; the weak position hold (Q_p = 1) creeps back slowly.
  EXPECT_NEAR(x[M::kPsi], m.equilibriumPitch(), 5e-3);
  EXPECT_NEAR(x[M::kV], 0.0, 0.05);
  EXPECT_NEAR(x[M::kX], 0.5, 0.2);
}

struct LegReport {
  bool reached = false;
  double time = 0.0;
  double max_violation = 0.0;
};

// Drives the model along `path` (one command per move, waypoint = next cell centre) and returns
// what happened on each leg; a leg ends when the axle is in C_f.
std::vector<LegReport> driveModel(SegwayMpc& mpc, const SegwayModel& m, M::State& x,
                                  const std::vector<Cell>& path, double leg_timeout,
                                  std::vector<MpcStatus>* statuses = nullptr) {
  std::vector<LegReport> legs;
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const RobotCommand cmd = RobotCommand::forMove(
        path[i], path[i + 1], cellCentre(path[i + 1], 1.0), 1.0, static_cast<long>(i));
    mpc.setCommand(cmd);
    LegReport leg;
    for (double t = 0.0; t < leg_timeout; t += 0.05) {
      const MpcStepResult r = mpc.step(x);
      if (statuses) statuses->push_back(r.status);
      EXPECT_LE(r.u.cwiseAbs().maxCoeff(), 15.0 + 1e-6);
      for (int j = 0; j < 50; ++j) {
        x = m.rk4Step(x, r.u, 0.001);
        leg.max_violation = std::max(leg.max_violation, cmd.state_box.violation(x.head<2>()));
      }
      if (cmd.terminal_box.contains(x.head<2>())) {
        leg.reached = true;
        leg.time = t + 0.05;
        break;
      }
    }
    legs.push_back(leg);
  }
  return legs;
}

TEST(SegwayMpc, FollowsARouteWithATurnInsideTheBoxes) {
  SegwayModel m;
  SegwayMpc mpc(m, SegwayMpcParams());
  M::State x = restAt(m, 0.5, 0.5);
  const std::vector<Cell> path = {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}, {1, 2}};
  std::vector<MpcStatus> statuses;
  const auto legs = driveModel(mpc, m, x, path, 5.0, &statuses);
  double worst = 0.0;
  for (size_t i = 0; i < legs.size(); ++i) {
    EXPECT_TRUE(legs[i].reached) << "leg " << i;
    // N_term shrinks to reach C_f within N dt = 2 s of the command (plus the last step).
    EXPECT_LE(legs[i].time, 2.05 + 1e-9) << "leg " << i;
    worst = std::max(worst, legs[i].max_violation);
  }
  RecordProperty("max_state_box_violation_m", std::to_string(worst));
  EXPECT_LE(worst, 1e-3);
  for (MpcStatus s : statuses) EXPECT_EQ(s, MpcStatus::kSolved);
  EXPECT_NEAR(x[M::kPsi], m.equilibriumPitch(), 0.5);
}

TEST(SegwayMpc, IsDeterministic) {
  SegwayModel m;
  M::State a = restAt(m, 0.5, 0.5), b = a;
  SegwayMpc ma(m, SegwayMpcParams()), mb(m, SegwayMpcParams());
  const std::vector<Cell> path = {{0, 0}, {1, 0}, {1, 1}};
  driveModel(ma, m, a, path, 3.0);
  driveModel(mb, m, b, path, 3.0);
  for (int i = 0; i < 7; ++i) EXPECT_EQ(a[i], b[i]);  // bit-identical
}

TEST(SegwayMpc, SoftBoxesBringARobotPushedOutOfCBack) {
  SegwayModel m;
  SegwayMpc mpc(m, SegwayMpcParams());
  M::State x = restAt(m, 1.08, 0.5);  // 8 cm east of the hold box [0, 1] x [0, 1]
  mpc.setCommand(RobotCommand::forMove({0, 0}, {0, 0}, {0.5, 0.5}, 1.0, 1));
  for (int k = 0; k < 60; ++k) {
    const MpcStepResult r = mpc.step(x);
    EXPECT_EQ(r.status, MpcStatus::kSolved);
    x = simulate(m, x, r.u, 0.05);
  }
  EXPECT_TRUE(cellBox({0, 0}, 1.0).contains(x.head<2>())) << x.transpose();
}

TEST(SegwayMpc, HardBoxesFallBackToTheShiftedPlanThenToTheBalanceLaw) {
  SegwayModel m;
  SegwayMpcParams p;
  p.box_penalty_l1 = p.box_penalty_l2 = 0.0;  // hard boxes: infeasible QPs fail
  p.fallback_plan_steps = 4;
  p.qp.max_iterations = 25;  // an infeasible QP runs to the limit; keep the test short
  SegwayMpc mpc(m, p);
  M::State x = restAt(m, 0.5, 0.5);
  mpc.setCommand(RobotCommand::forMove({0, 0}, {0, 0}, {0.5, 0.5}, 1.0, 1));
  ASSERT_EQ(mpc.step(x).status, MpcStatus::kSolved);
  const M::Input planned1 = mpc.plannedInputs()[1];
  // Teleport the robot 0.4 m out of its box: no input can bring it back within one step.
  x[M::kX] = 1.4;
  std::vector<MpcStatus> seen;
  M::Input first_fallback = M::Input::Zero();
  for (int k = 0; k < 8; ++k) {
    const MpcStepResult r = mpc.step(x);
    if (k == 0) first_fallback = r.u;
    seen.push_back(r.status);
    EXPECT_FALSE(qpSucceeded(r.qp_status));
    x = simulate(m, x, r.u, 0.05);
    x[M::kX] = 1.4;  // keep it out
  }
  const std::vector<MpcStatus> expected = {MpcStatus::kShiftedPlan, MpcStatus::kShiftedPlan,
                                           MpcStatus::kShiftedPlan, MpcStatus::kShiftedPlan,
                                           MpcStatus::kBalance,     MpcStatus::kBalance,
                                           MpcStatus::kBalance,     MpcStatus::kBalance};
  EXPECT_EQ(seen, expected);
  EXPECT_EQ(first_fallback, planned1);  // the next input of the stored plan
  // The balance law keeps it upright.
  for (int k = 0; k < 60; ++k) {
    const MpcStepResult r = mpc.step(x);
    x = simulate(m, x, r.u, 0.05);
    x[M::kX] = 1.4;
  }
  EXPECT_NEAR(x[M::kPsi], m.equilibriumPitch(), 0.02);
}

// The two QP back ends solve the same QP (condensed with SLSQP, sparse with Ipopt): fed the same
// measured states along a route, they must command the same inputs to within the solvers'
// tolerances, and both must keep the robot in its boxes.
TEST(SegwayMpc, SlsqpAndIpoptBackEndsCommandTheSameInputs) {
  SegwayModel m;
  SegwayMpcParams ps, pi;
  pi.backend = MpcQpBackend::kIpopt;
  pi.qp.tolerance = 1e-9;
  SegwayMpc slsqp(m, ps), ipopt(m, pi);
  M::State x = restAt(m, 0.5, 0.5);
  const std::vector<Cell> path = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  double worst = 0.0, largest = 0.0;
  int steps = 0;
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const RobotCommand cmd =
        RobotCommand::forMove(path[i], path[i + 1], cellCentre(path[i + 1], 1.0), 1.0, long(i));
    slsqp.setCommand(cmd);
    ipopt.setCommand(cmd);
    for (int k = 0; k < 42; ++k, ++steps) {  // N_term shrinks: C_f is reached within 2.05 s
      const MpcStepResult a = slsqp.step(x), b = ipopt.step(x);
      ASSERT_EQ(a.status, MpcStatus::kSolved) << "step " << steps;
      ASSERT_EQ(b.status, MpcStatus::kSolved) << "step " << steps;
      worst = std::max(worst, (a.u - b.u).cwiseAbs().maxCoeff());
      largest = std::max(largest, a.u.cwiseAbs().maxCoeff());
      x = simulate(m, x, a.u, 0.05);
    }
    EXPECT_TRUE(cmd.terminal_box.contains(x.head<2>())) << "leg " << i;
  }
  EXPECT_GT(largest, 1.0);  // the inputs are not trivially zero
  EXPECT_LT(worst, 1e-4) << "max |u_slsqp - u_ipopt| over " << steps << " steps";
  RecordProperty("max_input_difference", std::to_string(worst));
}

TEST(SegwayMpc, RejectsBadParameters) {
  SegwayModel m;
  SegwayMpcParams p;
  p.horizon = 1;
  EXPECT_THROW(SegwayMpc(m, p), std::invalid_argument);
  p = SegwayMpcParams();
  p.min_terminal_horizon = 41;
  EXPECT_THROW(SegwayMpc(m, p), std::invalid_argument);
  p = SegwayMpcParams();
  p.box_penalty_l2 = 0.0;  // pure l1 penalty: the SLSQP back end needs a curved slack cost
  EXPECT_THROW(SegwayMpc(m, p), std::invalid_argument);
  p.backend = MpcQpBackend::kIpopt;
  EXPECT_NO_THROW(SegwayMpc(m, p));
}

}  // namespace
}  // namespace dtpp
