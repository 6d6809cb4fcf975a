// The ODE world with its controllers: balance, route following inside the boxes, contacts,
// uncertain cells, agreement of the ODE Segway with the reduced model, determinism, bad input.
#include "dtpp/sim/physics_world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

namespace dtpp {
namespace {

using M = SegwayModel;

GridDescription grid5() {
  GridDescription g;
  g.width = 5;
  g.height = 5;
  g.cell_size = 1.0;
  g.obstacles = {{2, 2}};
  g.uncertain = {{4, 1}};
  g.uncertain_blocked = {true};
  return g;
}

std::unique_ptr<PhysicsWorld> makeWorld(const GridDescription& g = grid5(),
                                        const SegwayConfig& s = SegwayConfig()) {
  return std::make_unique<PhysicsWorld>(g, PhysicsWorldParams(), s, TurtlebotConfig());
}

TEST(PhysicsWorld, SegwayReleasedWithAPitchDisturbanceBalances) {
  for (double offset : {0.15, -0.15}) {
    auto w = makeWorld();
    w->addRobot(RobotKind::kSegway, 1, {0, 0}, 0.3, offset);
    EXPECT_NEAR(w->robotState(1).pitch, M().equilibriumPitch() + offset, 1e-9);
    w->advance(6.0);
    const RobotState s = w->robotState(1);
    EXPECT_NEAR(s.pitch, M().equilibriumPitch(), 0.01) << "offset " << offset;
    EXPECT_NEAR(s.forward_speed, 0.0, 0.02);
    EXPECT_TRUE(s.in_terminal_box);
    EXPECT_FALSE(w->robotStats(1).ever_fallen);
    EXPECT_EQ(w->contactOnsetCount(ContactKind::kRobotGround), 0);
  }
}

TEST(PhysicsWorld, SegwayWithoutTorqueFalls) {
  // The control experiment for the balance test: the same kind of release with zero torque.
  auto w = makeWorld();
  w->addRobot(RobotKind::kSegway, 1, {0, 0}, 0.0, 0.05);
  w->setInputOverride(1, M::Input::Zero());
  w->advance(3.0);
  EXPECT_TRUE(w->robotStats(1).ever_fallen);
  EXPECT_TRUE(w->robotState(1).fallen);
  EXPECT_GE(w->contactOnsetCount(ContactKind::kRobotGround), 1);  // the head hit the ground
}

// Open loop from a small lean with constant torques for 0.5 s (an unstable fall, so errors grow
// about e^(4.3 * 0.5) ~ 9 times): the ODE bodies and RK4 on the reduced model must agree.
void expectOdeMatchesModel(const SegwayParams& params, const M::Input& u) {
  SegwayConfig cfg;
  cfg.model = params;
  const M model(params);
  auto w = makeWorld(grid5(), cfg);
  w->addRobot(RobotKind::kSegway, 1, {1, 0}, 0.0, 0.02);
  w->setInputOverride(1, u);
  M::State x = w->segwayState(1);
  for (int i = 0; i < 500; ++i) {
    w->step();
    x = model.rk4Step(x, u, 0.001);
  }
  const M::State y = w->segwayState(1);
  const double dpsi = std::abs(x[M::kPsi] - model.equilibriumPitch());
  EXPECT_GT(dpsi, 0.05);  // a real excursion
  EXPECT_NEAR(y[M::kPsi], x[M::kPsi], 0.02 * dpsi) << u.transpose();
  EXPECT_NEAR(y[M::kV], x[M::kV], 0.02 * std::abs(x[M::kV]) + 1e-3) << u.transpose();
  // The ODE wheels have a small inertia about their diameter, which the model neglects.
  EXPECT_NEAR(y[M::kThetaDot], x[M::kThetaDot], 0.02 * std::abs(x[M::kThetaDot]) + 1e-3);
  EXPECT_NEAR(y[M::kX], x[M::kX], 5e-3);
}

TEST(PhysicsWorld, OdeSegwayAgreesWithTheReducedModelDrivingStraight) {
  expectOdeMatchesModel(SegwayParams(), M::Input(1.5, 1.5));
  expectOdeMatchesModel(SegwayParams(), M::Input(0.0, 0.0));
}

TEST(PhysicsWorld, OdeSegwayAgreesWithTheReducedModelTurningWhenA2EqualsC2) {
  // Known difference (docs/simulator.md): the reference model's (A2 - C2) theta_dot^2 terms do
  // not conserve energy (segway_model_test), while ODE integrates rigid-body mechanics; with
  // A2 = C2 those terms vanish and the turning dynamics agree.
  SegwayParams p;
  p.A2 = p.C2;
  expectOdeMatchesModel(p, M::Input(-2.0, 2.0));
}

struct RouteResult {
  std::vector<double> step_times;
  double max_violation = 0.0;
};

// Commands one move per high-level step and advances as soon as the robot is in C_f (as the
// paper's step counter does for a single robot). Waypoint: the next cell's centre.
RouteResult runRoute(PhysicsWorld& w, AgentId id, const std::vector<Cell>& path, double timeout) {
  RouteResult out;
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    w.setCommand(id, RobotCommand::forMove(path[i], path[i + 1], cellCentre(path[i + 1], 1.0), 1.0,
                                           static_cast<long>(i)));
    const double t0 = w.time();
    double t = -1.0;
    while (w.time() - t0 < timeout) {
      w.step();
      if (w.robotState(id).in_terminal_box) {
        t = w.time() - t0;
        break;
      }
    }
    out.step_times.push_back(t);
  }
  out.max_violation = w.robotStats(id).max_state_box_violation;
  return out;
}

TEST(PhysicsWorld, SegwayReachesEachWaypointBoxInsideC) {
  auto w = makeWorld();
  w->addRobot(RobotKind::kSegway, 1, {0, 0}, 0.0);
  const std::vector<Cell> path = {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {3, 1}, {3, 2}, {3, 3}, {2, 3}};
  const RouteResult r = runRoute(*w, 1, path, 4.0);
  double worst_time = 0.0;
  for (size_t i = 0; i < r.step_times.size(); ++i) {
    EXPECT_GT(r.step_times[i], 0.0) << "step " << i << " not reached within 4 s";
    worst_time = std::max(worst_time, r.step_times[i]);
  }
  w->advance(3.0);  // and it settles in the last cell
  const RobotState s = w->robotState(1);
  EXPECT_TRUE(s.in_terminal_box);
  std::cout << "[ segway ] slowest step " << worst_time << " s, max C violation " << r.max_violation
            << " m, solves " << w->robotStats(1).mpc_solved << " fallbacks "
            << w->robotStats(1).mpc_shifted_plan + w->robotStats(1).mpc_balance << "\n";
  RecordProperty("max_state_box_violation_m", std::to_string(r.max_violation));
  EXPECT_LE(worst_time, 2.1);  // the MPC's terminal deadline is N dt = 2 s
  EXPECT_LE(r.max_violation, 0.01);
  EXPECT_FALSE(w->robotStats(1).ever_fallen);
  EXPECT_EQ(w->contactOnsetCount(ContactKind::kRobotObstacle), 0);
}

TEST(PhysicsWorld, TurtlebotReachesEachWaypointBoxInsideC) {
  auto w = makeWorld();
  w->addRobot(RobotKind::kTurtlebot, 7, {0, 0}, M_PI);  // facing away from the first move
  const std::vector<Cell> path = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 2}, {1, 2}};
  const RouteResult r = runRoute(*w, 7, path, 10.0);
  double worst_time = 0.0;
  for (size_t i = 0; i < r.step_times.size(); ++i) {
    EXPECT_GT(r.step_times[i], 0.0) << "step " << i << " not reached within 10 s";
    worst_time = std::max(worst_time, r.step_times[i]);
  }
  std::cout << "[ turtlebot ] slowest step " << worst_time << " s, max C violation "
            << r.max_violation << " m\n";
  RecordProperty("max_state_box_violation_m", std::to_string(r.max_violation));
  // From the cell centre the box edge is 0.5 m away: at 0.22 m/s < 2.3 s driving plus turning.
  EXPECT_LE(worst_time, 5.0);
  EXPECT_LE(r.max_violation, 0.01);
  w->advance(6.0);
  const RobotState s = w->robotState(7);
  EXPECT_LT((s.planarPosition() - cellCentre({1, 2}, 1.0)).norm(), 0.05);
}

TEST(PhysicsWorld, TurtlebotDrivenIntoAnObstacleReportsARobotObstacleContact) {
  auto w = makeWorld();
  w->addRobot(RobotKind::kTurtlebot, 3, {1, 2}, 0.0);  // facing the obstacle at [2, 2]
  w->setTwistOverride(3, 0.2, 0.0);
  w->advance(4.0);
  const std::vector<Contact> onsets = w->takeContactOnsets();
  ASSERT_FALSE(onsets.empty());
  bool found = false;
  for (const Contact& c : onsets) {
    if (c.kind == ContactKind::kRobotObstacle && c.robot_a == 3 && c.obstacle_cell == Cell{2, 2}) {
      found = true;
      EXPECT_FALSE(c.uncertain_cell);
      EXPECT_NEAR(c.position.x(), 2.0, 0.02);  // on the obstacle's west face
    }
    EXPECT_NE(c.kind, ContactKind::kRobotRobot);
  }
  EXPECT_TRUE(found);
  EXPECT_LT(w->robotState(3).position.x(), 2.0);  // it did not pass through
  EXPECT_FALSE(w->contacts().empty());            // still pushing
}

TEST(PhysicsWorld, TwoRobotsDrivenIntoEachOtherReportARobotRobotContact) {
  auto w = makeWorld();
  w->addRobot(RobotKind::kTurtlebot, 1, {0, 3}, 0.0);
  w->addRobot(RobotKind::kTurtlebot, 2, {1, 3}, M_PI);
  w->setTwistOverride(1, 0.2, 0.0);
  w->setTwistOverride(2, 0.2, 0.0);
  w->advance(1.0);
  EXPECT_EQ(w->contactOnsetCount(ContactKind::kRobotRobot), 0);  // 1 m apart: not yet
  w->advance(3.0);
  EXPECT_GE(w->contactOnsetCount(ContactKind::kRobotRobot), 1);
  bool found = false;
  for (const Contact& c : w->takeContactOnsets()) {
    if (c.kind == ContactKind::kRobotRobot) {
      found = true;
      EXPECT_EQ(c.robot_a, 1);
      EXPECT_EQ(c.robot_b, 2);
      EXPECT_NEAR(c.position.x(), 1.0, 0.05);
    }
  }
  EXPECT_TRUE(found);
  EXPECT_EQ(w->contactOnsetCount(ContactKind::kRobotObstacle), 0);
}

TEST(PhysicsWorld, SegwayDrivenIntoAnObstacleReportsARobotObstacleContact) {
  auto w = makeWorld();
  w->addRobot(RobotKind::kSegway, 1, {2, 1}, M_PI / 2);
  // A move "into" the obstacle cell [2, 2]: the MPC drives north until the hull hits it.
  w->setCommand(1, RobotCommand::forMove({2, 1}, {2, 2}, {2.5, 2.5}, 1.0, 1));
  w->advance(4.0);
  bool found = false;
  for (const Contact& c : w->takeContactOnsets()) {
    found |=
        c.kind == ContactKind::kRobotObstacle && c.robot_a == 1 && c.obstacle_cell == Cell{2, 2};
  }
  EXPECT_TRUE(found);
  EXPECT_LT(w->robotState(1).position.y(), 2.0);
}

TEST(PhysicsWorld, UncertainCellObstacleExistsExactlyWhenBlocked) {
  auto w = makeWorld();
  const Cell u{4, 1};
  EXPECT_TRUE(w->uncertainBlocked(u));
  EXPECT_TRUE(w->obstaclePresent(u));
  EXPECT_TRUE(w->obstaclePresent({2, 2}));
  EXPECT_FALSE(w->obstaclePresent({1, 1}));
  w->setUncertainBlocked(u, false);
  EXPECT_FALSE(w->uncertainBlocked(u));
  EXPECT_FALSE(w->obstaclePresent(u));
  w->setUncertainBlocked(u, true);
  EXPECT_TRUE(w->obstaclePresent(u));

  // Blocked: a robot driving east from [3, 1] is stopped at x = 4 with a contact on the cell.
  w->addRobot(RobotKind::kTurtlebot, 1, {3, 1}, 0.0);
  w->setTwistOverride(1, 0.2, 0.0);
  w->advance(3.0);
  bool hit = false;
  for (const Contact& c : w->takeContactOnsets()) {
    hit |= c.kind == ContactKind::kRobotObstacle && c.uncertain_cell && c.obstacle_cell == u;
  }
  EXPECT_TRUE(hit);
  EXPECT_LT(w->robotState(1).position.x(), 4.0);

  // Free: the same robot drives on into the cell, and no new contact appears.
  w->setUncertainBlocked(u, false);
  w->advance(3.0);
  EXPECT_TRUE(w->takeContactOnsets().empty());
  EXPECT_GT(w->robotState(1).position.x(), 4.2);
}

TEST(PhysicsWorld, IsDeterministic) {
  auto run = [] {
    auto w = makeWorld();
    w->addRobot(RobotKind::kSegway, 1, {0, 0}, 0.0, 0.05);
    w->addRobot(RobotKind::kTurtlebot, 2, {0, 4}, 0.0);
    w->setCommand(1, RobotCommand::forMove({0, 0}, {1, 0}, {1.5, 0.5}, 1.0, 1));
    w->setCommand(2, RobotCommand::forMove({0, 4}, {1, 4}, {1.5, 4.5}, 1.0, 1));
    w->advance(2.0);
    return std::make_pair(w->robotState(1), w->robotState(2));
  };
  const auto a = run(), b = run();
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(a.first.position[i], b.first.position[i]);
    EXPECT_EQ(a.second.position[i], b.second.position[i]);
  }
  EXPECT_EQ(a.first.orientation_wxyz, b.first.orientation_wxyz);
  EXPECT_GT(a.first.position.x(), 0.6);  // it moved: not a trivial comparison
}

TEST(PhysicsWorld, ReportsStateForOdometry) {
  auto w = makeWorld();
  w->addRobot(RobotKind::kTurtlebot, 5, {0, 0}, M_PI / 2);
  w->setTwistOverride(5, 0.1, 0.0);
  w->advance(2.0);
  const RobotState s = w->robotState(5);
  EXPECT_NEAR(s.yaw, M_PI / 2, 0.01);
  EXPECT_NEAR(s.linear_velocity_body.x(), 0.1, 0.005);  // forward in base_link
  EXPECT_NEAR(s.linear_velocity_body.y(), 0.0, 0.005);
  EXPECT_NEAR(s.position.y(), 0.5 + 0.1 * 2.0, 0.02);
  EXPECT_NEAR(s.orientation_wxyz.norm(), 1.0, 1e-9);
  EXPECT_NEAR(w->time(), 2.0, 1e-12);
  EXPECT_EQ(w->stepCount(), 2000);
}

TEST(PhysicsWorld, RejectsBadInput) {
  auto w = makeWorld();
  w->addRobot(RobotKind::kTurtlebot, 1, {0, 0});
  EXPECT_THROW(w->addRobot(RobotKind::kTurtlebot, 1, {1, 0}), std::invalid_argument);
  EXPECT_THROW(w->addRobot(RobotKind::kSegway, 2, {2, 2}), std::invalid_argument);  // obstacle
  EXPECT_THROW(w->addRobot(RobotKind::kSegway, 2, {5, 0}), std::invalid_argument);  // outside
  EXPECT_THROW(w->setUncertainBlocked({0, 0}, true), std::invalid_argument);
  EXPECT_THROW(w->robotState(9), std::out_of_range);
  EXPECT_THROW(w->setInputOverride(1, M::Input::Zero()), std::invalid_argument);
  GridDescription g = grid5();
  g.uncertain_blocked.clear();
  EXPECT_THROW(makeWorld(g), std::invalid_argument);
  PhysicsWorldParams p;
  p.dt = 0.003;  // 0.05 s is not a multiple
  EXPECT_THROW(PhysicsWorld(grid5(), p, SegwayConfig(), TurtlebotConfig()), std::invalid_argument);
}

}  // namespace
}  // namespace dtpp
