// Determinism: the same scenario and seed give byte-identical traces (as dtpp_run writes them),
// whether the policy library is fresh, shared with earlier episodes, or warmed up in another
// order; different seeds give different episodes.

#include <gtest/gtest.h>

#include "loop_test_support.hpp"

namespace dtpp {
namespace {

using test::LoopSetup;
using test::scenarioPath;

std::string dump(const test::Episode& e) {
  return test::traceText(e, true);
}

TEST(Determinism, SameSeedSameTrace) {
  for (const std::string file :
       {"turtlebot_experiment.yaml", "segway_task_emergence.yaml", "two_robot_one_task.yaml"}) {
    SCOPED_TRACE(file);
    LoopSetup a(loadScenario(scenarioPath(file)));
    LoopSetup b(loadScenario(scenarioPath(file)));
    for (std::uint64_t seed : {1ULL, 2ULL, 1234567ULL}) {
      const std::string first = dump(test::runEpisode(a, a.options(seed), 60));
      EXPECT_EQ(first, dump(test::runEpisode(a, a.options(seed), 60))) << "shared library";
      EXPECT_EQ(first, dump(test::runEpisode(b, b.options(seed), 60))) << "second setup";
    }
  }
}

TEST(Determinism, PoliciesDoNotDependOnRequestOrder) {
  // A library warmed up with every goal at the longest horizon gives the same decisions as one
  // that synthesizes lazily (and re-synthesizes when a longer horizon comes).
  LoopSetup lazy(loadScenario(scenarioPath("turtlebot_experiment.yaml")));
  LoopSetup warm(loadScenario(scenarioPath("turtlebot_experiment.yaml")));
  warm.warmLibrary();
  const int synthesized = warm.library.synthesized();
  for (std::uint64_t seed = 1; seed <= 5; ++seed)
    EXPECT_EQ(dump(test::runEpisode(lazy, lazy.options(seed), 100)),
              dump(test::runEpisode(warm, warm.options(seed), 100)))
        << "seed " << seed;
  EXPECT_EQ(warm.library.synthesized(), synthesized) << "a warm library never re-synthesizes";
  EXPECT_GT(lazy.library.synthesized(), 0);
}

TEST(Determinism, DenseSettingAndAllocators) {
  LoopSetup a(loadScenario(scenarioPath("dense_8_robots.yaml")));
  for (AllocatorKind k : {AllocatorKind::kMaxSum, AllocatorKind::kGreedy}) {
    const std::string first = dump(test::runEpisode(a, a.options(3, k), 25));
    EXPECT_EQ(first, dump(test::runEpisode(a, a.options(3, k), 25))) << toString(k);
  }
  const std::string no_lr =
      dump(test::runEpisode(a, a.options(3, AllocatorKind::kMaxSum, false), 25));
  EXPECT_EQ(no_lr, dump(test::runEpisode(a, a.options(3, AllocatorKind::kMaxSum, false), 25)));
}

TEST(Determinism, DifferentSeedsDiffer) {
  LoopSetup a(loadScenario(scenarioPath("turtlebot_experiment.yaml")));
  const std::string one = dump(test::runEpisode(a, a.options(1), 60));
  EXPECT_NE(one, dump(test::runEpisode(a, a.options(2), 60)));
}

}  // namespace
}  // namespace dtpp
