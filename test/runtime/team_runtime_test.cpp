// N planner runtimes, one thread each, over an in-process transport and a shared kinematic world:
// their decisions must equal the offline ClosedLoop's at every step, with and without message loss.

#include <gtest/gtest.h>

#include <thread>

#include "dtpp/comm/memory_transport.hpp"
#include "dtpp/runtime/kinematic_world.hpp"
#include "dtpp/runtime/planner_runtime.hpp"
#include "offline_records.hpp"

namespace dtpp {
namespace {

// prefetch_steps > 0: every robot's library synthesizes the coming tasks on a worker thread.
Records runDecentralized(const Models& m, std::uint64_t seed, int steps, double loss,
                         int* mismatches, int prefetch_steps = 0, int* from_worker = nullptr) {
  auto bus = std::make_shared<MemoryBus>();
  KinematicWorld world(m.scenario, seed);
  Records out;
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
        if (prefetch_steps > 0) library.startWorker(prefetch_steps);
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
        if (from_worker) *from_worker += library.fromWorker();
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(mutex);
        errors.push_back(e.what());
      }
    });
  for (auto& t : threads) t.join();
  for (const auto& e : errors) ADD_FAILURE() << e;
  return out;
}

void expectSame(const Records& offline, const Records& team) {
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

TEST(TeamRuntime, ReproducesTheOfflineLoopWithSynthesisOnWorkers) {
  // Issue 16 item 4: the coming tasks synthesized ahead on each robot's worker thread, under
  // loss (re-run steps copy the team state, which prefetches again): decisions unchanged.
  const Models m(DTPP_SOURCE_DIR "/test/data/runtime/three_robots.yaml");
  int mismatches = 0, from_worker = 0;
  expectSame(runOffline(m, 9, 30), runDecentralized(m, 9, 30, 0.2, &mismatches, 3, &from_worker));
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(from_worker, 3 * 5) << "each robot took several policies from its worker";
}

}  // namespace
}  // namespace dtpp
