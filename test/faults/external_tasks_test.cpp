// Tasks from an external source (the ROS task topic in planner_node): the lowest-id member relays
// them over the TASK channel with a join step, so that every robot adds them at the same step.
// Offered the very tasks the offline loop generates, the team reproduces dtpp_run exactly, with
// and without message loss, and keeps agreeing when the relay dies.

#include <algorithm>
#include <cstdio>
#include <utility>
#include <vector>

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

// Delayed admission (RuntimeOptions::task_admission_delay = D): a task announced at step a joins
// at max(t0, a + D); a task whose tf is not after that step is never announced.
Time joinStep(const TaskSpec& k, Time announced, int delay) {
  return std::max(k.t0, announced + delay);
}

// The tasks as the team admits them, the join step written into t0 (the offline replay's input).
std::vector<TaskSpec> atJoinSteps(const std::vector<TaskSpec>& tasks, int delay,
                                  bool just_in_time) {
  std::vector<TaskSpec> out;
  for (TaskSpec k : tasks) {
    k.t0 = joinStep(k, just_in_time ? k.t0 : 0, delay);
    if (k.t0 < k.tf) out.push_back(k);
  }
  return out;
}

// dtpp_run's loop with `tasks` as the scenario's task list (no generator).
Records runOfflineWith(const Models& m, std::uint64_t seed, int steps,
                       const std::vector<TaskSpec>& tasks) {
  Scenario s = m.scenario;
  s.tasks = tasks;
  s.task_generator.reset();
  return runOffline(Models(s), seed, steps);
}

// Each task offered at its t0 (after every robot recorded step t0 - 1): it cannot be known
// ahead, so only its announcement can give the worker time.
TeamExtras offeredJustInTime(const std::vector<TaskSpec>& tasks, int prefetch_steps) {
  TeamExtras extras;
  extras.prefetch_steps = prefetch_steps;
  for (const TaskSpec& k : tasks)
    if (k.t0 > 0) extras.offer_after[k.t0 - 1].push_back(k);
  return extras;
}

std::vector<TaskSpec> startingAtZero(const std::vector<TaskSpec>& tasks) {
  std::vector<TaskSpec> out;
  for (const TaskSpec& k : tasks)
    if (k.t0 == 0) out.push_back(k);
  return out;
}

int inStepSyntheses(const TeamResult& r) {
  int n = 0;
  for (const auto& [id, count] : r.new_policies) n += count - r.from_worker.at(id);
  return n;
}

// Every robot adds each task exactly at its join step (and never a dropped one).
void expectJoinSteps(const TeamResult& r, const std::vector<TaskSpec>& offered,
                     const std::vector<TaskSpec>& joined, const Models& m, int steps) {
  std::map<TaskId, Time> join;
  for (const TaskSpec& k : joined) join[k.id] = k.t0;
  for (const TaskSpec& k : offered)
    for (const AgentSpec& a : m.scenario.agents)
      for (Time t = 0; t <= steps; ++t) {
        const bool held = r.task_sets.at({t, a.id}).count(k.id) > 0;
        const bool due = join.count(k.id) && t >= join[k.id] && t < k.tf;  // paid at tf
        EXPECT_EQ(held, due) << "task " << k.id << " (t0 " << k.t0 << ") robot " << a.id
                             << " t=" << t;
      }
}

constexpr int kDelay = 5;

TEST(ExternalTasks, ADelayedTaskJoinsDStepsAfterItsOfferWithItsPolicyFromTheWorker) {
  const Models m(DTPP_SOURCE_DIR "/test/data/runtime/three_robots.yaml");
  const int steps = 20;
  auto tasks = offlineTasks(m, 9, steps);
  TaskSpec brief = tasks.back();  // ends before t0 + D: never announced
  brief.id = 900;
  brief.t0 = 6;
  brief.tf = 6 + kDelay;
  tasks.push_back(brief);
  const auto joined = atJoinSteps(tasks, kDelay, true);
  ASSERT_GT(joined.size(), 4u);
  ASSERT_LT(joined.size(), tasks.size());
  for (bool hosting : {true, false}) {
    SCOPED_TRACE(hosting ? "value hosting" : "every robot synthesizes");
    RuntimeOptions o = externalOptions();
    o.task_admission_delay = kDelay;
    o.value_hosting = hosting;
    o.external_start_wait = std::chrono::milliseconds(0);  // the tasks of 0 are offered first
    const TeamResult r = runTeam(m, 9, steps, 0.0, {}, o, startingAtZero(tasks), {},
                                 offeredJustInTime(tasks, kDelay));
    expectExact(runOfflineWith(m, 9, steps, joined), r);
    expectJoinSteps(r, tasks, joined, m, steps);
    // Every policy of a task that entered came from the worker, none from the step.
    EXPECT_EQ(inStepSyntheses(r), 0);
    int from_worker = 0, synthesized = 0;
    for (const auto& [id, n] : r.from_worker) from_worker += n;
    for (const auto& [id, n] : r.synthesized) synthesized += n;
    EXPECT_GT(from_worker, 0);
    // With hosting only a task's host prefetches it: each announced task at most once.
    if (hosting) {
      EXPECT_LE(synthesized, static_cast<int>(joined.size()));
    }
  }
}

TEST(ExternalTasks, WithoutDelayAJustInTimeTaskJoinsAtOnceAndIsSynthesizedInTheStep) {
  const Models m(DTPP_SOURCE_DIR "/test/data/runtime/three_robots.yaml");
  const int steps = 20;
  const auto tasks = offlineTasks(m, 9, steps);
  RuntimeOptions o = externalOptions();
  o.external_start_wait = std::chrono::milliseconds(0);
  const TeamResult r =
      runTeam(m, 9, steps, 0.0, {}, o, startingAtZero(tasks), {}, offeredJustInTime(tasks, 3));
  expectExact(runOffline(m, 9, steps), r);
  expectJoinSteps(r, tasks, atJoinSteps(tasks, 0, true), m, steps);
  EXPECT_GT(inStepSyntheses(r), 0);  // at least the tasks the relay itself hosts
}

TEST(ExternalTasks, DelayedTasksOfferedAheadReproduceTheOfflineReplayUnderLoss) {
  const Models m(DTPP_SOURCE_DIR "/test/data/runtime/three_robots.yaml");
  const int steps = 20;
  const auto tasks = offlineTasks(m, 9, steps);
  RuntimeOptions o = externalOptions();
  o.task_admission_delay = 2;  // offered before step 0: join at max(t0, 2)
  TeamExtras extras;
  extras.prefetch_steps = 2;
  const TeamResult r = runTeam(m, 9, steps, 0.2, {}, o, tasks, {}, extras);
  const auto joined = atJoinSteps(tasks, 2, false);
  expectExact(runOfflineWith(m, 9, steps, joined), r);
  expectJoinSteps(r, tasks, joined, m, steps);
}

TEST(ExternalTasks, AnAdmissionDelayOutOfRangeIsRefused) {
  const Models m(DTPP_SOURCE_DIR "/test/data/runtime/three_robots.yaml");
  for (int delay : {-1, kMaxAdmissionDelay + 1}) {
    RuntimeOptions o = externalOptions();
    o.task_admission_delay = delay;
    const TeamResult r = runTeam(m, 9, 2, 0.0, {}, o);
    ASSERT_EQ(r.errors.size(), m.scenario.agents.size());
    EXPECT_NE(r.errors.front().find("task_admission_delay " + std::to_string(delay)),
              std::string::npos)
        << r.errors.front();
  }
}

// Measurement, not a check (run with --gtest_also_run_disabled_tests): the step time of the steps
// in which an external task enters, D = 0 against D > 0, alternately in one run. Four robots on
// the shipped 64x64 map (one policy ~0.5 s), tasks offered just in time, robots that take
// kMoveTime to move (as real robots do: the worker works while they drive).
double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double maxOf(const std::vector<double>& v) {
  return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
}

// Slowest robot's step_seconds of each step, split into steps in which a task entered and others.
std::pair<std::vector<double>, std::vector<double>> stepTimes(const TeamResult& r, int steps) {
  std::pair<std::vector<double>, std::vector<double>> out;
  for (Time t = 0; t <= steps; ++t) {
    double slowest = 0.0;
    bool entered = false;
    for (const auto& [key, rec] : r.records) {
      if (key.first != t) continue;
      slowest = std::max(slowest, rec.step_seconds);
      for (TaskId id : r.task_sets.at(key))
        entered = entered || t == 0 || !r.task_sets.at({t - 1, key.second}).count(id);
    }
    (entered ? out.first : out.second).push_back(1000.0 * slowest);
  }
  return out;
}

TEST(ExternalTasks, DISABLED_MeasureTheStepTimeOfStepsInWhichATaskEnters) {
  Scenario s = loadScenario(DTPP_SOURCE_DIR "/scenarios/random_64x64_30_robots.yaml");
  s.agents.resize(4);
  s.task_generator->tasks_alive = 3;
  s.task_generator->horizon_min = 10;  // many tasks entering during the run
  s.task_generator->horizon_max = 20;
  const Models m(s);
  const int steps = 40, delay = 4, rounds = 4;
  const auto move_time = std::chrono::milliseconds(250);
  const auto tasks = offlineTasks(m, 3, steps);
  std::map<int, std::vector<double>> entering, other;
  std::map<int, int> in_step, new_policies;
  for (int round = 0; round < rounds; ++round) {
    const int d = round % 2 == 1 ? delay : 0;
    RuntimeOptions o = externalOptions();
    o.task_admission_delay = d;
    o.external_start_wait = std::chrono::milliseconds(0);
    o.member_timeout = std::chrono::milliseconds(20000);  // a host synthesizing in the step
    const TeamResult r = runTeam(m, 3, steps, 0.0, {}, o, startingAtZero(tasks), move_time,
                                 offeredJustInTime(tasks, delay));
    expectExact(runOfflineWith(m, 3, steps, atJoinSteps(tasks, d, true)), r);
    const auto [e, n] = stepTimes(r, steps);
    entering[d].insert(entering[d].end(), e.begin(), e.end());
    other[d].insert(other[d].end(), n.begin(), n.end());
    in_step[d] += inStepSyntheses(r);
    for (const auto& [id, count] : r.new_policies) new_policies[d] += count;
  }
  std::printf(
      "\n| D | steps with a task entering | median ms | max ms | other steps median ms | "
      "new policies | of them synthesized in the step |\n|---|---|---|---|---|---|---|\n");
  for (int d : {0, delay})
    std::printf("| %d | %zu | %.1f | %.1f | %.1f | %d | %d |\n", d, entering[d].size(),
                median(entering[d]), maxOf(entering[d]), median(other[d]), new_policies[d],
                in_step[d]);
}

// Robots 2 and 3 (robot 1 died) agree at every step and never collide.
void expectSurvivorsAgree(const TeamResult& r, int steps) {
  EXPECT_TRUE(r.errors.empty()) << (r.errors.empty() ? "" : r.errors.front());
  EXPECT_EQ(r.view_disagreements, 0);
  EXPECT_EQ(countTrueCollisions(r.cells), 0);
  for (Time t = 0; t <= steps; ++t) {
    const auto& a = r.records.at({t, 2});
    const auto& b = r.records.at({t, 3});
    EXPECT_EQ(a.task_digest, b.task_digest) << "t=" << t;
    EXPECT_EQ(a.state_digest, b.state_digest) << "t=" << t;
    EXPECT_TRUE(a.digests_agree && b.digests_agree) << "t=" << t;
  }
  EXPECT_EQ(r.mismatches.at(2) + r.mismatches.at(3), 0);
}

TEST(ExternalTasks, TheNextRelayTakesOverWhenTheRelayDies) {
  const Models m(DTPP_SOURCE_DIR "/test/data/runtime/three_robots.yaml");
  const int steps = 20;
  const auto tasks = offlineTasks(m, 9, steps);
  const TeamResult r =
      runTeam(m, 9, steps, 0.1, {{1, {6, DeathPoint::kStepStart}}}, externalOptions(), tasks);
  expectSurvivorsAgree(r, steps);
  // Tasks starting after the death still join.
  int late_tasks_seen = 0;
  for (Time t = 9; t <= steps; ++t)
    late_tasks_seen += r.records.at({t, 2}).commitment || r.records.at({t, 3}).commitment;
  EXPECT_GT(late_tasks_seen, 0);
}

TEST(ExternalTasks, TheNextRelayAdmitsDelayedTasksWhenTheRelayDies) {
  const Models m(DTPP_SOURCE_DIR "/test/data/runtime/three_robots.yaml");
  const int steps = 20;
  const auto tasks = offlineTasks(m, 9, steps);
  RuntimeOptions o = externalOptions();
  o.task_admission_delay = 3;
  o.external_start_wait = std::chrono::milliseconds(0);
  const TeamResult r = runTeam(m, 9, steps, 0.1, {{1, {6, DeathPoint::kStepStart}}}, o,
                               startingAtZero(tasks), {}, offeredJustInTime(tasks, 3));
  expectSurvivorsAgree(r, steps);
  // A task offered after the death (t0 > 6) joins at t0 + 3 on both survivors, from robot 2.
  int late_joined = 0;
  for (const TaskSpec& k : tasks) {
    const Time s = k.t0 + 3;
    if (k.t0 <= 6 || s >= k.tf || s > steps) continue;
    EXPECT_TRUE(r.task_sets.at({s, 2}).count(k.id)) << "task " << k.id;
    EXPECT_FALSE(r.task_sets.at({s - 1, 3}).count(k.id)) << "task " << k.id;
    late_joined += r.task_sets.at({s, 3}).count(k.id);
  }
  EXPECT_GT(late_joined, 0);
}

}  // namespace
}  // namespace dtpp::test
