// rostest checker of snapshot.test: trace_player publishes one step of a dtpp_run trace on
// /dtpp/markers, snapshot_node renders it headless. The PNGs are read back (libpng through the
// render module) and checked against the trace and against dtpp_render's own picture of the same
// step (the offline path: trace -> GridSceneState -> buildGridScene -> OffscreenRenderer),
// which the live path (markers -> MarkerArray -> snapshot_node's Scene) must reproduce. The
// legend snapshot_node draws from the markers of planner nodes (per-robot task namespaces) is
// checked against dtpp_render's legend of the same step.

#include <gtest/gtest.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <regex>

#include "checker_wait.hpp"
#include "dtpp/core/scenario.hpp"
#include "dtpp/render/offscreen_renderer.hpp"
#include "dtpp/render/trace_reader.hpp"
#include "dtpp/render/trace_scene.hpp"
#include "dtpp/ros/marker_scene.hpp"
#include "dtpp/ros/planner_node.hpp"
#include "dtpp/ros/scene_markers.hpp"

namespace dtpp {
namespace {

using test::spinUntil;
using test::testTimeScale;

struct Params {
  std::string scenario, trace, output_dir;
  int step = 0, width = 0, height = 0;
  double distance = 0;
};
Params g;

std::string snapViaService() {
  const std::string name = "/snapshot_node/snap";
  if (!ros::service::waitForService(name, ros::Duration(30.0 * testTimeScale()))) return "";
  // The service fails until the latched markers have reached snapshot_node (its answer says so).
  std::string png;
  spinUntil(
      [&] {
        std_srvs::Trigger srv;
        if (!ros::service::call(name, srv) || !srv.response.success) return false;
        png = srv.response.message;
        return true;
      },
      30.0, 0.1);
  return png;
}

// The camera snapshot_node uses with ~view top and ~distance: TopDownOrtho at the centre of the
// world, computed here from the scenario.
CameraParams expectedCamera(const Scenario& sc) {
  CameraParams c;
  c.mode = CameraMode::kTopDown;
  c.focal_point = {0.5 * sc.world.width() * sc.cell_size, 0.5 * sc.world.height() * sc.cell_size,
                   0.0};
  c.ortho_half_height = g.distance;
  c.auto_fit = false;
  return c;
}

class SnapshotTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scenario_ = std::make_unique<Scenario>(loadScenario(g.scenario));
    trace_ = std::make_unique<Trace>(loadTrace(g.trace));
    service_png_ = snapViaService();
  }
  static void TearDownTestSuite() {
    scenario_.reset();
    trace_.reset();
  }

  // dtpp_render's picture of the step with beliefs replaced.
  static Image offline(const std::vector<double>* belief = nullptr) {
    const int index = trace_->indexOf(g.step);
    GridSceneState st = sceneStateFromTrace(*scenario_, *trace_, static_cast<size_t>(index));
    if (belief) st.belief = *belief;
    SceneStyle style;
    style.legend = false;
    RenderOptions ro;
    ro.width = g.width;
    ro.height = g.height;
    ro.legend = false;
    OffscreenRenderer r(ro);
    return r.render(buildGridScene(st, style), expectedCamera(*scenario_)).image;
  }
  static Pixel at(const Image& img, const Cell& c) {
    const Eigen::Vector2d px = projectToPixel(expectedCamera(*scenario_), img.width(), img.height(),
                                              cellCenter(c, scenario_->cell_size));
    return img.at(static_cast<int>(px.x()), static_cast<int>(px.y()));
  }
  static std::vector<double> belief() {
    return trace_->records[static_cast<size_t>(trace_->indexOf(g.step))].belief;
  }

  static std::unique_ptr<Scenario> scenario_;
  static std::unique_ptr<Trace> trace_;
  static std::string service_png_;
};
std::unique_ptr<Scenario> SnapshotTest::scenario_;
std::unique_ptr<Trace> SnapshotTest::trace_;
std::string SnapshotTest::service_png_;

int channelDistance(const Pixel& a, const Pixel& b) {
  return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
}

TEST_F(SnapshotTest, ServiceWritesAPngOfTheRequestedSizeWithoutADisplay) {
  const char* display = std::getenv("DISPLAY");
  EXPECT_TRUE(display == nullptr || std::string(display).empty());
  ASSERT_FALSE(service_png_.empty()) << "~snap never succeeded";
  EXPECT_EQ(std::filesystem::path(service_png_).parent_path(), std::filesystem::path(g.output_dir));
  const Image img = readPng(service_png_);
  EXPECT_EQ(img.width(), g.width);
  EXPECT_EQ(img.height(), g.height);
}

TEST_F(SnapshotTest, ObstacleCellIsRedAndFreeCellIsNot) {
  ASSERT_FALSE(service_png_.empty());
  const Image img = readPng(service_png_);
  for (const Cell& c : {Cell{1, 1}, Cell{3, 2}, Cell{5, 3}}) {
    const Pixel p = at(img, c);
    EXPECT_TRUE(p.r > 150 && p.g < 90 && p.b < 90)
        << "obstacle " << c.x << "," << c.y << ": " << int(p.r) << "," << int(p.g) << ","
        << int(p.b);
  }
  for (const Cell& c : {Cell{0, 2}, Cell{4, 0}, Cell{6, 4}}) {
    const Pixel p = at(img, c);
    EXPECT_FALSE(p.r > 150 && p.g < 90 && p.b < 90) << "free " << c.x << "," << c.y;
    EXPECT_LT(std::max({p.r, p.g, p.b}) - std::min({p.r, p.g, p.b}), 20) << "free cells are grey";
  }
}

TEST_F(SnapshotTest, UncertainCellColourFollowsItsBelief) {
  ASSERT_FALSE(service_png_.empty());
  const Image img = readPng(service_png_);
  const std::vector<double> b = belief();
  ASSERT_EQ(b.size(), 2u);
  ASSERT_GT(std::abs(b[0] - b[1]), 0.5) << "the step must show two clearly different beliefs";
  for (int i = 0; i < 2; ++i) {
    const Cell c = scenario_->world.uncertainCell(i);
    // Seen from above a translucent block is one layer over the floor: the pixel is
    // (1 - b) floor + b solid, with floor and solid from renders with belief 0 and 1.
    std::vector<double> zero = b, one = b;
    zero[i] = 0.0;
    one[i] = 1.0;
    const Pixel floor = at(offline(&zero), c), solid = at(offline(&one), c), p = at(img, c);
    auto lerp = [&](int f, int s) { return (1.0 - b[i]) * f + b[i] * s; };
    EXPECT_NEAR(p.r, lerp(floor.r, solid.r), 4.0) << "cell " << i << " belief " << b[i];
    EXPECT_NEAR(p.g, lerp(floor.g, solid.g), 4.0) << "cell " << i << " belief " << b[i];
    EXPECT_NEAR(p.b, lerp(floor.b, solid.b), 4.0) << "cell " << i << " belief " << b[i];
    EXPECT_GT(solid.g, 150);
  }
  // The more likely blocked cell is the greener one.
  const int hi = b[0] > b[1] ? 0 : 1, lo = 1 - hi;
  const Pixel ph = at(img, scenario_->world.uncertainCell(hi));
  const Pixel pl = at(img, scenario_->world.uncertainCell(lo));
  EXPECT_GT(ph.g - (ph.r + ph.b) / 2, pl.g - (pl.r + pl.b) / 2 + 40);
}

TEST_F(SnapshotTest, LiveSnapshotEqualsDtppRenderOfTheSameStep) {
  ASSERT_FALSE(service_png_.empty());
  const Image live = readPng(service_png_), ref = offline();
  ASSERT_EQ(live.width(), ref.width());
  ASSERT_EQ(live.height(), ref.height());
  int differing = 0;
  for (int y = 0; y < ref.height(); ++y)
    for (int x = 0; x < ref.width(); ++x)
      if (channelDistance(live.at(x, y), ref.at(x, y)) > 2) ++differing;
  EXPECT_EQ(differing, 0) << "pixels that differ from dtpp_render's picture";
}

TEST_F(SnapshotTest, TimerWritesNumberedSnapshots) {
  ASSERT_FALSE(service_png_.empty());
  const std::regex pattern("snapshot_([0-9]{4})\\.png");
  std::vector<int> indices;
  // Period 0.25 s: the timer's files appear in the output directory.
  spinUntil(
      [&] {
        indices.clear();
        for (const auto& e : std::filesystem::directory_iterator(g.output_dir)) {
          std::smatch m;
          const std::string name = e.path().filename().string();
          if (std::regex_match(name, m, pattern)) indices.push_back(std::stoi(m[1].str()));
        }
        return indices.size() >= 4;
      },
      20.0, 0.1);
  ASSERT_GE(indices.size(), 4u) << "waited " << 20 * testTimeScale()
                                << " s for four timer snapshots in " << g.output_dir;
  std::sort(indices.begin(), indices.end());
  for (size_t k = 0; k < indices.size(); ++k) EXPECT_EQ(indices[k], static_cast<int>(k));
  // The scene did not change, so every finished file holds the same picture (the newest may
  // still be being written).
  const Image first = readPng(service_png_);
  for (size_t k = 0; k + 1 < indices.size(); ++k) {
    char name[32];
    std::snprintf(name, sizeof(name), "snapshot_%04d.png", indices[k]);
    const Image img = readPng((std::filesystem::path(g.output_dir) / name).string());
    EXPECT_TRUE(img == first) << name;
  }
}

// Planner nodes publish the task layer under per-robot namespaces (goals -> goals/robot_<id>,
// plannerTaskMarkerNamespace). snapshot_node's legend (sceneFromMarkers, the scene it renders)
// must still have the goal entry: the same entries as dtpp_render's legend of the step.
TEST(SnapshotLegend, PlannerTaskNamespacesKeepTheGoalEntry) {
  const Scenario sc = loadScenario(g.scenario);
  const Trace trace = loadTrace(g.trace);
  const GridSceneState st =
      sceneStateFromTrace(sc, trace, static_cast<size_t>(trace.indexOf(g.step)));
  ASSERT_FALSE(st.tasks.empty()) << "the step must show a goal";
  ASSERT_GE(st.robots.size(), 2u);
  // What the team's planners publish together: the world layer once, every robot, and the tasks
  // once per planner in that planner's namespaces.
  const std::vector<SceneMarker> all =
      sceneLayerMarkers(st, {SceneLayer::kWorld, SceneLayer::kTasks, SceneLayer::kRobots});
  std::vector<SceneMarker> live;
  for (const SceneMarker& m : all) {
    if (layerOfNamespace(m.ns) != SceneLayer::kTasks) {
      live.push_back(m);
      continue;
    }
    for (const RobotView& r : st.robots) {
      live.push_back(m);
      live.back().ns = plannerTaskMarkerNamespace(m.ns, r.id);
    }
  }
  ASSERT_TRUE(std::any_of(live.begin(), live.end(),
                          [](const SceneMarker& m) { return m.ns == "goals/robot_1"; }));
  ASSERT_FALSE(
      std::any_of(live.begin(), live.end(), [](const SceneMarker& m) { return m.ns == "goals"; }));

  const Scene offline = buildGridScene(st);  // dtpp_render's picture, legend on
  const Scene scene = sceneFromMarkers(live, {});
  const auto is_goal = [](const LegendEntry& e) { return e.swatch == LegendSwatch::kPentagon; };
  ASSERT_EQ(std::count_if(offline.legend.begin(), offline.legend.end(), is_goal), 1);
  EXPECT_EQ(std::count_if(scene.legend.begin(), scene.legend.end(), is_goal), 1)
      << "no goal legend entry for goals/robot_<id> markers";
  ASSERT_EQ(scene.legend.size(), offline.legend.size());
  for (size_t i = 0; i < scene.legend.size(); ++i) {
    EXPECT_EQ(scene.legend[i].label, offline.legend[i].label) << "entry " << i;
    EXPECT_EQ(scene.legend[i].swatch, offline.legend[i].swatch) << "entry " << i;
    EXPECT_EQ(scene.legend[i].color, offline.legend[i].color) << scene.legend[i].label;
  }
}

}  // namespace
}  // namespace dtpp

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "snapshot_checker");
  ros::NodeHandle pnh("~");
  pnh.getParam("scenario", dtpp::g.scenario);
  pnh.getParam("trace", dtpp::g.trace);
  pnh.getParam("output_dir", dtpp::g.output_dir);
  pnh.getParam("step", dtpp::g.step);
  pnh.getParam("width", dtpp::g.width);
  pnh.getParam("height", dtpp::g.height);
  pnh.getParam("distance", dtpp::g.distance);
  return RUN_ALL_TESTS();
}
