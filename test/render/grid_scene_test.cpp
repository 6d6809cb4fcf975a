#include "dtpp/render/grid_scene.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "dtpp/core/error.hpp"
#include "dtpp/core/scenario.hpp"
#include "dtpp/render/robot_markers.hpp"
#include "dtpp/render/trace_scene.hpp"
#include "render_test_util.hpp"

namespace dtpp {
namespace {

std::vector<const SceneMarker*> inNamespace(const Scene& s, const std::string& ns) {
  std::vector<const SceneMarker*> out;
  for (const SceneMarker& m : s.markers)
    if (m.ns == ns) out.push_back(&m);
  return out;
}

TEST(GridScene, ObstaclesAndUncertainCellsFollowTheWorldAndBelief) {
  const Scene s = buildGridScene(test::smallState(0.25, 0.75));
  const auto obstacles = inNamespace(s, "obstacles");
  ASSERT_EQ(obstacles.size(), 1u);
  ASSERT_EQ(obstacles[0]->points.size(), 1u);
  EXPECT_NEAR(obstacles[0]->points[0].x(), 1.5, 1e-12);
  EXPECT_NEAR(obstacles[0]->points[0].y(), 1.5, 1e-12);
  EXPECT_EQ(obstacles[0]->color, SceneColors::obstacle());
  const auto blocks = inNamespace(s, "uncertain");
  ASSERT_EQ(blocks.size(), 2u);
  // Uncertain cell 0 is [3, 1] (lower row first), cell 1 is [3, 2].
  EXPECT_NEAR(blocks[0]->position.y(), 1.5, 1e-12);
  EXPECT_FLOAT_EQ(blocks[0]->color.a, 0.25f);
  EXPECT_NEAR(blocks[1]->position.y(), 2.5, 1e-12);
  EXPECT_FLOAT_EQ(blocks[1]->color.a, 0.75f);
  EXPECT_EQ(inNamespace(s, "uncertain_outline").size(), 2u);
  // 15 cells, one obstacle: 14 floor tiles.
  EXPECT_EQ(inNamespace(s, "cells").front()->points.size(), 14u);
  EXPECT_EQ(s.grid.cell_count_x, 5 + 4);
  EXPECT_EQ(s.title, "t = 0");
}

TEST(GridScene, ZeroBeliefLeavesOnlyTheOutline) {
  const Scene s = buildGridScene(test::smallState(0.0, 1.0));
  ASSERT_EQ(inNamespace(s, "uncertain").size(), 1u);
  EXPECT_EQ(inNamespace(s, "uncertain_outline").size(), 2u);
}

TEST(GridScene, RejectsBeliefsThatDoNotFitTheWorld) {
  GridSceneState st = test::smallState();
  st.belief = {0.5};
  EXPECT_THROW(buildGridScene(st), InputError);
  st.belief = {0.5, 1.5};
  try {
    buildGridScene(st);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "belief");
  }
}

TEST(GridScene, RobotsGoalsCommitmentsAndNextCells) {
  GridSceneState st = test::smallState();
  st.robots.push_back({4, RobotKind::kSegway, {0.5, 0.5}, 0.0, 9, Cell{1, 0}, 1});
  st.robots.push_back({2, RobotKind::kTurtlebot, {4.5, 2.5}, 0.0, std::nullopt, std::nullopt, 0});
  st.tasks.push_back({9, {{4, 0}, {4, 1}}, 5, {}});
  const Scene s = buildGridScene(st);
  EXPECT_EQ(inNamespace(s, "goals").size(), 2u);
  const auto time_left = inNamespace(s, "goal_time_left");
  ASSERT_EQ(time_left.size(), 1u);
  EXPECT_EQ(time_left[0]->text, "5");
  const auto lines = inNamespace(s, "commitments");
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0]->id, 4);
  // The line ends at the goal cell nearest to the robot, [4, 0].
  EXPECT_NEAR(lines[0]->points.back().x(), 4.5, 1e-12);
  EXPECT_NEAR(lines[0]->points.back().y(), 0.5, 1e-12);
  const auto next = inNamespace(s, "next_cells");
  ASSERT_EQ(next.size(), 1u);
  EXPECT_NEAR(next[0]->points[0].x(), 1.09, 1e-9);
  EXPECT_FALSE(inNamespace(s, "robot_4").empty());
  EXPECT_FALSE(inNamespace(s, "robot_2").empty());
  const auto ids = inNamespace(s, "robot_ids");
  ASSERT_EQ(ids.size(), 2u);
  EXPECT_EQ(ids[0]->text, "R4");
  // Colours come from color_index: robot 2 has the first palette colour although listed second.
  EXPECT_EQ(inNamespace(s, "robot_footprints")[1]->color.withAlpha(1.0f), robotColor(0));
  EXPECT_EQ(inNamespace(s, "robot_footprints")[0]->color.withAlpha(1.0f), robotColor(1));
  // Legend: robots listed with their commitment.
  bool found = false;
  for (const LegendEntry& e : s.legend) found |= e.label == "R4 segway \u2192 task 9";
  EXPECT_TRUE(found);

  SceneStyle bare;
  bare.legend = bare.commitments = bare.next_cells = bare.robot_labels = bare.goal_labels = false;
  const Scene b = buildGridScene(st, bare);
  EXPECT_TRUE(b.legend.empty());
  EXPECT_TRUE(inNamespace(b, "commitments").empty());
  EXPECT_TRUE(inNamespace(b, "next_cells").empty());
  EXPECT_TRUE(inNamespace(b, "robot_ids").empty());
}

TEST(RobotMarkers, SegwayIsTallOnTwoWheelsAndTurtlebotIsALowDisc) {
  std::vector<SceneMarker> seg, tb;
  const double seg_top = appendSegwayMarkers(seg, "s", 0, {0, 0}, 0.0, robotColor(0));
  const double tb_top = appendTurtlebotMarkers(tb, "t", 0, {0, 0}, 0.0, robotColor(0));
  EXPECT_GT(seg_top, 1.0);
  EXPECT_LT(tb_top, 0.5);
  // Two wheels of radius 0.195 m on a 0.5 m track, axles along y for heading +x.
  int wheels = 0;
  for (const SceneMarker& m : seg)
    if (m.type == MarkerType::kCylinder && std::abs(m.scale.x() - 0.39) < 1e-9) {
      ++wheels;
      EXPECT_NEAR(std::abs(m.position.y()), 0.25, 1e-9);
      EXPECT_NEAR(m.position.z(), 0.195, 1e-9);
      EXPECT_NEAR(std::abs((m.orientation * Eigen::Vector3d::UnitZ()).y()), 1.0, 1e-9);
    }
  EXPECT_EQ(wheels, 2);
  double widest = 0;
  for (const SceneMarker& m : tb)
    if (m.type == MarkerType::kCylinder) widest = std::max(widest, m.scale.x());
  EXPECT_NEAR(widest, 0.354, 1e-9);
  // Heading turns the whole shape: with yaw 90 degrees the wheels sit at x = +-0.25.
  std::vector<SceneMarker> turned;
  appendSegwayMarkers(turned, "s", 0, {1, 1}, 1.5707963267948966, robotColor(0));
  EXPECT_NEAR(std::abs(turned[0].position.x() - 1.0), 0.25, 1e-9);
  EXPECT_NEAR(turned[0].position.y(), 1.0, 1e-9);
}

TEST(TraceScene, RobotsSitOnTheirTraceCellsAndFaceTheirNextMove) {
  const Scenario sc = loadScenario(test::renderDataPath("two_robots.yaml"));
  const Trace tr = loadTrace(test::renderDataPath("two_robots.jsonl"));
  const GridSceneState st = sceneStateFromTrace(sc, tr, 2);
  EXPECT_EQ(st.t, 2);
  ASSERT_EQ(st.robots.size(), 2u);
  const RobotView& r1 = st.robots[0];
  EXPECT_EQ(r1.kind, RobotKind::kSegway);
  EXPECT_NEAR(r1.position.x(), 2.5, 1e-12);
  EXPECT_NEAR(r1.position.y(), 4.5, 1e-12);
  // The next record moves robot 1 south: it faces -y and plans cell [2, 3].
  EXPECT_NEAR(r1.yaw, -1.5707963267948966, 1e-12);
  ASSERT_TRUE(r1.next_cell);
  EXPECT_EQ(*r1.next_cell, (Cell{2, 3}));
  EXPECT_EQ(r1.commitment, 7);
  EXPECT_EQ(r1.color_index, 0);
  EXPECT_EQ(st.robots[1].color_index, 1);
  const RobotView& r2 = st.robots[1];
  EXPECT_EQ(r2.kind, RobotKind::kTurtlebot);
  EXPECT_FALSE(r2.commitment);
  EXPECT_FALSE(r2.next_cell);       // idle next
  EXPECT_NEAR(r2.yaw, 0.0, 1e-12);  // faces its last move, east
  EXPECT_EQ(st.belief, tr.records[2].belief);
  ASSERT_EQ(st.tasks.size(), 1u);
  EXPECT_EQ(st.tasks[0].time_left, 6);
  // The last record has no next move.
  EXPECT_FALSE(sceneStateFromTrace(sc, tr, 4).robots[0].next_cell);
}

TEST(TraceScene, RecordedNextActionIsThePlan) {
  // dtpp_run records the planned action; it wins over the next record (where the move may have
  // failed or not be there at all).
  const Scenario sc = loadScenario(test::renderDataPath("two_robots.yaml"));
  const Trace tr = parseTrace(
      R"({"t": 0, "robots": [{"id": 1, "cell": [0, 4], "next_action": "S"}], "belief": [0.5, 0.5]})"
      "\n"
      R"({"t": 1, "robots": [{"id": 1, "cell": [0, 4], "action": "S"}], "belief": [0.5, 0.5]})",
      "t.jsonl");
  const GridSceneState st = sceneStateFromTrace(sc, tr, 0);
  ASSERT_TRUE(st.robots[0].next_cell);
  EXPECT_EQ(*st.robots[0].next_cell, (Cell{0, 3}));
  EXPECT_NEAR(st.robots[0].yaw, -1.5707963267948966, 1e-12);
  const Trace bad = parseTrace(
      R"({"t": 0, "robots": [{"id": 1, "cell": [0, 4], "next_action": "X"}], "belief": [0.5, 0.5]})",
      "t.jsonl");
  try {
    sceneStateFromTrace(sc, bad, 0);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "robots[0].next_action");
  }
}

TEST(TraceScene, MismatchesWithTheScenarioNameTheTraceLine) {
  const Scenario sc = loadScenario(test::renderDataPath("two_robots.yaml"));
  auto expectError = [&](const std::string& line, const std::string& field,
                         const std::string& value) {
    const Trace tr = parseTrace(line, "bad.jsonl");
    try {
      sceneStateFromTrace(sc, tr, 0);
      ADD_FAILURE() << "no error for " << line;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "bad.jsonl:1");
      EXPECT_EQ(e.field(), field);
      EXPECT_EQ(e.value(), value);
    }
  };
  expectError(R"({"t": 0, "robots": [{"id": 5, "cell": [0, 0]}], "belief": [0.5, 0.5]})",
              "robots[0].id", "5");
  expectError(R"({"t": 0, "robots": [{"id": 1, "cell": [7, 0]}], "belief": [0.5, 0.5]})",
              "robots[0].cell", "[7, 0]");
  expectError(R"({"t": 0, "robots": [], "belief": [0.5]})", "belief", "1 values");
  expectError(
      R"({"t": 0, "robots": [{"id": 1, "cell": [0, 0], "action": "UP"}], "belief": [0, 0]})",
      "robots[0].action", "UP");
  expectError(
      R"({"t": 0, "robots": [], "tasks": [{"id": 1, "goal": [[0, 9]], "time_left": 2}], "belief": [0, 0]})",
      "tasks[0].goal[0]", "[0, 9]");
}

TEST(TraceScene, InitialStateComesFromTheScenario) {
  const Scenario sc = loadScenario(test::renderDataPath("two_robots.yaml"));
  const GridSceneState st = initialSceneState(sc);
  ASSERT_EQ(st.robots.size(), 2u);
  EXPECT_NEAR(st.robots[0].position.y(), 4.5, 1e-12);
  ASSERT_EQ(st.belief.size(), 2u);
  EXPECT_DOUBLE_EQ(st.belief[0], 0.8);  // [3, 1]
  EXPECT_DOUBLE_EQ(st.belief[1], 0.3);  // [3, 3]
  ASSERT_EQ(st.tasks.size(), 1u);
  EXPECT_EQ(st.tasks[0].time_left, 8);
}

}  // namespace
}  // namespace dtpp
