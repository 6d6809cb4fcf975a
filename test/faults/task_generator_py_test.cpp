// scripts/task_generator.py (random mode) against the offline loop's task set: the Python
// SplitMix64 draws, seed mixing, goal patches, ids and the alive count reproduce the C++
// TaskGenerator bit for bit (the precondition of a team fed from the ROS task topic deciding
// what dtpp_run decides). Runs the script's generator classes with /usr/bin/python3, no ROS.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <memory>

#include "dtpp/core/loop/closed_loop.hpp"
#include "dtpp/core/task_synthesis.hpp"

namespace dtpp {
namespace {

std::string run(const std::string& cmd) {
  std::unique_ptr<FILE, int (*)(FILE*)> p(popen(cmd.c_str(), "r"), pclose);
  if (!p) return "";
  std::string out;
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof buf, p.get())) out.append(buf, n);
  return out;
}

nlohmann::json pythonTasks(const std::string& scenario, std::uint64_t seed, int steps,
                           const char* mode) {
  const std::string code = "import sys, json; sys.path.insert(0, '" DTPP_SOURCE_DIR
                           "/scripts'); import task_generator as g; "
                           "t = g.TaskTimeline(g.Scenario('" +
                           scenario + "'), " + std::to_string(seed) + ", '" + mode +
                           "'); t.advance_to(" + std::to_string(steps) +
                           "); print(json.dumps(t.tasks))";
  return nlohmann::json::parse(run("/usr/bin/python3 -c \"" + code + "\""));
}

std::map<TaskId, TaskSpec> offlineTasks(const std::string& path, std::uint64_t seed, int steps) {
  const Scenario sc = loadScenario(path);
  const Momdp planning = buildGridMomdp(sc.world, sc.model);
  GridModelParams exec = sc.model;
  exec.move_failure_probability = 0.0;
  const Momdp execution = buildGridMomdp(sc.world, exec);
  PolicyLibrary library(planning, sc.world, synthesisOptions(sc.planner));
  ClosedLoopOptions opt;
  opt.seed = seed;
  opt.planner = plannerOptions(sc.planner);
  ClosedLoop loop(sc, planning, execution, library, opt);
  std::map<TaskId, TaskSpec> out;
  loop.run(steps, [&](const TraceStep& r) {
    for (const TraceTask& k : r.tasks) out.emplace(k.task.id, k.task);
  });
  return out;
}

void expectSame(const std::string& path, std::uint64_t seed, int steps) {
  const auto offline = offlineTasks(path, seed, steps);
  const nlohmann::json py = pythonTasks(path, seed, steps, "random");
  std::map<TaskId, nlohmann::json> by_id;
  for (const auto& k : py) by_id[k["id"].get<int>()] = k;
  ASSERT_GT(offline.size(), 3u);
  EXPECT_EQ(by_id.size(), offline.size());
  for (const auto& [id, k] : offline) {
    auto it = by_id.find(id);
    ASSERT_NE(it, by_id.end()) << "task " << id << " missing in Python";
    const nlohmann::json& p = it->second;
    EXPECT_EQ(p["t0"].get<int>(), k.t0) << "task " << id;
    EXPECT_EQ(p["tf"].get<int>(), k.tf) << "task " << id;
    std::vector<Cell> goal;
    for (const auto& c : p["goal"]) goal.push_back({c[0].get<int>(), c[1].get<int>()});
    EXPECT_EQ(goal, k.goal) << "task " << id;
    EXPECT_EQ(p["reward"].get<std::vector<double>>(), k.reward) << "task " << id;
    EXPECT_EQ(p["candidates"].get<std::vector<int>>(), k.candidates) << "task " << id;
  }
}

TEST(TaskGeneratorPy, ReproducesTheCppGenerator) {
  expectSame(DTPP_SOURCE_DIR "/test/data/runtime/turtlebot_small.yaml", 4, 60);
  expectSame(DTPP_SOURCE_DIR "/test/data/runtime/three_robots.yaml", 9, 60);
}

TEST(TaskGeneratorPy, GoalPatchesCandidatesAndScriptedTasks) {
  for (std::uint64_t seed : {1ull, 2ull, 123456789ull})
    expectSame(DTPP_SOURCE_DIR "/test/data/faults/patch_goals.yaml", seed, 80);
}

TEST(TaskGeneratorPy, ScriptedModeHasTheScenarioTasksOnly) {
  const nlohmann::json py =
      pythonTasks(DTPP_SOURCE_DIR "/test/data/faults/patch_goals.yaml", 1, 80, "scripted");
  ASSERT_EQ(py.size(), 2u);
  EXPECT_EQ(py[0]["id"].get<int>(), 3);
  EXPECT_EQ(py[0]["candidates"].get<std::vector<int>>(), (std::vector<int>{1, 7}));
  EXPECT_EQ(py[1]["id"].get<int>(), 9);
}

}  // namespace
}  // namespace dtpp
