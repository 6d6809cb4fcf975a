// Tasks on the wire (issue 17): a task's uncertain goal candidates and secondary objective survive
// toLcmTask -> LCM bytes -> fromLcmTask, and checkTask rejects candidates the scenario does not
// have.

#include <gtest/gtest.h>

#include <vector>

#include "dtpp/comm/message_checks.hpp"
#include "dtpp/comm/message_codec.hpp"
#include "dtpp/core/scenario.hpp"
#include "dtpp/runtime/task_wire.hpp"

namespace dtpp {
namespace {

const char* kTeamScenario = DTPP_SOURCE_DIR "/test/data/runtime/uncertain_goals_team.yaml";

// Encodes and decodes `t` as the transports do.
dtpp_lcm::task_t throughBytes(const dtpp_lcm::task_t& t) {
  const std::vector<std::uint8_t> bytes = encodeMessage(t);
  EXPECT_FALSE(bytes.empty());
  dtpp_lcm::task_t out;
  EXPECT_EQ(decodeMessage(bytes.data(), bytes.size(), 1 << 16, &out), DecodeStatus::kOk);
  return out;
}

TEST(TaskWire, GoalCandidatesAndSecondaryRoundTrip) {
  TaskSpec k;
  k.id = 7;
  k.t0 = 3;
  k.tf = 30;
  k.goal = {{0, 6}};
  k.goal_candidates = {1, 0};
  k.reward = {0, 50};
  k.candidates = {2, 1};
  k.secondary = SecondaryObjective::kTime;
  const TaskSpec back = fromLcmTask(throughBytes(toLcmTask(k)));
  EXPECT_EQ(back.id, 7);
  EXPECT_EQ(back.t0, 3);
  EXPECT_EQ(back.tf, 30);
  EXPECT_EQ(back.goal, k.goal);
  EXPECT_EQ(back.goal_candidates, (std::vector<int>{0, 1}));  // sorted, like candidates
  EXPECT_EQ(back.reward, k.reward);
  EXPECT_EQ(back.candidates, (std::vector<AgentId>{1, 2}));
  EXPECT_EQ(back.secondary, SecondaryObjective::kTime);
  k.secondary = SecondaryObjective::kMoves;
  k.goal_candidates.clear();
  const TaskSpec plain = fromLcmTask(throughBytes(toLcmTask(k)));
  EXPECT_EQ(plain.secondary, SecondaryObjective::kMoves);
  EXPECT_TRUE(plain.goal_candidates.empty());
}

TEST(TaskWire, EveryScenarioTaskSurvivesTheWireAndItsChecks) {
  const Scenario sc = loadScenario(kTeamScenario);
  ASSERT_EQ(sc.tasks.size(), 2u);
  for (const TaskSpec& k : sc.tasks) {
    const dtpp_lcm::task_t wire = throughBytes(toLcmTask(k));
    MessageLimits lim;
    lim.num_goal_candidates = sc.world.numGoalCandidates();
    EXPECT_EQ(checkTask(wire, lim), nullptr) << "task " << k.id;
    const TaskSpec back = fromLcmTask(wire);
    EXPECT_EQ(checkTask(back, sc), nullptr) << "task " << k.id;
    EXPECT_EQ(back.goal, k.goal);
    EXPECT_EQ(back.goal_candidates, k.goal_candidates);
    EXPECT_EQ(back.secondary, k.secondary);
  }
  EXPECT_EQ(sc.tasks[0].goal_candidates, (std::vector<int>{0, 1}));
  EXPECT_TRUE(sc.tasks[0].goal.empty());  // a goal of candidates only is a valid task
}

TEST(TaskWire, CheckTaskRejectsUnknownOrRepeatedGoalCandidates) {
  const Scenario sc = loadScenario(kTeamScenario);
  TaskSpec k = sc.tasks[0];
  k.goal_candidates = {0, 2};
  EXPECT_STREQ(checkTask(k, sc), "task goal candidate is not one of the scenario's");
  k.goal_candidates = {-1};
  EXPECT_STREQ(checkTask(k, sc), "task goal candidate is not one of the scenario's");
  k.goal_candidates = {1, 1};
  EXPECT_STREQ(checkTask(k, sc), "task goal candidate repeated");
  k.goal_candidates.clear();
  EXPECT_STREQ(checkTask(k, sc), "task goal set is empty");
  k.goal_candidates = {0};
  k.goal = {{2, 2}};  // candidate 0's cell: a cell is a certain goal or a candidate, not both
  EXPECT_STREQ(checkTask(k, sc), "task goal cell is also a goal candidate");
}

}  // namespace
}  // namespace dtpp
