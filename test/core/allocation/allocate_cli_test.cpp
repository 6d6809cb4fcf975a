// dtpp_allocate end to end: the documented output format, every solver, and clean failures.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

namespace {

const std::string kData = std::string(DTPP_SOURCE_DIR) + "/test/data/allocation/";

struct CliRun {
  int exit_code;
  std::string out;
};

CliRun run(const std::string& args) {
  const std::string command = std::string(DTPP_ALLOCATE_EXE) + " " + args + " 2>/dev/null";
  FILE* pipe = popen(command.c_str(), "r");
  CliRun r{-1, ""};
  if (!pipe) return r;
  char buffer[4096];
  size_t n;
  while ((n = fread(buffer, 1, sizeof(buffer), pipe)) > 0) r.out.append(buffer, n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

TEST(AllocateCli, TableIAtT0WithEverySolver) {
  for (const std::string solver : {"maxsum", "bounded", "exact", "greedy"}) {
    const CliRun r = run("--instance " + kData + "table1_t0.json --solver " + solver + " --json");
    ASSERT_EQ(r.exit_code, 0) << solver;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["solver"], solver);
    EXPECT_EQ(j["converged"], true);
    if (solver == "greedy") {
      EXPECT_EQ(j["assignment"]["1"], 1);  // the paper's text answer, not the optimum
      EXPECT_FALSE(j.contains("upper_bound"));
    } else {
      EXPECT_TRUE(j["assignment"]["1"].is_null()) << solver;
      EXPECT_EQ(j["assignment"]["2"], 1) << solver;
      EXPECT_NEAR(j["objective"].get<double>(), 39.734, 1e-9);
    }
    if (solver == "bounded" || solver == "exact") {
      EXPECT_GE(j["upper_bound"].get<double>(), 39.734 - 1e-9);
    }
  }
}

TEST(AllocateCli, TextOutputAndCyclicInstance) {
  const CliRun r = run("--instance " + kData + "table1_t2.json");
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("agent 1 -> task 1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("agent 2 -> none"), std::string::npos) << r.out;
  const CliRun b = run("--instance " + kData + "paper_factor_graph.json --solver bounded --json");
  ASSERT_EQ(b.exit_code, 0);
  const nlohmann::json j = nlohmann::json::parse(b.out);
  const CliRun e = run("--instance " + kData + "paper_factor_graph.json --solver exact --json");
  const double optimum = nlohmann::json::parse(e.out)["objective"].get<double>();
  EXPECT_GE(j["upper_bound"].get<double>(), optimum - 1e-9);
  EXPECT_LE(j["objective"].get<double>(), optimum + 1e-9);
  const CliRun d = run("--instance " + kData + "paper_factor_graph.json --json --dual-bound");
  ASSERT_EQ(d.exit_code, 0);
  EXPECT_GE(nlohmann::json::parse(d.out)["dual_bound"].get<double>(), optimum - 1e-9);
}

TEST(AllocateCli, BadInputFailsWithNonZeroExit) {
  EXPECT_EQ(run("--instance " + kData + "bad_reach_probability.json").exit_code, 2);
  EXPECT_EQ(run("--instance " + kData + "truncated.json").exit_code, 2);
  EXPECT_EQ(run("--instance " + kData + "missing.json").exit_code, 2);
  EXPECT_NE(run("--instance " + kData + "table1_t0.json --solver magic").exit_code, 0);
  EXPECT_NE(run("--instance " + kData + "table1_t0.json --damping 1.5").exit_code, 0);
  EXPECT_NE(run("").exit_code, 0);
}

}  // namespace
