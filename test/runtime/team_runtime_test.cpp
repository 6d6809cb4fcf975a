// N planner runtimes, one thread each, over an in-process transport and a shared kinematic world:
// their decisions must equal the offline ClosedLoop's at every step, with and without message loss.

#include <gtest/gtest.h>

#include <thread>

#include "dtpp/comm/memory_transport.hpp"
#include "dtpp/core/scenario_models.hpp"
#include "dtpp/core/task_synthesis.hpp"
#include "dtpp/runtime/planner_runtime.hpp"

namespace dtpp {
namespace {

struct Models : ScenarioModels {
  Scenario scenario;
  explicit Models(const std::string& path) : Models(loadScenario(path)) {}
  explicit Models(Scenario s) : ScenarioModels(s), scenario(std::move(s)) {}
};

using Decisions = std::map<std::pair<Time, AgentId>, RuntimeStepRecord>;

Decisions runOffline(const Models& m, std::uint64_t seed, int steps) {
  PolicyLibrary library(m.planning, m.scenario.world, synthesisOptions(m.scenario.planner));
  ClosedLoopOptions opt;
  opt.seed = seed;
  opt.planner = plannerOptions(m.scenario.planner);
  ClosedLoop loop(m.scenario, m.planning, m.execution, library, opt);
  Decisions out;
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

Decisions runDecentralized(const Models& m, std::uint64_t seed, int steps, double loss,
                           int* mismatches) {
  auto bus = std::make_shared<MemoryBus>();
  KinematicWorld world(m.scenario, seed);
  Decisions out;
  std::mutex mutex;
  std::vector<std::thread> threads;
  std::vector<std::string> errors;
  for (const AgentSpec& agent : m.scenario.agents)
    threads.emplace_back([&, id = agent.id] {
      try {
        TransportConfig cfg;
        cfg.team = 3;
        cfg.self_id = id;
        cfg.fingerprint = 77;
        for (const AgentSpec& a : m.scenario.agents) cfg.limits.agents.push_back(a.id);
        cfg.loss.receive_drop_rate = loss;
        cfg.loss.seed = 1000 + id;
        MemoryTransport transport(bus, cfg);
        PolicyLibrary library(m.planning, m.scenario.world, synthesisOptions(m.scenario.planner));
        KinematicRobotLink link(world, id);
        ClosedLoopOptions opt;
        opt.seed = seed;
        opt.planner = plannerOptions(m.scenario.planner);
        PlannerRuntime runtime(m.scenario, m.planning, m.execution, library, id, transport, link,
                               opt);
        runtime.run(steps, [&](const RuntimeStepRecord& r) {
          std::lock_guard<std::mutex> lock(mutex);
          out[{r.t, r.robot}] = r;
        });
        std::lock_guard<std::mutex> lock(mutex);
        *mismatches += runtime.digestMismatches();
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(mutex);
        errors.push_back(e.what());
      }
    });
  for (auto& t : threads) t.join();
  for (const auto& e : errors) ADD_FAILURE() << e;
  return out;
}

void expectSame(const Decisions& offline, const Decisions& team) {
  ASSERT_EQ(offline.size(), team.size());
  for (const auto& [key, ref] : offline) {
    const auto& got = team.at(key);
    EXPECT_EQ(got.cell, ref.cell) << "t=" << key.first << " robot " << key.second;
    EXPECT_EQ(got.commitment, ref.commitment) << "t=" << key.first << " robot " << key.second;
    EXPECT_EQ(got.action, ref.action) << "t=" << key.first << " robot " << key.second;
    EXPECT_EQ(got.expected_pure_reward, ref.expected_pure_reward) << "t=" << key.first;
  }
}

TEST(TeamRuntime, ReproducesTheOfflineLoopOnTheTurtlebotSetting) {
  const Models m(DTPP_SOURCE_DIR "/test/data/runtime/turtlebot_small.yaml");
  int mismatches = 0;
  expectSame(runOffline(m, 5, 30), runDecentralized(m, 5, 30, 0.0, &mismatches));
  EXPECT_EQ(mismatches, 0);
}

TEST(TeamRuntime, ReproducesTheOfflineLoopUnderTwentyPercentLoss) {
  const Models m(DTPP_SOURCE_DIR "/test/data/runtime/three_robots.yaml");
  int mismatches = 0;
  expectSame(runOffline(m, 9, 20), runDecentralized(m, 9, 20, 0.2, &mismatches));
  EXPECT_EQ(mismatches, 0);
}

}  // namespace
}  // namespace dtpp
