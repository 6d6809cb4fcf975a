// PhysicsBridge: the scenario's grid becomes the ODE world (obstacles exactly at '#' and blocked
// uncertain cells), robots of the scenario's kinds reach the cell they are commanded to within
// the controllers' deadlines and stay in C, and contacts come out with the right kind and ids.

#include "dtpp/ros/physics_bridge.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <vector>

#include "dtpp/core/error.hpp"

namespace dtpp {
namespace {

// Rows top first: y = 2 "..#..", y = 1 ".u.U.", y = 0 ".....".
const char* kWorld = R"(
name: bridge
cell_size: 1.0
grid:
  - "..#.."
  - ".u.U."
  - "....."
agents:
  - {id: 1, start: [0, 0]}
  - {id: 2, start: [4, 0], kind: turtlebot}
)";

PhysicsBridgeOptions options() {
  PhysicsBridgeOptions o;
  o.segway_config = DTPP_SOURCE_DIR "/launch_scripts/config/segway.yaml";
  o.turtlebot_config = DTPP_SOURCE_DIR "/launch_scripts/config/turtlebot.yaml";
  return o;
}

// Steps until every robot in `ids` has been in its terminal box once (or `limit` s passed);
// returns each robot's first arrival time.
std::map<AgentId, double> runUntilArrived(PhysicsBridge& b, const std::vector<AgentId>& ids,
                                          double limit) {
  std::map<AgentId, double> first;
  while (b.time() < limit && first.size() < ids.size()) {
    b.step();
    for (AgentId id : ids)
      if (!first.count(id) && b.pose(id).in_terminal_box) first[id] = b.time();
  }
  return first;
}

TEST(PhysicsBridge, ObstaclesFollowTheScenarioGrid) {
  const Scenario sc = parseScenario(kWorld, "bridge");
  PhysicsBridge b(sc, options());
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 5; ++x) {
      const bool expected = (x == 2 && y == 2) || (x == 3 && y == 1);  // '#' and 'U'
      EXPECT_EQ(b.obstaclePresent({x, y}), expected) << "cell " << x << ", " << y;
    }
  EXPECT_FALSE(b.uncertainBlocked({1, 1}));
  EXPECT_TRUE(b.uncertainBlocked({3, 1}));
  b.setUncertainBlocked({1, 1}, true);
  b.setUncertainBlocked({3, 1}, false);
  EXPECT_TRUE(b.obstaclePresent({1, 1}));
  EXPECT_FALSE(b.obstaclePresent({3, 1}));
  EXPECT_TRUE(b.obstaclePresent({2, 2}));
  EXPECT_THROW(b.setUncertainBlocked({0, 0}, true), std::invalid_argument);
}

TEST(PhysicsBridge, RobotsOfBothKindsReachTheCommandedCell) {
  const Scenario sc = parseScenario(kWorld, "bridge");
  PhysicsBridge b(sc, options());
  // Segway east along the bottom row; turtlebot north (a quarter turn first).
  b.commandMove(1, {0, 0}, {1, 0}, 1);
  b.commandMove(2, {4, 0}, {4, 1}, 1);
  const auto first = runUntilArrived(b, {1, 2}, 8.0);
  ASSERT_EQ(first.size(), 2u) << "a robot did not reach its terminal box within 8 s";
  // Deadlines: the MPC's terminal horizon (N dt = 2 s) and 1 m at the turtlebot's 0.22 m/s
  // after a quarter turn, with margin.
  EXPECT_LE(first.at(1), 2.05);
  EXPECT_LE(first.at(2), 7.0);
  for (AgentId id : {1, 2}) {
    const PhysicsRobotStats s = b.stats(id);
    EXPECT_LE(s.max_state_box_violation, 1e-9) << "robot " << id;
    EXPECT_FALSE(s.fallen);
    EXPECT_EQ(s.mpc_fallbacks, 0);
  }
  EXPECT_GT(b.stats(1).mpc_steps, 0);
  EXPECT_EQ(b.stats(2).mpc_steps, 0);  // the turtlebot has no MPC
  // base_link of a Segway is the axle midpoint: z = wheel radius (segway.yaml: r = 0.195 m).
  EXPECT_NEAR(b.pose(1).position.z(), 0.195, 0.01);
  EXPECT_EQ(b.contactOnsetCount(PhysicsContactKind::kRobotRobot), 0);
  EXPECT_EQ(b.contactOnsetCount(PhysicsContactKind::kRobotObstacle), 0);
}

TEST(PhysicsBridge, BorderWallContactIsReported) {
  const Scenario sc = parseScenario(kWorld, "bridge");
  PhysicsBridge b(sc, options());
  b.commandMove(2, {4, 0}, {5, 0}, 1);  // the cell behind the east border wall
  std::optional<PhysicsContact> hit;
  while (b.time() < 6.0 && !hit) {
    b.step();
    for (const PhysicsContact& c : b.takeContactOnsets())
      if (c.kind == PhysicsContactKind::kRobotObstacle) hit = c;
  }
  ASSERT_TRUE(hit) << "the turtlebot never touched the wall";
  EXPECT_EQ(hit->robot_a, 2);
  EXPECT_EQ(hit->robot_b, -1);
  EXPECT_EQ(hit->obstacle_cell.x, -1);  // border walls have no cell
  EXPECT_FALSE(hit->uncertain_cell);
  EXPECT_NEAR(hit->position.x(), 5.0, 0.05);
  EXPECT_STREQ(physicsContactKindName(hit->kind), "robot_obstacle");
}

TEST(PhysicsBridge, RobotRobotContactIsReported) {
  const Scenario sc = parseScenario(R"(
name: head_on
cell_size: 0.5
grid: ["....."]
agents:
  - {id: 4, start: [0, 0], kind: turtlebot}
  - {id: 9, start: [2, 0], kind: turtlebot}
)",
                                    "head_on");
  PhysicsBridgeOptions o = options();
  o.cell_size = 0.5;
  PhysicsBridge b(sc, o);
  b.commandMove(4, {0, 0}, {1, 0}, 1);  // both into the same cell
  b.commandMove(9, {2, 0}, {1, 0}, 1);
  std::optional<PhysicsContact> hit;
  while (b.time() < 6.0 && !hit) {
    b.step();
    for (const PhysicsContact& c : b.takeContactOnsets())
      if (c.kind == PhysicsContactKind::kRobotRobot) hit = c;
  }
  ASSERT_TRUE(hit) << "the turtlebots never touched";
  EXPECT_EQ(hit->robot_a, 4);
  EXPECT_EQ(hit->robot_b, 9);
  EXPECT_NEAR(hit->position.x(), 0.75, 0.1);  // they meet around the shared cell's centre
  EXPECT_EQ(b.contactOnsetCount(PhysicsContactKind::kRobotRobot), 1);
}

TEST(PhysicsBridge, BadInputIsReported) {
  const Scenario sc = parseScenario(kWorld, "bridge");
  PhysicsBridgeOptions o = options();
  const std::string path = testing::TempDir() + "/bad_segway.yaml";
  std::ofstream(path) << "mpc:\n  horizon: many\n";
  o.segway_config = path;
  try {
    PhysicsBridge b(sc, o);
    FAIL() << "a bad configuration file was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.field(), "mpc.horizon");
    EXPECT_EQ(e.value(), "many");
  }
  std::remove(path.c_str());
  o = options();
  o.dt = 0.003;  // does not divide the 0.05 s control periods
  EXPECT_THROW(PhysicsBridge(sc, o), std::invalid_argument);
  EXPECT_THROW(PhysicsBridge(sc, options()).pose(7), std::out_of_range);
}

}  // namespace
}  // namespace dtpp
