// Zero collisions of either kind over 1000 seeded episodes of the dense setting (8 robots, 10x10,
// 4 uncertain cells, 4 tasks alive) with local resolution, and collisions without it on the
// same seeds. To keep this binary under a minute the episodes are 30 steps (not 100) and the
// policies are synthesized with 16 PBVI belief points (the simplex corners, |E| = 16) instead of
// 64: local resolution's guarantee does not depend on the policies' quality, and 1000 x 30
// steps still put the robots in contact thousands of times (counted below).

#include <gtest/gtest.h>

#include "loop_test_support.hpp"

namespace dtpp {
namespace {

using test::LoopSetup;
using test::scenarioPath;

constexpr int kSteps = 30;

TEST(CollisionsDense, NoneOverAThousandEpisodesAndSomeWithoutResolution) {
  LoopSetup setup(loadScenario(scenarioPath("dense_8_robots.yaml")), 16);
  setup.warmLibrary();
  long vertex = 0, swap = 0, steps = 0, inconsistent = 0, resolved = 0, contacts = 0;
  for (std::uint64_t seed = 1; seed <= 1000; ++seed) {
    ClosedLoop loop(setup.scenario, setup.planning, setup.execution, setup.library,
                    setup.options(seed));
    const EpisodeSummary s = loop.run(kSteps, [&](const TraceStep& r) {
      inconsistent += !r.belief_consistent;
      resolved += loop.currentPlan().local_resolution_calls;
      for (const auto& comp : loop.currentPlan().components) contacts += comp.size() > 1;
    });
    vertex += s.vertex_collisions;
    swap += s.swap_collisions;
    steps += s.steps;
  }
  EXPECT_EQ(steps, 1000L * kSteps);
  EXPECT_EQ(vertex, 0);
  EXPECT_EQ(swap, 0);
  EXPECT_EQ(inconsistent, 0);
  EXPECT_GT(resolved, 5000);  // robots met often: the check is not vacuous
  RecordProperty("local_resolution_calls", std::to_string(resolved));
  RecordProperty("components_with_contact", std::to_string(contacts));

  // Without local resolution, on the first 200 of the same seeds: collisions happen.
  long vertex_off = 0, swap_off = 0, episodes_with = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const test::Episode e =
        test::runEpisode(setup, setup.options(seed, AllocatorKind::kMaxSum, false), kSteps);
    vertex_off += e.summary.vertex_collisions;
    swap_off += e.summary.swap_collisions;
    episodes_with += e.summary.vertex_collisions + e.summary.swap_collisions > 0;
  }
  EXPECT_GT(vertex_off, 0);
  EXPECT_GT(episodes_with, 100);
  RecordProperty("vertex_without_resolution", std::to_string(vertex_off));
  RecordProperty("swap_without_resolution", std::to_string(swap_off));
}

}  // namespace
}  // namespace dtpp
