// The random task source: K tasks alive at all times, horizons uniform in the range, goals on
// free cells, and the documented draw order reproduced bit for bit by an independent
// implementation (per task: horizon = uniformInt(min, max), then the goal's free-cell index
// uniformInt(0, n - 1) in state order; run seed mixed as SplitMix64(seed ^ run * golden).next()).

#include "dtpp/core/loop/task_generator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "loop_test_support.hpp"

namespace dtpp {
namespace {

using test::LoopSetup;
using test::scenarioPath;

std::vector<Cell> freeCellsInStateOrder(const GridWorld& w) {
  std::vector<Cell> out;
  for (StateId s = 0; s < w.numStates(); ++s)
    if (w.kind(w.cellOf(s)) == CellKind::kFree) out.push_back(w.cellOf(s));
  return out;
}

TEST(TaskGenerator, KeepsKAliveWithHorizonsInRangeAndFreeGoals) {
  const Scenario s = loadScenario(scenarioPath("dense_8_robots.yaml"));
  TaskGeneratorSpec spec = *s.task_generator;
  spec.seed = 77;
  TaskGenerator gen(s.world, spec, 100);
  std::vector<TaskSpec> alive_tasks;
  TaskId next = 100;
  std::map<int, int> horizon_count;
  std::set<std::pair<int, int>> goals;
  for (Time t = 0; t < 3000; ++t) {
    alive_tasks.erase(std::remove_if(alive_tasks.begin(), alive_tasks.end(),
                                     [&](const TaskSpec& k) { return k.tf <= t; }),
                      alive_tasks.end());
    for (const TaskSpec& k : gen.generate(t, static_cast<int>(alive_tasks.size()))) {
      EXPECT_EQ(k.id, next++);
      EXPECT_EQ(k.t0, t);
      EXPECT_GE(k.horizon(), spec.horizon_min);
      EXPECT_LE(k.horizon(), spec.horizon_max);
      ASSERT_EQ(k.goal.size(), 1u);
      EXPECT_EQ(s.world.kind(k.goal[0]), CellKind::kFree);
      EXPECT_EQ(k.reward, spec.reward);
      EXPECT_EQ(k.candidates, spec.candidates);
      ++horizon_count[k.horizon()];
      goals.insert({k.goal[0].x, k.goal[0].y});
      alive_tasks.push_back(k);
    }
    EXPECT_EQ(alive_tasks.size(), static_cast<size_t>(spec.tasks_alive));
  }
  // Uniform horizons (each of the 7 values within 5 sigma) and every free cell used as a goal.
  int total = 0;
  for (const auto& [h, c] : horizon_count) total += c;
  const int values = spec.horizon_max - spec.horizon_min + 1;
  EXPECT_EQ(static_cast<int>(horizon_count.size()), values);
  const double p = 1.0 / values;
  for (const auto& [h, c] : horizon_count)
    EXPECT_NEAR(c / double(total), p, 5 * std::sqrt(p * (1 - p) / total)) << "horizon " << h;
  EXPECT_EQ(goals.size(), freeCellsInStateOrder(s.world).size());
}

TEST(TaskGenerator, DocumentedDrawOrder) {
  const Scenario s = loadScenario(scenarioPath("turtlebot_experiment.yaml"));
  TaskGeneratorSpec spec = *s.task_generator;
  spec.seed = 0x1234abcdULL;
  TaskGenerator gen(s.world, spec, 1);
  SplitMix64 rng(spec.seed);
  const std::vector<Cell> free = freeCellsInStateOrder(s.world);
  for (int round = 0; round < 50; ++round) {
    const int alive = round % 3;  // ask for 2, 1 or 0 new tasks
    const std::vector<TaskSpec> got = gen.generate(round, alive);
    ASSERT_EQ(got.size(), static_cast<size_t>(std::max(0, spec.tasks_alive - alive)));
    for (const TaskSpec& k : got) {
      const int h = rng.uniformInt(spec.horizon_min, spec.horizon_max);
      const Cell g = free[rng.uniformInt(0, static_cast<int>(free.size()) - 1)];
      EXPECT_EQ(k.tf, round + h);
      EXPECT_EQ(k.goal, std::vector<Cell>{g});
    }
  }
}

TEST(TaskGenerator, GoalPatchesAreFreeConnectedAndDistinct) {
  const Scenario s = loadScenario(scenarioPath("dense_8_robots.yaml"));
  TaskGeneratorSpec spec = *s.task_generator;
  spec.goal_size = 3;
  TaskGenerator gen(s.world, spec, 1);
  for (Time t = 0; t < 200; ++t)
    for (const TaskSpec& k : gen.generate(t, 0)) {
      ASSERT_EQ(k.goal.size(), 3u);
      std::set<std::pair<int, int>> cells;
      for (const Cell& c : k.goal) {
        EXPECT_EQ(s.world.kind(c), CellKind::kFree);
        cells.insert({c.x, c.y});
      }
      EXPECT_EQ(cells.size(), 3u);
      for (size_t i = 1; i < k.goal.size(); ++i) {  // each cell touches an earlier one
        bool touches = false;
        for (size_t j = 0; j < i; ++j) touches |= manhattanDistance(k.goal[i], k.goal[j]) == 1;
        EXPECT_TRUE(touches);
      }
    }
}

TEST(TaskGenerator, LoopTasksAreTheGeneratorsWithTheMixedSeed) {
  // The closed loop's generated tasks do not depend on the robots: replay them from the
  // documented seed mixing and compare with the trace.
  LoopSetup setup(loadScenario(scenarioPath("turtlebot_experiment.yaml")));
  for (std::uint64_t run_seed : {1ULL, 2ULL, 987654321ULL}) {
    const test::Episode e = test::runEpisode(setup, setup.options(run_seed), 60);
    TaskGeneratorSpec spec = *setup.scenario.task_generator;
    spec.seed = SplitMix64(spec.seed ^ (run_seed * 0x9E3779B97F4A7C15ULL)).next();
    TaskGenerator replay(setup.scenario.world, spec, 1);
    std::vector<TaskSpec> alive;
    std::map<TaskId, TaskSpec> expected;
    for (Time t = 0; t <= 60; ++t) {
      alive.erase(
          std::remove_if(alive.begin(), alive.end(), [&](const TaskSpec& k) { return k.tf <= t; }),
          alive.end());
      for (const TaskSpec& k : replay.generate(t, static_cast<int>(alive.size()))) {
        alive.push_back(k);
        expected[k.id] = k;
      }
    }
    std::map<TaskId, TaskSpec> seen;
    for (const TraceStep& r : e.steps) {
      int n_alive = 0;
      for (const TraceTask& k : r.tasks) {
        seen[k.task.id] = k.task;
        n_alive += k.task.t0 <= r.t && r.t < k.task.tf;
      }
      EXPECT_EQ(n_alive, 2);
    }
    ASSERT_EQ(seen.size(), expected.size());
    for (const auto& [id, k] : expected) {
      ASSERT_TRUE(seen.count(id)) << id;
      EXPECT_EQ(seen[id].t0, k.t0);
      EXPECT_EQ(seen[id].tf, k.tf);
      EXPECT_EQ(seen[id].goal, k.goal);
    }
    EXPECT_EQ(e.summary.tasks_seen, static_cast<int>(expected.size()));
  }
}

}  // namespace
}  // namespace dtpp
