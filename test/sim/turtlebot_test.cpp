// Turtlebot model and PID on the kinematic unicycle: wheel mapping (closed form), saturation,
// and the controller reaching its target without leaving C.
#include <gtest/gtest.h>

#include <cmath>

#include "dtpp/sim/turtlebot_model.hpp"
#include "dtpp/sim/turtlebot_pid.hpp"

namespace dtpp {
namespace {

TEST(TurtlebotModel, WheelMappingRoundTripsAndMatchesClosedForm) {
  TurtlebotParams p;
  const WheelRates w = wheelRatesFromTwist(p, 0.1, 0.5);
  EXPECT_NEAR(w.right, (0.1 + 0.5 * 0.08) / 0.033, 1e-12);
  EXPECT_NEAR(w.left, (0.1 - 0.5 * 0.08) / 0.033, 1e-12);
  const Eigen::Vector2d t = twistFromWheelRates(p, w);
  EXPECT_NEAR(t.x(), 0.1, 1e-12);
  EXPECT_NEAR(t.y(), 0.5, 1e-12);
}

TEST(TurtlebotModel, SaturationKeepsEachWheelWithinTheRimSpeedLimit) {
  TurtlebotParams p;
  const Eigen::Vector2d s = saturateTwist(p, 1.0, 5.0);
  EXPECT_LE(std::abs(s.x()) + std::abs(s.y()) * p.wheel_separation / 2.0,
            p.max_linear_speed + 1e-12);
  EXPECT_LE(std::abs(s.y()), p.max_angular_speed);
  const Eigen::Vector2d ok = saturateTwist(p, 0.1, 0.5);  // within limits: unchanged
  EXPECT_DOUBLE_EQ(ok.x(), 0.1);
  EXPECT_DOUBLE_EQ(ok.y(), 0.5);
  p.limit_wheel_rim_speed = false;
  const Eigen::Vector2d box = saturateTwist(p, 1.0, -5.0);
  EXPECT_DOUBLE_EQ(box.x(), 0.22);
  EXPECT_DOUBLE_EQ(box.y(), -2.84);
}

TEST(TurtlebotModel, UnicycleStepIsForwardEuler) {
  const Eigen::Vector3d s = unicycleStep({1.0, 2.0, M_PI / 2}, 0.2, 0.1, 0.5);
  EXPECT_NEAR(s.x(), 1.0, 1e-12);
  EXPECT_NEAR(s.y(), 2.1, 1e-12);
  EXPECT_NEAR(s.z(), M_PI / 2 + 0.05, 1e-12);
}

// Closed loop on the kinematic model: from the centre of cell (0,0) facing west (the worst
// heading) to cell (1,0); then north to (1,1).
TEST(TurtlebotPid, ReachesTheTerminalBoxAndStaysInC) {
  TurtlebotParams p;
  TurtlebotPidParams g;
  TurtlebotPid pid(p, g);
  Eigen::Vector3d s(0.5, 0.5, M_PI);
  const Cell path[] = {{0, 0}, {1, 0}, {1, 1}};
  for (int leg = 0; leg < 2; ++leg) {
    const RobotCommand cmd =
        RobotCommand::forMove(path[leg], path[leg + 1], cellCentre(path[leg + 1], 1.0), 1.0, leg);
    pid.setCommand(cmd);
    double t = 0.0, violation = 0.0;
    while (!pid.arrived() && t < 20.0) {
      const Eigen::Vector2d vw = pid.step(s);
      EXPECT_LE(std::abs(vw.x()) + std::abs(vw.y()) * p.wheel_separation / 2, 0.22 + 1e-12);
      for (int i = 0; i < 50; ++i) s = unicycleStep(s, vw.x(), vw.y(), 0.001);
      t += g.control_period;
      violation = std::max(violation, cmd.state_box.violation(s.head<2>()));
    }
    EXPECT_TRUE(pid.arrived());
    // 1 m at 0.22 m/s plus turning: well under 10 s.
    EXPECT_LT(t, 10.0) << "leg " << leg;
    EXPECT_TRUE(cmd.terminal_box.contains(s.head<2>()));
    EXPECT_LT((s.head<2>() - cellCentre(path[leg + 1], 1.0)).norm(), g.arrive_tolerance + 1e-9);
    EXPECT_EQ(violation, 0.0);
  }
}

TEST(TurtlebotPid, TargetIsClampedIntoTheTerminalBox) {
  TurtlebotParams p;
  TurtlebotPidParams g;
  TurtlebotPid pid(p, g);
  // Waypoint on the far edge of the next cell (the Segway-style forecast midpoint).
  pid.setCommand(RobotCommand::forMove({0, 0}, {1, 0}, {2.0, 0.5}, 1.0, 1));
  EXPECT_NEAR(pid.target().x(), 2.0 - g.target_margin, 1e-12);
  EXPECT_NEAR(pid.target().y(), 0.5, 1e-12);
}

}  // namespace
}  // namespace dtpp
