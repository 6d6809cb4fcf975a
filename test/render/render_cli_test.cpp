// Runs the dtpp_render executable as a user would, with DISPLAY unset.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "dtpp/render/image.hpp"
#include "render_test_util.hpp"

namespace dtpp {
namespace {

namespace fs = std::filesystem;

struct CliRun {
  int exit_code = -1;
  std::string err;
};

class RenderCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("dtpp_render_cli_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  CliRun run(const std::string& args) const {
    const std::string err = (dir_ / "stderr.txt").string();
    const std::string cmd =
        "env -u DISPLAY " + std::string(DTPP_RENDER_EXE) + " " + args + " > /dev/null 2> " + err;
    const int status = std::system(cmd.c_str());
    CliRun r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ifstream in(err);
    std::stringstream s;
    s << in.rdbuf();
    r.err = s.str();
    return r;
  }
  std::string data(const std::string& name) const { return test::renderDataPath(name); }
  fs::path dir_;
};

TEST_F(RenderCliTest, RendersAStepAtTheRequestedSize) {
  const std::string out = (dir_ / "frame.png").string();
  const CliRun r =
      run("--scenario " + data("two_robots.yaml") + " --trace " + data("two_robots.jsonl") +
          " --step 2 --width 300 --height 180 --view top " + "--theme paper -o " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Image img = readPng(out);
  EXPECT_EQ(img.width(), 300);
  EXPECT_EQ(img.height(), 180);
}

TEST_F(RenderCliTest, BadInputExitsNonZeroWithAClearMessage) {
  const std::string bad_trace = (dir_ / "bad.jsonl").string();
  std::ofstream(bad_trace) << R"({"t": 0, "robots": [{"id": 1, "cell": [0, 4]}], "belief": [0.5]})"
                           << "\n";
  const std::string base =
      "--scenario " + data("two_robots.yaml") + " -o " + (dir_ / "x.png").string();
  CliRun r = run(base + " --trace " + bad_trace);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.jsonl:1"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("'belief'"), std::string::npos) << r.err;

  r = run(base + " --trace " + data("two_robots.jsonl") + " --range 3:1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--range"), std::string::npos) << r.err;

  r = run(base + " --theme neon");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("neon"), std::string::npos) << r.err;

  r = run(base + " --step 1 --sheet 1,2");  // exclusive modes
  EXPECT_NE(r.exit_code, 0);
  EXPECT_FALSE(fs::exists(dir_ / "x.png"));
}

}  // namespace
}  // namespace dtpp
