#pragma once
// Shared by the runtime and fault tests: a scenario with its planning and execution models, and
// the offline reference (dtpp_run's ClosedLoop) as one RuntimeStepRecord per step and robot, the
// form the in-process teams record their decisions in.

#include <gtest/gtest.h>

#include <cstdint>
#include <map>
#include <string>
#include <utility>

#include "dtpp/core/scenario_models.hpp"
#include "dtpp/core/task_synthesis.hpp"
#include "dtpp/runtime/planner_runtime.hpp"

namespace dtpp {

/// A scenario with its planning and execution models.
struct Models : ScenarioModels {
  Scenario scenario;
  explicit Models(const std::string& path) : Models(loadScenario(path)) {}
  explicit Models(Scenario s) : ScenarioModels(s), scenario(std::move(s)) {}
};

/// Decisions keyed by (step, robot).
using Records = std::map<std::pair<Time, AgentId>, RuntimeStepRecord>;

/// Adds a gtest failure for every decision of `got` (cell, commitment, action, expected pure
/// reward, compared exactly) that differs from `ref`'s at `key` = (step, robot).
inline void expectSameDecision(const std::pair<Time, AgentId>& key, const RuntimeStepRecord& got,
                               const RuntimeStepRecord& ref) {
  EXPECT_EQ(got.cell, ref.cell) << "t=" << key.first << " robot " << key.second;
  EXPECT_EQ(got.commitment, ref.commitment) << "t=" << key.first << " robot " << key.second;
  EXPECT_EQ(got.action, ref.action) << "t=" << key.first << " robot " << key.second;
  EXPECT_EQ(got.expected_pure_reward, ref.expected_pure_reward) << "t=" << key.first;
}

/// The offline reference (dtpp_run's loop) as records.
inline Records runOffline(const Models& m, std::uint64_t seed, int steps) {
  PolicyLibrary library(m.planning, m.scenario.world, synthesisOptions(m.scenario.planner));
  ClosedLoopOptions opt;
  opt.seed = seed;
  opt.planner = plannerOptions(m.scenario.planner);
  ClosedLoop loop(m.scenario, m.planning, m.execution, library, opt);
  Records out;
  loop.run(steps, [&](const TraceStep& r) {
    for (const TraceRobot& robot : r.robots) {
      RuntimeStepRecord rec;
      rec.t = r.t;
      rec.robot = robot.id;
      rec.cell = robot.cell;
      rec.commitment = robot.commitment;
      rec.action = robot.next_action;
      rec.expected_pure_reward = r.expected_pure_reward;
      out[{r.t, robot.id}] = rec;
    }
  });
  return out;
}

}  // namespace dtpp
