// A map_server scenario (scenarios/office_map_server.yaml: origin (-5, -3) m, 0.5 m planning
// cells) must put every robot, obstacle and marker where the map says: cell [x, y] centred at
// origin + ((x + 0.5), (y + 0.5)) 0.5 m, computed here from the map YAML's numbers, not from
// dtpp's own frame code. The physics simulator, the ROS conversions (commands, OccupancyGrid,
// odometry poses), the rviz markers and the renderer's scene are checked against it.
#include <gtest/gtest.h>

#include <string>

#include "dtpp/core/grid_map.hpp"
#include "dtpp/core/scenario.hpp"
#include "dtpp/render/grid_scene.hpp"
#include "dtpp/render/trace_scene.hpp"
#include "dtpp/ros/conversions.hpp"
#include "dtpp/ros/physics_bridge.hpp"
#include "dtpp/ros/scene_markers.hpp"

namespace dtpp {
namespace {

constexpr double kOriginX = -5.0, kOriginY = -3.0, kCell = 0.5;  // maps/office-map-server.yaml

Scenario office() {
  return loadScenario(std::string(DTPP_SOURCE_DIR) + "/scenarios/office_map_server.yaml");
}
Eigen::Vector2d expectedCentre(const Cell& c) {
  return {kOriginX + (c.x + 0.5) * kCell, kOriginY + (c.y + 0.5) * kCell};
}
const SceneMarker* find(const std::vector<SceneMarker>& ms, const std::string& ns, int id) {
  for (const SceneMarker& m : ms)
    if (m.ns == ns && m.id == id) return &m;
  return nullptr;
}

TEST(MapFrame, ScenarioFrameFollowsTheMap) {
  const Scenario sc = office();
  EXPECT_DOUBLE_EQ(sc.frame.origin_x, kOriginX);
  EXPECT_DOUBLE_EQ(sc.frame.origin_y, kOriginY);
  EXPECT_DOUBLE_EQ(sc.frame.resolution, kCell);
}

TEST(MapFrame, PhysicsSimulatorPlacesRobotsWhereTheMapSays) {
  const Scenario sc = office();
  PhysicsBridgeOptions o;
  o.cell_size = sc.cell_size;
  PhysicsBridge bridge(sc, o);
  for (const AgentSpec& a : sc.agents) {
    const Eigen::Vector2d p = bridge.pose(a.id).position.head<2>();
    EXPECT_NEAR((p - expectedCentre(a.start)).norm(), 0.0, 1e-9) << "robot " << a.id;
  }
}

TEST(MapFrame, RosConversionsUseTheMapOrigin) {
  const Scenario sc = office();
  const AgentSpec& a = sc.agents.front();
  const Cell to{a.start.x + 1, a.start.y};
  const dtpp::RobotCommand cmd =
      ros_conv::makeCommand(a.id, 0, a.start, grid_action::kEast, to, sc.frame);
  EXPECT_NEAR(cmd.waypoint.x, expectedCentre(to).x(), 1e-12);
  EXPECT_NEAR(cmd.waypoint.y, expectedCentre(to).y(), 1e-12);
  EXPECT_NEAR(cmd.state_box.x_min, kOriginX + a.start.x * kCell, 1e-12);
  EXPECT_NEAR(cmd.state_box.x_max, kOriginX + (to.x + 1) * kCell, 1e-12);
  EXPECT_NEAR(cmd.terminal_box.y_min, kOriginY + to.y * kCell, 1e-12);
  const nav_msgs::OccupancyGrid g = ros_conv::occupancyGrid(sc.world, sc.frame);
  EXPECT_DOUBLE_EQ(g.info.origin.position.x, kOriginX);
  EXPECT_DOUBLE_EQ(g.info.origin.position.y, kOriginY);
  EXPECT_FLOAT_EQ(g.info.resolution, static_cast<float>(kCell));
  // The planner reads cells back from odometry in the same frame.
  const geometry_msgs::Point p = ros_conv::cellCentre(a.start, sc.frame);
  EXPECT_TRUE(sc.frame.cellAt(p.x, p.y) == a.start);
}

TEST(MapFrame, RendererAndMarkersDrawRobotsAndObstaclesWhereTheMapSays) {
  const Scenario sc = office();
  const Scene scene = buildGridScene(initialSceneState(sc), SceneStyle{});
  std::vector<LiveRobot> live;
  for (const AgentSpec& a : sc.agents) live.push_back({a.id, a.start, {}, {}, {}, {}});
  const GridSceneState st = liveSceneState(sc, {}, live, {}, 0);
  const std::vector<SceneMarker> markers = sceneLayerMarkers(
      st, {SceneLayer::kWorld, SceneLayer::kRobots, SceneLayer::kTasks}, SceneStyle{}, {});
  for (const AgentSpec& a : sc.agents) {
    for (const auto* ms : {&scene.markers, &markers}) {
      const SceneMarker* foot = find(*ms, "robot_footprints", a.id);
      ASSERT_NE(foot, nullptr) << "robot " << a.id;
      EXPECT_NEAR((foot->position.head<2>() - expectedCentre(a.start)).norm(), 0.0, 1e-9);
    }
  }
  // Obstacles: the cube list's cubes sit on the map's blocked cells.
  const SceneMarker* obstacles = nullptr;
  for (const SceneMarker& m : scene.markers)
    if (m.ns == "obstacles") obstacles = &m;
  ASSERT_NE(obstacles, nullptr);
  ASSERT_FALSE(obstacles->points.empty());
  int checked = 0;
  for (const Eigen::Vector3d& q : obstacles->points) {
    const Eigen::Vector3d p = obstacles->position + q;
    const Cell c = sc.frame.cellAt(p.x(), p.y());
    ASSERT_TRUE(sc.world.inside(c));
    EXPECT_EQ(sc.world.kind(c), CellKind::kObstacle) << c.x << "," << c.y;
    EXPECT_NEAR((p.head<2>() - expectedCentre(c)).norm(), 0.0, 1e-9);
    ++checked;
  }
  EXPECT_GT(checked, 10);
}

}  // namespace
}  // namespace dtpp
