// State transfer of tasks whose goal is uncertain (issue 17): a rejoining robot gets every task's
// goal candidates and secondary objective (through the wire struct), so its task set (digest) and its later decisions'
// inputs equal the sender's.

#include <gtest/gtest.h>

#include "dtpp/core/task_synthesis.hpp"
#include "dtpp/runtime/state_transfer.hpp"
#include "dtpp/runtime/team_wire.hpp"

namespace dtpp {
namespace {

TEST(StateTransferGoals, CarriesGoalCandidatesAndSecondary) {
  const Scenario scenario =
      loadScenario(DTPP_SOURCE_DIR "/test/data/runtime/uncertain_goals_team.yaml");
  const Momdp execution = buildGridMomdp(scenario.world, scenario.model);
  PolicyLibrary library{execution, scenario.world, synthesisOptions(scenario.planner)};
  RuntimeTeamState original(scenario, execution, library, 5, true);
  original.begin();
  for (int k = 0; k < 3; ++k) {
    std::map<AgentId, RobotStepInput> in;
    for (const auto& [id, cell] : original.cells()) {
      in[id].kind = RobotStepInput::Kind::kAlive;
      in[id].action = grid_action::kIdle;
      in[id].cell = cell;
      in[id].observation = 0;
    }
    original.apply(in);
  }
  auto parts = encodeStateTransfer(original, Assignment{{1, 2}, {2, 1}}, 2);
  RuntimeTeamState joiner(scenario, execution, library, 5, true);
  StateTransferAssembler assembler;
  Assignment got;
  for (const StateTransferPart& sent : parts) {
    // Through the LCM struct and back: the task conversion must carry candidates and objective.
    StateTransferPart p = fromWire(toWire(sent));
    p.sender = 1;
    EXPECT_TRUE(assembler.add(p));
  }
  ASSERT_TRUE(assembler.tryRestore(joiner, got));
  EXPECT_EQ(joiner.taskDigest(), original.taskDigest());
  EXPECT_EQ(joiner.stateDigest(), original.stateDigest());
  ASSERT_EQ(joiner.book().tasks().size(), 2u);
  const TaskSpec& uncertain = joiner.book().tasks().at(1).task;
  EXPECT_TRUE(uncertain.goal.empty());
  EXPECT_EQ(uncertain.goal_candidates, (std::vector<int>{0, 1}));
  EXPECT_EQ(uncertain.secondary, SecondaryObjective::kTime);
  const TaskSpec& certain = joiner.book().tasks().at(2).task;
  EXPECT_EQ(certain.goal, (std::vector<Cell>{{0, 6}}));
  EXPECT_TRUE(certain.goal_candidates.empty());
  EXPECT_EQ(certain.secondary, SecondaryObjective::kMoves);
}

}  // namespace
}  // namespace dtpp
