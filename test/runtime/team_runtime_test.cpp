// N planner runtimes, one thread each, over an in-process transport and a shared kinematic world:
// their decisions must equal the offline ClosedLoop's at every step, with and without message loss.

#include <gtest/gtest.h>

#include <map>
#include <thread>

#include "dtpp/comm/memory_transport.hpp"
#include "dtpp/runtime/kinematic_world.hpp"
#include "dtpp/runtime/planner_runtime.hpp"
#include "offline_records.hpp"

namespace dtpp {
namespace {

// What each robot's library and runtime did (value hosting: synthesized only what it hosted).
struct RobotWork {
  int synthesized = 0;
  int from_worker = 0;
  RuntimeStatus status;
};

// prefetch_steps > 0: every robot's library synthesizes the coming tasks on a worker thread.
Records runDecentralized(const Models& m, std::uint64_t seed, int steps, double loss,
                         int* mismatches, int prefetch_steps = 0, int* from_worker = nullptr,
                         bool value_hosting = true, std::map<AgentId, RobotWork>* work = nullptr) {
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
        RuntimeOptions ro;
        ro.value_hosting = value_hosting;
        PlannerRuntime runtime(m.scenario, m.planning, m.execution, library, id, transport, link,
                               opt, ro);
        runtime.run(steps, [&](const RuntimeStepRecord& r) {
          std::lock_guard<std::mutex> lock(mutex);
          out[{r.t, r.robot}] = r;
        });
        std::lock_guard<std::mutex> lock(mutex);
        *mismatches += runtime.digestMismatches();
        if (from_worker) *from_worker += library.fromWorker();
        if (work) (*work)[id] = {library.synthesized(), library.fromWorker(), runtime.status()};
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
    expectSameDecision(key, team.at(key), ref);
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
  // Without value hosting every robot prefetches every task.
  const Models m(DTPP_SOURCE_DIR "/test/data/runtime/three_robots.yaml");
  int mismatches = 0, from_worker = 0;
  expectSame(runOffline(m, 9, 30),
             runDecentralized(m, 9, 30, 0.2, &mismatches, 3, &from_worker, false));
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(from_worker, 3 * 5) << "each robot took several policies from its worker";
}

// The robots that synthesized policies, and how many in all.
int synthesizedInAll(const std::map<AgentId, RobotWork>& work) {
  int n = 0;
  for (const auto& [id, w] : work) n += w.synthesized;
  return n;
}

TEST(ValueHosting, ReproducesTheOfflineLoopAndSynthesizesOnlyHostedTasks) {
  // Issue 16 item 4: each live task's host alone synthesizes it; the others use its table.
  const Models m(DTPP_SOURCE_DIR "/test/data/runtime/three_robots.yaml");
  const Records offline = runOffline(m, 9, 30);
  int mismatches = 0;
  std::map<AgentId, RobotWork> hosted, every;
  expectSame(offline, runDecentralized(m, 9, 30, 0.0, &mismatches, 0, nullptr, true, &hosted));
  expectSame(offline, runDecentralized(m, 9, 30, 0.0, &mismatches, 0, nullptr, false, &every));
  EXPECT_EQ(mismatches, 0);
  ASSERT_EQ(hosted.size(), 3u);
  int hosts = 0;
  for (const auto& [id, w] : hosted) {
    EXPECT_LE(w.synthesized, w.status.tasks_hosted) << "robot " << id;
    EXPECT_EQ(w.status.values_refused, 0) << "robot " << id;
    EXPECT_EQ(w.status.protocol_violations, 0) << "robot " << id;
    hosts += w.status.tasks_hosted > 0;
    // Without hosting, every robot synthesizes what the whole team needs.
    EXPECT_EQ(every.at(id).synthesized, every.begin()->second.synthesized);
    EXPECT_EQ(every.at(id).status.tasks_hosted, 0);
  }
  EXPECT_GE(hosts, 2) << "tasks spread over the members";
  EXPECT_LE(synthesizedInAll(hosted), every.begin()->second.synthesized + 1);
  EXPECT_GT(every.begin()->second.synthesized, 5);
  RecordProperty("synthesized_hosted_team", std::to_string(synthesizedInAll(hosted)));
  RecordProperty("synthesized_every_robot", std::to_string(synthesizedInAll(every)));
}

TEST(ValueHosting, ReproducesTheOfflineLoopUnderLossWithHostedPrefetch) {
  const Models m(DTPP_SOURCE_DIR "/test/data/runtime/three_robots.yaml");
  int mismatches = 0, from_worker = 0;
  std::map<AgentId, RobotWork> work;
  expectSame(runOffline(m, 9, 30),
             runDecentralized(m, 9, 30, 0.2, &mismatches, 3, &from_worker, true, &work));
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(from_worker, 5) << "the hosts took policies from their workers";
  for (const auto& [id, w] : work) {
    EXPECT_LE(w.from_worker, w.synthesized) << "robot " << id;
    EXPECT_LE(w.synthesized, w.status.tasks_hosted) << "robot " << id;
  }
}

}  // namespace
}  // namespace dtpp
