// The shipped scenario with an uncertain goal (scenarios/uncertain_goals.yaml): the robot checks
// the nearer candidate first, finds it empty and moves on to the real goal, where the task pays.

#include <gtest/gtest.h>

#include "loop_test_support.hpp"

namespace dtpp {
namespace {

using test::LoopSetup;
using test::scenarioPath;

TEST(UncertainGoals, ChecksTheNearerCandidateFirstAndMovesOn) {
  LoopSetup setup(loadScenario(scenarioPath("uncertain_goals.yaml")));
  ASSERT_EQ(setup.scenario.world.numGoalCandidates(), 2);
  ASSERT_EQ(setup.planning.numEnvs(), 16);  // 2 uncertain cells + 2 candidates
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const test::Episode e = test::runEpisode(setup, setup.options(seed), 30);
    int near_at = -1, far_at = -1;
    double paid = 0.0;
    std::vector<double> far_belief;
    for (const TraceStep& r : e.steps) {
      const Cell c = test::robot(r, 1).cell;
      if (c == Cell{2, 2} && near_at < 0) near_at = r.t;
      if (c == Cell{6, 6} && far_at < 0) far_at = r.t;
      for (const CollectedReward& p : r.rewards_collected) paid += p.reward;
    }
    EXPECT_EQ(near_at, 4) << seed;  // the shortest way to the near shelf
    EXPECT_GT(far_at, near_at) << seed;
    EXPECT_GE(far_at, near_at + 8) << seed;
    EXPECT_EQ(paid, 50.0) << seed;
  }
}

int arrivalAtFarShelf(Scenario s, SecondaryObjective secondary) {
  s.tasks[0].secondary = secondary;
  LoopSetup setup(std::move(s));
  const test::Episode e = test::runEpisode(setup, setup.options(1), 30);
  for (const TraceStep& r : e.steps)
    if (test::robot(r, 1).cell == Cell{6, 6}) return r.t;
  return -1;
}

TEST(UncertainGoals, TimeObjectiveArrivesNoLaterThanMoves) {
  const Scenario s = loadScenario(scenarioPath("uncertain_goals.yaml"));
  EXPECT_EQ(s.tasks[0].secondary, SecondaryObjective::kTime);
  const int timed = arrivalAtFarShelf(s, SecondaryObjective::kTime);
  const int moved = arrivalAtFarShelf(s, SecondaryObjective::kMoves);
  EXPECT_EQ(timed, 12);  // 4 to the near shelf, 8 on to the far one, no waiting
  EXPECT_GE(moved, timed);
}

TEST(UncertainGoals, AnEmptyCandidateDoesNotPay) {
  Scenario s = loadScenario(scenarioPath("uncertain_goals.yaml"));
  // Both shelves empty: the robot visits both (V_G was 0.75) and the task pays r_0 = 0.
  std::vector<GoalCandidate> c = {s.world.goalCandidate(0), s.world.goalCandidate(1)};
  c[1].truth = false;
  s.world.setGoalCandidates(c);
  LoopSetup setup(std::move(s));
  const test::Episode e = test::runEpisode(setup, setup.options(1), 30);
  bool visited_far = false;
  double paid = 0.0;
  for (const TraceStep& r : e.steps) {
    visited_far = visited_far || test::robot(r, 1).cell == Cell{6, 6};
    for (const CollectedReward& p : r.rewards_collected) paid += p.reward;
  }
  EXPECT_TRUE(visited_far);
  EXPECT_EQ(paid, 0.0);
}

}  // namespace
}  // namespace dtpp
