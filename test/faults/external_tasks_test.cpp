// Tasks from an external source (the ROS task topic in planner_node): the lowest-id member relays
// them over the TASK channel with a join step, so that every robot adds them at the same step.
// Offered the very tasks the offline loop generates, the team reproduces dtpp_run exactly, with
// and without message loss, and keeps agreeing when the relay dies.

#include "team_harness.hpp"

namespace dtpp::test {
namespace {

// Every task the offline loop ever held (scenario list and generator).
std::vector<TaskSpec> offlineTasks(const Models& m, std::uint64_t seed, int steps) {
  PolicyLibrary library(m.planning, m.scenario.world, synthesisOptions(m.scenario.planner));
  ClosedLoopOptions opt;
  opt.seed = seed;
  opt.planner = plannerOptions(m.scenario.planner);
  ClosedLoop loop(m.scenario, m.planning, m.execution, library, opt);
  std::map<TaskId, TaskSpec> tasks;
  loop.run(steps + 12, [&](const TraceStep& r) {
    for (const TraceTask& k : r.tasks) tasks.emplace(k.task.id, k.task);
  });
  std::vector<TaskSpec> out;
  for (const auto& [id, k] : tasks) out.push_back(k);
  return out;
}

RuntimeOptions externalOptions() {
  RuntimeOptions o = testRuntimeOptions();
  o.external_tasks = true;
  o.external_start_wait = std::chrono::milliseconds(2000);
  o.task_settle = std::chrono::milliseconds(20);
  return o;
}

void expectExact(const Records& offline, const TeamResult& r) {
  EXPECT_TRUE(r.errors.empty()) << (r.errors.empty() ? "" : r.errors.front());
  ASSERT_EQ(r.records.size(), offline.size());
  for (const auto& [key, ref] : offline) {
    const auto& got = r.records.at(key);
    expectSameDecision(key, got, ref);
    EXPECT_TRUE(got.digests_agree) << "t=" << key.first << " robot " << key.second;
  }
}

TEST(ExternalTasks, ReproduceTheOfflineLoopOnTheTurtlebotSetting) {
  const Models m(DTPP_SOURCE_DIR "/test/data/runtime/turtlebot_small.yaml");
  const auto tasks = offlineTasks(m, 5, 30);
  ASSERT_GT(tasks.size(), 5u);
  expectExact(runOffline(m, 5, 30), runTeam(m, 5, 30, 0.0, {}, externalOptions(), tasks));
}

TEST(ExternalTasks, ReproduceTheOfflineLoopUnderTwentyPercentLoss) {
  const Models m(DTPP_SOURCE_DIR "/test/data/runtime/three_robots.yaml");
  const auto tasks = offlineTasks(m, 9, 20);
  expectExact(runOffline(m, 9, 20), runTeam(m, 9, 20, 0.2, {}, externalOptions(), tasks));
}

TEST(ExternalTasks, TheNextRelayTakesOverWhenTheRelayDies) {
  const Models m(DTPP_SOURCE_DIR "/test/data/runtime/three_robots.yaml");
  const int steps = 20;
  const auto tasks = offlineTasks(m, 9, steps);
  const TeamResult r =
      runTeam(m, 9, steps, 0.1, {{1, {6, DeathPoint::kStepStart}}}, externalOptions(), tasks);
  EXPECT_TRUE(r.errors.empty()) << (r.errors.empty() ? "" : r.errors.front());
  EXPECT_EQ(r.view_disagreements, 0);
  EXPECT_EQ(countTrueCollisions(r.cells), 0);
  // Robots 2 and 3 agree at every step; tasks starting after the death still join.
  int late_tasks_seen = 0;
  for (Time t = 0; t <= steps; ++t) {
    const auto& a = r.records.at({t, 2});
    const auto& b = r.records.at({t, 3});
    EXPECT_EQ(a.task_digest, b.task_digest) << "t=" << t;
    EXPECT_EQ(a.state_digest, b.state_digest) << "t=" << t;
    EXPECT_TRUE(a.digests_agree && b.digests_agree) << "t=" << t;
    late_tasks_seen += t > 8 && (a.commitment || b.commitment);
  }
  EXPECT_GT(late_tasks_seen, 0);
  EXPECT_EQ(r.mismatches.at(2) + r.mismatches.at(3), 0);
}

}  // namespace
}  // namespace dtpp::test
