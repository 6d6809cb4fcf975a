// State transfer: the parts rebuild exactly the sender's state (digests, belief bits, cells,
// departed robots, arrivals, the task generator's position) only once every part is in, and the
// rebuilt state then evolves bit-identically to the original.

#include <gtest/gtest.h>

#include <random>

#include "dtpp/comm/message_checks.hpp"
#include "dtpp/core/task_synthesis.hpp"
#include "dtpp/runtime/state_transfer.hpp"
#include "dtpp/runtime/team_wire.hpp"

namespace dtpp {
namespace {

struct Fixture {
  Scenario scenario = loadScenario(DTPP_SOURCE_DIR "/test/data/runtime/three_robots.yaml");
  Momdp planning = buildGridMomdp(scenario.world, scenario.model);
  Momdp execution = buildGridMomdp(scenario.world, [&] {
    GridModelParams p = scenario.model;
    p.move_failure_probability = 0.0;
    return p;
  }());
  PolicyLibrary library{planning, scenario.world, synthesisOptions(scenario.planner)};
};

RobotStepInput alive(ActionId a, Cell to, ObsId o) {
  RobotStepInput in;
  in.kind = RobotStepInput::Kind::kAlive;
  in.action = a;
  in.cell = to;
  in.observation = o;
  return in;
}

// Robot 3 leaves at step 3 with two possible cells.
std::map<AgentId, RobotStepInput> inputsAt(const RuntimeTeamState& s, int k) {
  using namespace grid_action;
  std::map<AgentId, RobotStepInput> in;
  const Cell c1 = s.cells().at(1), c2 = s.cells().at(2), c3 = s.cells().at(3);
  // Robot 1: [0, 4] S S E E E to the goal [3, 2] of task 1, then stays; robot 2 shuttles.
  const ActionId a1 = k < 2 ? kSouth : k < 5 ? kEast : kIdle;
  in[1] = alive(a1, actionTarget(c1, a1), k % 2);
  const ActionId a2 = k % 2 == 0 ? kEast : kWest;
  in[2] = alive(a2, actionTarget(c2, a2), 0);
  if (s.alive().count(3) && k == 3) {
    in[3].kind = RobotStepInput::Kind::kLeft;
    in[3].possible = {c3, actionTarget(c3, kNorth)};
  } else if (s.alive().count(3)) {
    in[3] = alive(kIdle, c3, 0);
  } else {
    in[3] = RobotStepInput{};  // gone: unchanged
  }
  return in;
}

TEST(StateTransfer, RebuildsTheStateOnlyWhenComplete) {
  Fixture f;
  RuntimeTeamState original(f.scenario, f.execution, f.library, 9, true);
  original.begin();
  for (int k = 0; k < 6; ++k) original.apply(inputsAt(original, k));
  ASSERT_EQ(original.departed().size(), 1u);
  bool any_arrival = false;
  for (const auto& [id, a] : original.book().tasks())
    any_arrival = any_arrival || !a.arrived.empty();
  ASSERT_TRUE(any_arrival) << "the fixture should produce an arrival";
  const Assignment assignment{{1, 1}, {2, std::nullopt}};
  auto parts = encodeStateTransfer(original, assignment, 3);
  ASSERT_GE(parts.size(), 3u);  // main, arrivals, departure, second cell
  std::mt19937_64 rng(3);
  std::shuffle(parts.begin(), parts.end(), rng);

  RuntimeTeamState joiner(f.scenario, f.execution, f.library, 9, true);
  StateTransferAssembler assembler;
  Assignment got;
  for (size_t i = 0; i < parts.size(); ++i) {
    parts[i].sender = 1;
    EXPECT_FALSE(assembler.tryRestore(joiner, got)) << "complete after " << i << " parts";
    EXPECT_TRUE(assembler.add(parts[i]));
    EXPECT_FALSE(assembler.add(parts[i]));  // a repeat is not new
  }
  ASSERT_TRUE(assembler.tryRestore(joiner, got));
  EXPECT_EQ(assembler.step(), original.time() + 1);
  EXPECT_EQ(joiner.taskDigest(), original.taskDigest());
  EXPECT_EQ(joiner.stateDigest(), original.stateDigest());
  EXPECT_EQ(joiner.departed(), original.departed());
  const Assignment every_robot{{1, 1}, {2, std::nullopt}, {3, std::nullopt}};
  EXPECT_EQ(got, every_robot);  // robots without an entry come back as uncommitted
  for (int e = 0; e < original.belief().size(); ++e)
    EXPECT_EQ(joiner.belief()[e], original.belief()[e]);
  // Same future: tasks generated later, payouts and belief updates match bit for bit.
  for (int k = 6; k < 30; ++k) {
    const auto in = inputsAt(original, k);
    original.apply(in);
    joiner.apply(in);
    ASSERT_EQ(joiner.taskDigest(), original.taskDigest()) << "step " << k;
    ASSERT_EQ(joiner.stateDigest(), original.stateDigest()) << "step " << k;
  }
}

TEST(StateTransfer, RejectsATamperedPart) {
  Fixture f;
  RuntimeTeamState original(f.scenario, f.execution, f.library, 9, true);
  original.begin();
  for (int k = 0; k < 4; ++k) original.apply(inputsAt(original, k));
  auto parts = encodeStateTransfer(original, {}, 3);
  parts[0].belief[0] += 1e-12;  // digests no longer reproduced
  RuntimeTeamState joiner(f.scenario, f.execution, f.library, 9, true);
  StateTransferAssembler assembler;
  for (auto& p : parts) assembler.add(p);
  Assignment got;
  EXPECT_FALSE(assembler.tryRestore(joiner, got));
  EXPECT_EQ(joiner.time(), 0);
}

std::vector<std::uint8_t> bytesOf(dtpp_lcm::state_transfer_t m) {
  normalizeCounts(m);
  std::vector<std::uint8_t> buf(static_cast<std::size_t>(m.getEncodedSize()));
  m.encode(buf.data(), 0, static_cast<int>(buf.size()));
  return buf;
}

// The parts as they travel in state_transfer_t (team_wire): re-encoding a received part gives the
// same bytes, and the received parts rebuild the state as the domain parts do.
TEST(StateTransfer, PartsSurviveTheWire) {
  Fixture f;
  RuntimeTeamState original(f.scenario, f.execution, f.library, 9, true);
  original.begin();
  for (int k = 0; k < 6; ++k) original.apply(inputsAt(original, k));
  const Assignment assignment{{1, 1}, {2, std::nullopt}};
  const auto parts = encodeStateTransfer(original, assignment, 3);
  ASSERT_GE(parts.size(), 3u);
  RuntimeTeamState joiner(f.scenario, f.execution, f.library, 9, true);
  StateTransferAssembler assembler;
  for (const auto& p : parts) {
    dtpp_lcm::state_transfer_t wire = toWire(p);
    wire.header.sender = 2;
    const StateTransferPart back = fromWire(wire);
    EXPECT_EQ(back.sender, 2);
    EXPECT_EQ(back.index, p.index);
    EXPECT_EQ(back.facts.size(), p.facts.size());
    EXPECT_EQ(back.robots.size(), p.robots.size());
    dtpp_lcm::state_transfer_t again = toWire(back);
    again.header = wire.header;
    EXPECT_EQ(bytesOf(again), bytesOf(wire)) << "part " << p.index;
    EXPECT_TRUE(assembler.add(back));
  }
  Assignment got;
  ASSERT_TRUE(assembler.tryRestore(joiner, got));
  EXPECT_EQ(assembler.sender(), 2);
  EXPECT_EQ(joiner.taskDigest(), original.taskDigest());
  EXPECT_EQ(joiner.stateDigest(), original.stateDigest());
  EXPECT_EQ(joiner.departed(), original.departed());
}

}  // namespace
}  // namespace dtpp
