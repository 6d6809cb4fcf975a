// Zero collisions of either kind (two robots in one cell; two robots exchanging cells) over 1000
// seeded 100-step episodes of the turtlebot experiment with local resolution, and collisions
// without it on the same seeds (the ones the resolution prevents).

#include <gtest/gtest.h>

#include "loop_test_support.hpp"

namespace dtpp {
namespace {

using test::LoopSetup;
using test::scenarioPath;

TEST(CollisionsTurtlebot, NoneOverAThousandEpisodes) {
  LoopSetup setup(loadScenario(scenarioPath("turtlebot_experiment.yaml")));
  setup.warmLibrary();
  long vertex = 0, swap = 0, steps = 0, inconsistent = 0;
  double pure = 0.0;
  for (std::uint64_t seed = 1; seed <= 1000; ++seed) {
    ClosedLoop loop(setup.scenario, setup.planning, setup.execution, setup.library,
                    setup.options(seed));
    const EpisodeSummary s =
        loop.run(100, [&](const TraceStep& r) { inconsistent += !r.belief_consistent; });
    vertex += s.vertex_collisions;
    swap += s.swap_collisions;
    steps += s.steps;
    pure += s.pure_reward;
  }
  EXPECT_EQ(steps, 100000);
  EXPECT_EQ(vertex, 0);
  EXPECT_EQ(swap, 0);
  EXPECT_EQ(inconsistent, 0);
  EXPECT_GT(pure / 1000, 100.0);  // the team does work: not a vacuous all-idle run
  RecordProperty("mean_pure_reward", std::to_string(pure / 1000));
}

TEST(CollisionsTurtlebot, HappenWithoutLocalResolution) {
  LoopSetup setup(loadScenario(scenarioPath("turtlebot_experiment.yaml")));
  setup.warmLibrary();
  long vertex = 0, swap = 0, episodes_with = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const test::Episode e =
        test::runEpisode(setup, setup.options(seed, AllocatorKind::kMaxSum, false), 100);
    vertex += e.summary.vertex_collisions;
    swap += e.summary.swap_collisions;
    episodes_with += e.summary.vertex_collisions + e.summary.swap_collisions > 0;
  }
  EXPECT_GT(vertex, 0);
  EXPECT_GT(episodes_with, 20);
  RecordProperty("vertex", std::to_string(vertex));
  RecordProperty("swap", std::to_string(swap));
}

}  // namespace
}  // namespace dtpp
