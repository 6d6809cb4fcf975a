#include "dtpp/render/render_job.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "dtpp/core/error.hpp"
#include "render_test_util.hpp"

namespace dtpp {
namespace {

namespace fs = std::filesystem;

class RenderJobTest : public ::testing::Test {
 protected:
  void SetUp() override {
    test::unsetDisplay();
    dir_ = fs::temp_directory_path() / ("dtpp_render_job_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  RenderJob job() const {
    RenderJob j;
    j.scenario_path = test::renderDataPath("two_robots.yaml");
    j.trace_path = test::renderDataPath("two_robots.jsonl");
    j.render.width = 320;
    j.render.height = 200;
    j.render.supersample = 1;
    return j;
  }
  static InputError errorOf(const RenderJob& j) {
    try {
      runRenderJob(j);
    } catch (const InputError& e) {
      return e;
    }
    ADD_FAILURE() << "no InputError";
    return InputError("", "", "", "");
  }
  fs::path dir_;
};

TEST_F(RenderJobTest, SingleStepWritesOnePngOfTheRequestedSize) {
  RenderJob j = job();
  j.steps = {3};
  j.output = (dir_ / "one.png").string();
  const RenderJobResult res = runRenderJob(j);
  ASSERT_EQ(res.written.size(), 1u);
  const Image img = readPng(j.output);
  EXPECT_EQ(img.width(), 320);
  EXPECT_EQ(img.height(), 200);
}

TEST_F(RenderJobTest, RangeWritesNumberedFrames) {
  RenderJob j = job();
  j.mode = RenderMode::kRange;
  j.steps = parseStepRange("1:4:2", "--range");
  j.output = (dir_ / "frames").string();
  const RenderJobResult res = runRenderJob(j);
  ASSERT_EQ(res.written.size(), 2u);
  EXPECT_TRUE(fs::exists(dir_ / "frames" / "step_0001.png"));
  EXPECT_TRUE(fs::exists(dir_ / "frames" / "step_0003.png"));
  EXPECT_FALSE(fs::exists(dir_ / "frames" / "step_0002.png"));
  // Different steps, different pictures.
  EXPECT_FALSE(readPng(res.written[0]) == readPng(res.written[1]));
}

TEST_F(RenderJobTest, SheetPlacesTheFramesSideBySide) {
  RenderJob j = job();
  j.mode = RenderMode::kSheet;
  j.steps = parseStepList("0,2,4", "--sheet");
  j.sheet_gap_px = 6;
  j.output = (dir_ / "sheet.png").string();
  runRenderJob(j);
  const Image sheet = readPng(j.output);
  EXPECT_EQ(sheet.width(), 3 * 320 + 4 * 6);
  EXPECT_EQ(sheet.height(), 200 + 2 * 6);
  // The middle frame equals the single render of step 2.
  RenderJob single = job();
  single.steps = {2};
  single.output = (dir_ / "two.png").string();
  runRenderJob(single);
  const Image two = readPng(single.output);
  for (int y = 0; y < 200; y += 7)
    for (int x = 0; x < 320; x += 7) ASSERT_TRUE(sheet.at(6 + 326 + x, 6 + y) == two.at(x, y));
}

TEST_F(RenderJobTest, WithoutATraceRendersTheInitialState) {
  RenderJob j = job();
  j.trace_path.clear();
  j.output = (dir_ / "initial.png").string();
  EXPECT_EQ(runRenderJob(j).steps, std::vector<Time>{0});
  j.steps = {1};
  const InputError e = errorOf(j);
  EXPECT_EQ(e.field(), "step");
  EXPECT_EQ(e.value(), "1");
}

TEST_F(RenderJobTest, BadInputNamesFileFieldAndValue) {
  RenderJob j = job();
  j.output = (dir_ / "x.png").string();
  j.steps = {9};
  InputError e = errorOf(j);
  EXPECT_EQ(e.field(), "step");
  EXPECT_EQ(e.value(), "9");
  EXPECT_NE(std::string(e.what()).find("0 to 4"), std::string::npos);

  j = job();
  j.output = (dir_ / "missing_dir" / "x.png").string();
  EXPECT_EQ(errorOf(j).field(), "--output");

  j = job();
  j.output = (dir_ / "x.png").string();
  j.scenario_path = "/nonexistent.yaml";
  EXPECT_EQ(errorOf(j).file(), "/nonexistent.yaml");

  j = job();
  j.output = (dir_ / "x.png").string();
  j.camera.pitch_deg = 120;
  EXPECT_EQ(errorOf(j).field(), "--pitch");

  j = job();
  j.output = (dir_ / "x.png").string();
  j.render.width = -3;
  EXPECT_EQ(errorOf(j).field(), "width");
  EXPECT_FALSE(fs::exists(dir_ / "x.png"));
}

TEST(RenderJobParsing, StepsAndPoints) {
  EXPECT_EQ(parseStepRange("2:5", "--range"), (std::vector<Time>{2, 3, 4, 5}));
  EXPECT_EQ(parseStepRange("0:10:5", "--range"), (std::vector<Time>{0, 5, 10}));
  EXPECT_EQ(parseStepList("0,3,7", "--sheet"), (std::vector<Time>{0, 3, 7}));
  for (const char* bad : {"5:2", "1", "a:3", "1:3:0", "1:2:3:4", "-1:2", ":"}) {
    try {
      parseStepRange(bad, "--range");
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), "--range");
      EXPECT_EQ(e.value(), bad);
    }
  }
  EXPECT_THROW(parseStepList("1,,2", "--sheet"), InputError);
  EXPECT_THROW(parseStepList("1,x", "--sheet"), InputError);
  EXPECT_EQ(parsePoint("1.5,2", "--focus"), Eigen::Vector3d(1.5, 2, 0));
  EXPECT_EQ(parsePoint("1,2,3", "--focus"), Eigen::Vector3d(1, 2, 3));
  EXPECT_THROW(parsePoint("1", "--focus"), InputError);
  EXPECT_THROW(parsePoint("1,nan", "--focus"), InputError);
}

}  // namespace
}  // namespace dtpp
