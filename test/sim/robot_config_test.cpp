// The config loaders: the shipped files load and equal the documented defaults; bad fields fail
// loudly with the file, the field and the value in the message.
#include "dtpp/sim/robot_config.hpp"

#include <gtest/gtest.h>

#include "dtpp/core/error.hpp"

namespace dtpp {
namespace {

const std::string kDir = std::string(DTPP_SOURCE_DIR) + "/launch_scripts/config/";

TEST(RobotConfig, ShippedSegwayFileMatchesDefaults) {
  const SegwayConfig c = loadSegwayConfig(kDir + "segway.yaml");
  const SegwayParams d;
  EXPECT_DOUBLE_EQ(c.model.m_b, d.m_b);
  EXPECT_DOUBLE_EQ(c.model.a2, d.a2);
  EXPECT_DOUBLE_EQ(c.model.K, d.K);
  EXPECT_DOUBLE_EQ(c.model.friction_viscous, d.friction_viscous);
  EXPECT_EQ(c.mpc.horizon, 40);
  EXPECT_DOUBLE_EQ(c.mpc.dt, 0.05);
  EXPECT_DOUBLE_EQ(c.mpc.input_limit, 15.0);
  EXPECT_DOUBLE_EQ(c.mpc.Qf[6], 200.0);
  EXPECT_DOUBLE_EQ(c.body.motor_input_limit, 20.0);
  EXPECT_DOUBLE_EQ(c.mpc.balance.Q[3], 100.0);
  EXPECT_EQ(c.mpc.backend, MpcQpBackend::kSlsqp);
  EXPECT_EQ(c.mpc.slsqp.max_evaluations, SlsqpSettings().max_evaluations);
  EXPECT_DOUBLE_EQ(c.mpc.slsqp.tolerance, SlsqpSettings().tolerance);
}

TEST(RobotConfig, QpSolverChoosesTheBackEnd) {
  EXPECT_EQ(parseSegwayConfig("mpc:\n  qp_solver: ipopt\n", "x.yaml").mpc.backend,
            MpcQpBackend::kIpopt);
  EXPECT_EQ(parseSegwayConfig("mpc:\n  qp_solver: slsqp\n", "x.yaml").mpc.backend,
            MpcQpBackend::kSlsqp);
}

TEST(RobotConfig, ShippedTurtlebotFileMatchesDefaults) {
  const TurtlebotConfig c = loadTurtlebotConfig(kDir + "turtlebot.yaml");
  EXPECT_DOUBLE_EQ(c.platform.wheel_radius, 0.033);
  EXPECT_DOUBLE_EQ(c.platform.wheel_separation, 0.160);
  EXPECT_DOUBLE_EQ(c.platform.max_linear_speed, 0.22);
  EXPECT_DOUBLE_EQ(c.platform.max_angular_speed, 2.84);
  EXPECT_DOUBLE_EQ(c.pid.control_period, 0.05);
}

TEST(RobotConfig, MissingFieldsKeepDefaults) {
  const SegwayConfig c = parseSegwayConfig("mpc:\n  horizon: 20\n", "inline.yaml");
  EXPECT_EQ(c.mpc.horizon, 20);
  EXPECT_DOUBLE_EQ(c.model.r, 0.195);
}

void expectError(const std::string& yaml, const std::string& field, bool segway = true) {
  try {
    if (segway) {
      parseSegwayConfig(yaml, "bad.yaml");
    } else {
      parseTurtlebotConfig(yaml, "bad.yaml");
    }
    FAIL() << "no error for " << yaml;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "bad.yaml");
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos);
  }
}

TEST(RobotConfig, BadFieldsFailLoudly) {
  expectError("model:\n  m_b: -3\n", "model.m_b");
  expectError("model:\n  mb: 3\n", "model.mb");  // typo: unknown field
  expectError("mpc:\n  horizon: forty\n", "mpc.horizon");
  expectError("mpc:\n  horizon: 1\n", "mpc.horizon");
  expectError("mpc:\n  Q: [1, 2, 3]\n", "mpc.Q");
  expectError("mpc:\n  R: [0.1, 0.0]\n", "mpc.R[1]");
  expectError("mpc:\n  qp:\n    warm_start: maybe\n", "mpc.qp.warm_start");
  expectError("mpc:\n  horizon: 5\n  min_terminal_horizon: 6\n", "mpc.min_terminal_horizon");
  expectError("body:\n  hull_bottom: 0.3\n", "body.hull_bottom");
  expectError("mpc:\n  qp_solver: osqp\n", "mpc.qp_solver");
  expectError("mpc:\n  slsqp:\n    max_evaluations: 1\n", "mpc.slsqp.max_evaluations");
  expectError("mpc:\n  box_penalty_l2: 0\n", "mpc.box_penalty_l2");
  expectError("extra: 1\n", "extra");
  expectError("model: 3\n", "model");
  expectError("platform:\n  wheel_radius: 0\n", "platform.wheel_radius", false);
  expectError("pid:\n  heading_gate: 4\n", "pid.heading_gate", false);
  expectError("platform:\n  mass: 0.05\n", "platform.mass", false);
}

TEST(RobotConfig, MissingFileAndBrokenYamlAreInputErrors) {
  EXPECT_THROW(loadSegwayConfig("/nonexistent/segway.yaml"), InputError);
  EXPECT_THROW(parseTurtlebotConfig("pid: [1, 2", "broken.yaml"), InputError);
}

}  // namespace
}  // namespace dtpp
