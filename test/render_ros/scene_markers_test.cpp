// Scene markers for rviz and their way back into a renderer Scene (no ROS master needed).

#include "dtpp/ros/scene_markers.hpp"

#include <gtest/gtest.h>

#include "dtpp/core/error.hpp"
#include "dtpp/render/trace_scene.hpp"
#include "dtpp/ros/marker_scene.hpp"

namespace dtpp {
namespace {

const std::string kData = std::string(DTPP_SOURCE_DIR) + "/test/data/render/";

const std::set<SceneLayer> kAll = {SceneLayer::kWorld, SceneLayer::kTasks, SceneLayer::kRobots};

GridSceneState traceState(size_t index) {
  const Scenario sc = loadScenario(kData + "two_robots.yaml");
  return sceneStateFromTrace(sc, loadTrace(kData + "two_robots.jsonl"), index);
}

bool sameMarker(const SceneMarker& a, const SceneMarker& b) {
  return a.ns == b.ns && a.id == b.id && a.type == b.type && a.position == b.position &&
         a.orientation.coeffs() == b.orientation.coeffs() && a.scale == b.scale &&
         a.color == b.color && a.points == b.points && a.colors == b.colors;
}

TEST(SceneMarkers, LayersPartitionTheOfflineScene) {
  const GridSceneState st = traceState(1);
  const Scene offline = buildGridScene(st);
  std::vector<SceneMarker> all;
  for (SceneLayer layer : kAll) {
    const std::vector<SceneMarker> part = sceneLayerMarkers(st, {layer});
    for (const SceneMarker& m : part) {
      if (m.ns != kSceneInfoNs) {
        EXPECT_EQ(layerOfNamespace(m.ns), layer) << m.ns;
      }
      all.push_back(m);
    }
  }
  // Every offline marker exactly once, plus the two scene_info texts (title, scenario name) and
  // one legend label per robot.
  ASSERT_EQ(all.size(), offline.markers.size() + 2 + st.robots.size());
  for (const SceneMarker& m : offline.markers) {
    int found = 0;
    for (const SceneMarker& a : all) found += sameMarker(a, m);
    EXPECT_EQ(found, 1) << m.ns << "/" << m.id;
  }
  int info = 0;
  for (const SceneMarker& a : all)
    if (a.ns == kSceneInfoNs) {
      EXPECT_EQ(a.text, a.id == 0 ? offline.title : offline.subtitle);
      ++info;
    }
  EXPECT_EQ(info, 2);
  EXPECT_EQ(layerOfNamespace("robot_12"), SceneLayer::kRobots);
  EXPECT_EQ(layerOfNamespace("goal_time_left"), SceneLayer::kTasks);
  EXPECT_EQ(layerOfNamespace("uncertain"), SceneLayer::kWorld);
}

TEST(SceneMarkers, MessageRoundTripIsExact) {
  const GridSceneState st = traceState(2);
  const ros::Time stamp(12.5);
  for (const SceneMarker& m : sceneLayerMarkers(st, kAll)) {
    const visualization_msgs::Marker msg = toMarkerMsg(m, stamp);
    EXPECT_EQ(msg.header.frame_id, "map");
    EXPECT_EQ(msg.header.stamp, stamp);
    EXPECT_EQ(msg.action, visualization_msgs::Marker::ADD);
    EXPECT_EQ(msg.type, static_cast<int>(m.type));
    const std::optional<SceneMarker> back = fromMarkerMsg(msg);
    ASSERT_TRUE(back);
    EXPECT_TRUE(sameMarker(*back, m)) << m.ns << "/" << m.id;
    EXPECT_EQ(back->text, m.text);
  }
  visualization_msgs::Marker bad;
  bad.type = 12;
  EXPECT_FALSE(fromMarkerMsg(bad));
  bad.type = -1;
  EXPECT_FALSE(fromMarkerMsg(bad));
}

TEST(SceneMarkers, LegendLabelsAreTextMarkers) {
  const GridSceneState st = traceState(2);  // robot 1 committed to task 7, robot 2 idle
  std::map<int, std::string> labels;
  for (const SceneMarker& m : sceneLayerMarkers(st, {SceneLayer::kRobots})) {
    // rviz warns "Non-empty text is ignored" for text on any other marker type.
    if (!m.text.empty()) {
      EXPECT_EQ(m.type, MarkerType::kTextViewFacing) << m.ns << "/" << m.id;
    }
    if (m.ns == kLegendNs) labels[m.id] = m.text;
  }
  EXPECT_EQ(labels[1], "R1 segway \u2192 task 7");
  EXPECT_EQ(labels[2], "R2 turtlebot \u00b7 idle");
}

TEST(SceneMarkers, TruthCrossesOnlyOnTrulyBlockedCells) {
  const Scenario sc = loadScenario(kData + "two_robots.yaml");
  EXPECT_TRUE(truthLayerMarkers(sc, {false, false}).empty());
  const std::vector<SceneMarker> t = truthLayerMarkers(sc, {false, true});
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].ns, kTruthNs);
  ASSERT_EQ(t[0].points.size(), 4u);  // one cross: two segments
  Eigen::Vector3d mid = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : t[0].points) mid += p / 4.0;
  const Cell c = sc.world.uncertainCell(1);
  EXPECT_NEAR(mid.x(), (c.x + 0.5) * sc.cell_size, 1e-12);
  EXPECT_NEAR(mid.y(), (c.y + 0.5) * sc.cell_size, 1e-12);
  EXPECT_THROW(truthLayerMarkers(sc, {true}), InputError);
  EXPECT_THROW(sceneLayerMarkers(initialSceneState(sc), kAll, {}, {true, true, true}), InputError);
}

TEST(SceneMarkers, LiveStateFromCellsAndPoses) {
  const Scenario sc = loadScenario(kData + "two_robots.yaml");
  LiveRobot a;
  a.id = 2;
  a.cell = Cell{1, 0};
  a.next_cell = Cell{1, 1};
  a.commitment = 7;
  LiveRobot b;
  b.id = 1;
  b.position = Eigen::Vector2d(0.3, 4.2);
  b.cell = Cell{0, 0};  // the metric position wins
  b.yaw = 0.25;
  const GridSceneState st = liveSceneState(sc, {}, {a, b}, {{7, {Cell{6, 2}}, 5, {}}}, 3);
  ASSERT_EQ(st.robots.size(), 2u);
  EXPECT_EQ(st.robots[0].kind, RobotKind::kTurtlebot);
  EXPECT_EQ(st.robots[0].color_index, 1);  // rank in the scenario, not in the call
  EXPECT_EQ(st.robots[0].position, Eigen::Vector2d(1.5, 0.5));
  EXPECT_NEAR(st.robots[0].yaw, 1.5707963267948966, 1e-12);  // faces its next cell (north)
  EXPECT_EQ(st.robots[1].position, Eigen::Vector2d(0.3, 4.2));
  EXPECT_EQ(st.robots[1].yaw, 0.25);
  EXPECT_EQ(st.belief, (std::vector<double>{0.8, 0.3}));  // the priors
  EXPECT_EQ(st.t, 3);

  LiveRobot unknown;
  unknown.id = 9;
  unknown.cell = Cell{0, 0};
  EXPECT_THROW(liveSceneState(sc, {}, {unknown}, {}, 0), InputError);
  LiveRobot nowhere;
  nowhere.id = 1;
  EXPECT_THROW(liveSceneState(sc, {}, {nowhere}, {}, 0), InputError);
  LiveRobot outside;
  outside.id = 1;
  outside.cell = Cell{7, 0};
  EXPECT_THROW(liveSceneState(sc, {}, {outside}, {}, 0), InputError);
  EXPECT_THROW(liveSceneState(sc, {}, {}, {{1, {Cell{0, 5}}, 3, {}}}, 0), InputError);
}

TEST(SceneMarkers, BeliefMarginalsAndTaskViews) {
  Belief b(4);
  b << 0.1, 0.2, 0.3, 0.4;  // e = bits (cell 1, cell 0)
  const std::vector<double> p = beliefMarginals(b, 2);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_NEAR(p[0], 0.2 + 0.4, 1e-12);
  EXPECT_NEAR(p[1], 0.3 + 0.4, 1e-12);
  std::map<TaskId, ActiveTask> tasks;
  tasks[4].task.id = 4;
  tasks[4].task.tf = 9;
  tasks[4].task.goal = {Cell{1, 2}};
  const std::vector<TaskView> v = taskViews(tasks, 6);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].id, 4);
  EXPECT_EQ(v[0].time_left, 3);
  EXPECT_EQ(v[0].goal, (std::vector<Cell>{Cell{1, 2}}));
}

TEST(SceneMarkers, TaskViewsShowGoalCandidatesAtTheirBelief) {
  // Two uncertain cells, then two goal candidates: e's bits 2 and 3 (issue 17).
  const Scenario sc =
      loadScenario(std::string(DTPP_SOURCE_DIR) + "/test/data/runtime/uncertain_goals_team.yaml");
  const GridWorld& w = sc.world;
  ASSERT_EQ(w.numUncertain(), 2);
  ASSERT_EQ(w.numGoalCandidates(), 2);
  Belief b = Belief::Zero(16);
  b(0b0100) = 0.25;  // candidate 0 real
  b(0b1000) = 0.75;  // candidate 1 real
  std::map<TaskId, ActiveTask> book;
  for (const TaskSpec& k : sc.tasks) book[k.id].task = k;
  const std::vector<TaskView> v = taskViews(book, 0, w, b);
  const TaskView* shelf = nullptr;
  for (const TaskView& t : v)
    if (!sc.task(t.id)->goal_candidates.empty()) shelf = &t;
  ASSERT_NE(shelf, nullptr);
  const TaskSpec& spec = *sc.task(shelf->id);
  ASSERT_EQ(shelf->goal.size(), spec.goal.size() + spec.goal_candidates.size());
  ASSERT_EQ(shelf->goal_belief.size(), shelf->goal.size());
  for (size_t k = 0; k < spec.goal_candidates.size(); ++k) {
    const int j = spec.goal_candidates[k];
    EXPECT_EQ(shelf->goal[spec.goal.size() + k], w.goalCandidate(j).cell);
    EXPECT_NEAR(shelf->goal_belief[spec.goal.size() + k], j == 0 ? 0.25 : 0.75, 1e-12);
  }
}

TEST(MarkerLayer, ResendsEverythingAndDeletesWhatIsGone) {
  MarkerLayer layer;
  SceneMarker a, b;
  a.ns = "x";
  a.id = 1;
  b.ns = "y";
  b.id = 2;
  const ros::Time stamp(1.0);
  auto actions = [](const visualization_msgs::MarkerArray& m) {
    std::vector<std::tuple<std::string, int, int>> v;
    for (const auto& k : m.markers) v.emplace_back(k.ns, k.id, k.action);
    return v;
  };
  using T = std::tuple<std::string, int, int>;
  const int add = visualization_msgs::Marker::ADD, del = visualization_msgs::Marker::DELETE;
  EXPECT_EQ(actions(layer.update({a, b}, stamp)), (std::vector<T>{{"x", 1, add}, {"y", 2, add}}));
  EXPECT_EQ(actions(layer.update({b}, stamp)), (std::vector<T>{{"x", 1, del}, {"y", 2, add}}));
  EXPECT_EQ(actions(layer.update({b}, stamp)), (std::vector<T>{{"y", 2, add}}));
  EXPECT_EQ(actions(layer.clear(stamp)), (std::vector<T>{{"y", 2, del}}));
  EXPECT_TRUE(layer.clear(stamp).markers.empty());
}

TEST(MarkerStore, FollowsAddDeleteDeleteAllAndLifetimes) {
  MarkerStore store;
  SceneMarker a, b;
  a.ns = "x";
  a.id = 1;
  b.ns = "x";
  b.id = 2;
  store.add(a, ros::Time());
  store.add(b, ros::Time(10.0));
  const unsigned long v = store.version();
  EXPECT_EQ(store.size(), 2u);
  a.text = "replaced";
  store.add(a, ros::Time());
  EXPECT_EQ(store.size(), 2u);
  EXPECT_EQ(store.markers()[0].text, "replaced");
  EXPECT_GT(store.version(), v);
  EXPECT_FALSE(store.expire(ros::Time(9.0)));
  EXPECT_TRUE(store.expire(ros::Time(10.5)));
  EXPECT_EQ(store.size(), 1u);
  store.erase("x", 7);  // absent: no change
  const unsigned long v2 = store.version();
  store.erase("x", 7);
  EXPECT_EQ(store.version(), v2);
  store.erase("x", 1);
  EXPECT_TRUE(store.empty());
  store.add(a, ros::Time());
  store.add(b, ros::Time());
  store.clear();
  EXPECT_TRUE(store.empty());
}

TEST(MarkerScene, RebuildsGridTitleFocusAndLegendOfTheOfflineScene) {
  const GridSceneState st = traceState(1);
  const Scene offline = buildGridScene(st);
  const Scene live = sceneFromMarkers(sceneLayerMarkers(st, kAll), {});
  EXPECT_EQ(live.title, offline.title);
  EXPECT_EQ(live.subtitle, offline.subtitle);
  EXPECT_EQ(live.markers.size(), offline.markers.size());  // scene_info is not drawn in 3D
  EXPECT_EQ(live.background, offline.background);
  EXPECT_EQ(live.grid.cell_count_x, offline.grid.cell_count_x);
  EXPECT_EQ(live.grid.cell_count_y, offline.grid.cell_count_y);
  EXPECT_NEAR(live.grid.cell_size, offline.grid.cell_size, 1e-12);
  EXPECT_TRUE(live.grid.center.isApprox(offline.grid.center, 1e-12));
  ASSERT_TRUE(live.focus && offline.focus);
  EXPECT_TRUE(live.focus->min().isApprox(offline.focus->min(), 1e-9));
  EXPECT_NEAR(live.focus->max().x(), offline.focus->max().x(), 1e-9);
  EXPECT_NEAR(live.focus->max().y(), offline.focus->max().y(), 1e-9);
  // The legend has the same entries, in the same order, with the same colours.
  ASSERT_EQ(live.legend.size(), offline.legend.size());
  for (size_t i = 0; i < live.legend.size(); ++i) {
    EXPECT_EQ(live.legend[i].label, offline.legend[i].label);
    EXPECT_EQ(live.legend[i].swatch, offline.legend[i].swatch);
    EXPECT_EQ(live.legend[i].color, offline.legend[i].color) << live.legend[i].label;
  }
  MarkerSceneOptions no_legend;
  no_legend.legend = false;
  EXPECT_TRUE(sceneFromMarkers(sceneLayerMarkers(st, kAll), no_legend).legend.empty());
  // Paper theme: the same colours as dtpp_render --theme paper.
  SceneStyle paper;
  paper.theme = Theme::kPaper;
  MarkerSceneOptions paper_opts;
  paper_opts.theme = Theme::kPaper;
  EXPECT_EQ(sceneFromMarkers({}, paper_opts).background, buildGridScene(st, paper).background);
}

}  // namespace
}  // namespace dtpp
