// Pixel read-back tests of the OSMesa renderer. Every test runs with DISPLAY unset.

#include "dtpp/render/offscreen_renderer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <tuple>

#include "dtpp/core/error.hpp"
#include "dtpp/core/scenario.hpp"
#include "dtpp/render/trace_scene.hpp"
#include "render_test_util.hpp"

namespace dtpp {
namespace {

int spread(const Pixel& p) {
  return std::max({p.r, p.g, p.b}) - std::min({p.r, p.g, p.b});
}

class OffscreenRendererTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { test::unsetDisplay(); }

  static RenderOptions options(int w = 640, int h = 400) {
    RenderOptions o;
    o.width = w;
    o.height = h;
    return o;
  }
  static Eigen::Vector2d pixelOf(const RenderResult& r, const Eigen::Vector3d& p) {
    return projectToPixel(r.camera, r.image.width(), r.image.height(), p);
  }
  static Pixel pixelAt(const RenderResult& r, const Eigen::Vector3d& p) {
    const Eigen::Vector2d px = pixelOf(r, p);
    return r.image.at(static_cast<int>(px.x()), static_cast<int>(px.y()));
  }
};

TEST_F(OffscreenRendererTest, RendersWithoutADisplayAtTheRequestedSize) {
  ASSERT_EQ(std::getenv("DISPLAY"), nullptr);
  for (auto [w, h, ss] :
       {std::tuple{333, 217, 3}, std::tuple{64, 48, 1}, std::tuple{1280, 720, 2}}) {
    RenderOptions o = options(w, h);
    o.supersample = ss;
    OffscreenRenderer r(o);
    const RenderResult res = r.render(buildGridScene(test::smallState()),
                                      defaultGridCamera(test::smallState(), CameraMode::kOrbit));
    EXPECT_EQ(res.image.width(), w);
    EXPECT_EQ(res.image.height(), h);
    EXPECT_GT(res.stats.triangles, 0);
  }
  EXPECT_FALSE(OffscreenRenderer(options()).glRenderer().empty());
}

TEST_F(OffscreenRendererTest, BadOptionsAreInputErrors) {
  RenderOptions o = options();
  o.width = 0;
  EXPECT_THROW(OffscreenRenderer{o}, InputError);
  o = options();
  o.supersample = 5;
  EXPECT_THROW(OffscreenRenderer{o}, InputError);
  o = options();
  o.font_path = "/nonexistent.ttf";
  try {
    OffscreenRenderer r(o);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "font");
  }
}

TEST_F(OffscreenRendererTest, ObstacleCentreIsRedAndFreeCellIsNot) {
  OffscreenRenderer r(options());
  const GridSceneState st = test::smallState();
  const Scene scene = buildGridScene(st);
  for (CameraMode mode : {CameraMode::kTopDown, CameraMode::kOrbit}) {
    const RenderResult res = r.render(scene, defaultGridCamera(st, mode));
    const double top = SceneStyle().block_height;  // top face of the block
    const Pixel obstacle = pixelAt(res, cellCenter({1, 1}, 1.0, top));
    EXPECT_TRUE(test::isRed(obstacle))
        << int(obstacle.r) << "," << int(obstacle.g) << "," << int(obstacle.b);
    for (const Cell& free : {Cell{0, 0}, Cell{2, 1}, Cell{4, 2}}) {
      const Pixel p = pixelAt(res, cellCenter(free, 1.0));
      EXPECT_FALSE(test::isRed(p)) << free.x << "," << free.y;
      EXPECT_LT(spread(p), 20) << "free cells are grey";
    }
  }
}

TEST_F(OffscreenRendererTest, UncertainCellOpacityEqualsBelief) {
  // Top-down, a translucent block is one layer over the floor, so its pixel must be the
  // interpolation between the floor (belief 0) and the solid block (belief 1).
  OffscreenRenderer r(options());
  const Cell cell{3, 1};  // uncertain cell 0
  auto render = [&](double b, CameraMode mode) {
    const GridSceneState st = test::smallState(b, 0.5);
    const double z = mode == CameraMode::kTopDown ? 0.0 : SceneStyle().block_height;
    return pixelAt(r.render(buildGridScene(st), defaultGridCamera(st, mode)),
                   cellCenter(cell, 1.0, z));
  };
  const Pixel floor = render(0.0, CameraMode::kTopDown), solid = render(1.0, CameraMode::kTopDown);
  EXPECT_GT(solid.g, 150);
  EXPECT_LT(solid.r, 80);
  EXPECT_LT(spread(floor), 20);
  for (double b : {0.2, 0.5, 0.9}) {
    const Pixel p = render(b, CameraMode::kTopDown);
    auto lerp = [b](int f, int s) { return (1.0 - b) * f + b * s; };
    EXPECT_NEAR(p.r, lerp(floor.r, solid.r), 3.0) << "belief " << b;
    EXPECT_NEAR(p.g, lerp(floor.g, solid.g), 3.0) << "belief " << b;
    EXPECT_NEAR(p.b, lerp(floor.b, solid.b), 3.0) << "belief " << b;
  }
  // Higher belief, greener cell, in both views (the comparison the paper's figures rely on).
  for (CameraMode mode : {CameraMode::kTopDown, CameraMode::kOrbit}) {
    const Pixel low = render(0.2, mode), high = render(0.9, mode);
    EXPECT_GT(high.g - (high.r + high.b) / 2, low.g - (low.r + low.b) / 2 + 40);
  }
}

// Centroid and count of the pixels that differ between two images.
struct Diff {
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  Eigen::Vector2d lo{1e9, 1e9}, hi{-1e9, -1e9};
  int count = 0;
  Eigen::Vector3d mean_color = Eigen::Vector3d::Zero();
};
Diff difference(const Image& a, const Image& b) {
  Diff d;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x)
      if (test::channelDistance(a.at(x, y), b.at(x, y)) > 24) {
        const Eigen::Vector2d p(x + 0.5, y + 0.5);
        d.centroid += p;
        d.lo = d.lo.cwiseMin(p);
        d.hi = d.hi.cwiseMax(p);
        d.mean_color += Eigen::Vector3d(a.at(x, y).r, a.at(x, y).g, a.at(x, y).b);
        ++d.count;
      }
  if (d.count) {
    d.centroid /= d.count;
    d.mean_color /= d.count;
  }
  return d;
}

TEST_F(OffscreenRendererTest, RobotAppearsWhereTheTracePutsIt) {
  const Scenario sc = loadScenario(test::renderDataPath("two_robots.yaml"));
  const Trace tr = loadTrace(test::renderDataPath("two_robots.jsonl"));
  SceneStyle style;
  style.legend = style.commitments = style.next_cells = style.robot_labels = style.goal_labels =
      false;
  OffscreenRenderer r(options(800, 500));
  for (size_t index : {size_t{0}, size_t{4}}) {
    const GridSceneState st = sceneStateFromTrace(sc, tr, index);
    const Cell cell = tr.records[index].robots[0].cell;  // robot 1, the Segway
    GridSceneState without = st;
    without.robots.erase(without.robots.begin());
    for (CameraMode mode : {CameraMode::kTopDown, CameraMode::kOrbit}) {
      const CameraParams cam = defaultGridCamera(st, mode);
      const RenderResult with_robot = r.render(buildGridScene(st, style), cam);
      // The same camera for both (auto-fit would frame the two scenes differently).
      CameraParams fixed = with_robot.camera;
      fixed.auto_fit = false;
      const RenderResult no_robot = r.render(buildGridScene(without, style), fixed);
      const Diff d = difference(with_robot.image, no_robot.image);
      ASSERT_GT(d.count, 100) << "robot not drawn at t = " << st.t;
      const double cell_px = (pixelOf(with_robot, cellCenter(cell, 1.0)) -
                              pixelOf(with_robot, cellCenter({cell.x + 1, cell.y}, 1.0)))
                                 .norm();
      if (mode == CameraMode::kTopDown) {
        const Eigen::Vector2d expected = pixelOf(with_robot, cellCenter(cell, 1.0));
        EXPECT_LT((d.centroid - expected).norm(), 0.2 * cell_px) << "t = " << st.t;
        // Everything the robot drew lies within its cell and footprint.
        EXPECT_LT((d.hi - d.lo).maxCoeff(), 1.05 * cell_px);
      } else {
        // Upright robot: its ground point is inside the drawn region, near its bottom.
        const Eigen::Vector2d ground = pixelOf(with_robot, cellCenter(cell, 1.0));
        EXPECT_GE(ground.x(), d.lo.x());
        EXPECT_LE(ground.x(), d.hi.x());
        EXPECT_GE(ground.y(), d.lo.y());
        EXPECT_LE(ground.y(), d.hi.y() + 1.0);
        EXPECT_LT(d.hi.y() - ground.y(), 0.5 * cell_px);
      }
      // Robot 1 has the first palette colour (blue): it dominates what was drawn.
      EXPECT_GT(d.mean_color.z(), d.mean_color.x() + 20);
    }
  }
}

TEST_F(OffscreenRendererTest, OutputIsDeterministic) {
  OffscreenRenderer a(options()), b(options());
  GridSceneState st = test::smallState(0.3, 0.6);
  st.robots.push_back({1, RobotKind::kTurtlebot, {0.5, 0.5}, 0.3, std::nullopt, Cell{1, 0}});
  st.tasks.push_back({2, {{4, 0}}, 3, {}});
  const Scene scene = buildGridScene(st);
  const CameraParams cam = defaultGridCamera(st, CameraMode::kOrbit);
  const Image first = a.render(scene, cam).image;
  EXPECT_TRUE(first == a.render(scene, cam).image);
  EXPECT_TRUE(first == b.render(scene, cam).image);
}

TEST_F(OffscreenRendererTest, LabelsAndLegendAreDrawnWithText) {
  GridSceneState st = test::smallState();
  st.tasks.push_back({2, {{4, 0}}, 3, {}});
  SceneStyle no_text;
  no_text.legend = no_text.goal_labels = false;
  OffscreenRenderer r(options());
  const CameraParams cam = defaultGridCamera(st, CameraMode::kTopDown);
  const RenderResult with_text = r.render(buildGridScene(st), cam);
  const RenderResult without = r.render(buildGridScene(st, no_text), cam);
  // The time-left label ("3") sits on the goal at [4, 0].
  const Eigen::Vector2d goal = pixelOf(with_text, cellCenter({4, 0}, 1.0));
  int changed = 0;
  for (int dy = -12; dy <= 12; ++dy)
    for (int dx = -12; dx <= 12; ++dx) {
      const int x = static_cast<int>(goal.x()) + dx, y = static_cast<int>(goal.y()) + dy;
      changed += test::channelDistance(with_text.image.at(x, y), without.image.at(x, y)) > 60;
    }
  EXPECT_GT(changed, 20);
  // The legend panel occupies the top right corner.
  const Pixel corner = with_text.image.at(with_text.image.width() - 30, 30);
  const Pixel bare =
      r.render(buildGridScene(st, no_text), cam).image.at(with_text.image.width() - 30, 30);
  EXPECT_FALSE(corner == bare);
}

TEST_F(OffscreenRendererTest, DrawsGenericMarkersAndSkipsMeshes) {
  Scene scene;
  scene.grid.enabled = false;
  SceneMarker sphere;
  sphere.type = MarkerType::kSphere;
  sphere.position = {0, 0, 0.5};
  sphere.color = rgba8(0, 0, 255);
  SceneMarker mesh;
  mesh.type = MarkerType::kMeshResource;
  SceneMarker points;
  points.type = MarkerType::kPoints;
  points.points = {{2, 0, 0}};
  points.scale = {0.3, 0.3, 0.3};
  points.color = rgba8(255, 0, 0);
  scene.markers = {sphere, mesh, points};
  scene.focus = Eigen::AlignedBox3d(Eigen::Vector3d(-1, -1, 0), Eigen::Vector3d(3, 1, 1));
  OffscreenRenderer r(options());
  CameraParams cam;
  cam.mode = CameraMode::kTopDown;
  cam.focal_point = {1, 0, 0};
  const RenderResult res = r.render(scene, cam);
  EXPECT_EQ(res.stats.skipped_markers, 1);
  EXPECT_EQ(res.stats.markers_drawn, 2);
  const Pixel s = pixelAt(res, {0, 0, 0.5}), p = pixelAt(res, {2, 0, 0});
  EXPECT_GT(s.b, 150);
  EXPECT_LT(s.r, 60);
  EXPECT_EQ(p.r, 255);  // unlit points keep their colour exactly
  EXPECT_EQ(p.g, 0);
}

}  // namespace
}  // namespace dtpp
