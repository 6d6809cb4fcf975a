// TeamWire: every domain message survives the LCM edge, and the four meanings of ack_t (ready,
// task ack, transfer ack, resend request) arrive as four different messages.

#include "dtpp/runtime/team_wire.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "dtpp/comm/fuzz.hpp"
#include "dtpp/comm/message_checks.hpp"
#include "dtpp/comm/message_codec.hpp"
#include "protocol_parts.hpp"

namespace dtpp {
namespace {

struct Received {
  std::vector<ReadyMessage> readys;
  std::vector<TaskAck> task_acks;
  std::vector<TransferAck> transfer_acks;
  std::vector<ResendRequest> resends;
  std::vector<BarrierMessage> barriers;
};

TEST(TeamWire, AckMeaningsArriveApart) {
  auto bus = std::make_shared<MemoryBus>();
  const std::vector<AgentId> agents{1, 2, 3};
  MemoryTransport a(bus, test::RobotParts::config(1, agents));
  MemoryTransport b(bus, test::RobotParts::config(2, agents));
  TeamWire wa(a, 1), wb(b, 2);
  Received got;
  TeamHandlers h;
  h.ready = [&](const Peer& p, const ReadyMessage& m) {
    EXPECT_EQ(p.id, 1);
    got.readys.push_back(m);
  };
  h.task_ack = [&](const Peer&, const TaskAck& m) { got.task_acks.push_back(m); };
  h.transfer_ack = [&](const Peer&, const TransferAck& m) { got.transfer_acks.push_back(m); };
  h.resend = [&](const Peer&, const ResendRequest& m) { got.resends.push_back(m); };
  h.barrier = [&](const Peer&, const BarrierMessage& m) { got.barriers.push_back(m); };
  wb.subscribe(h);

  wa.publish(ReadyMessage{4, 1, std::nullopt});
  wa.publish(ReadyMessage{5, 1, AgentId{3}});
  wa.publish(TaskAck{6, 2, 17});
  wa.publish(TaskAck{6, 3, 18});  // to robot 3: not for b
  wa.publish(TransferAck{7, 2});
  wa.publish(ResendRequest{TeamChannel::kMaxSum, 2, 8, 5});
  BarrierMessage bm = test::barrierOf(1, 9, {1, 2});
  bm.action = 3;
  bm.observation = 2;
  bm.task_digest = -5;
  bm.state_digest = 123456789012345;
  wa.publish(bm);
  ASSERT_TRUE(b.spinUntil([&] { return !got.barriers.empty(); }, std::chrono::seconds(5)));

  ASSERT_EQ(got.readys.size(), 2u);
  EXPECT_EQ(got.readys[0].step, 4);
  EXPECT_EQ(got.readys[0].admitted, std::nullopt);
  EXPECT_EQ(got.readys[1].admitted, std::optional<AgentId>(3));
  ASSERT_EQ(got.task_acks.size(), 1u);
  EXPECT_EQ(got.task_acks[0].task, 17);
  EXPECT_EQ(got.task_acks[0].step, 6);
  ASSERT_EQ(got.transfer_acks.size(), 1u);
  EXPECT_EQ(got.transfer_acks[0].step, 7);
  ASSERT_EQ(got.resends.size(), 1u);
  EXPECT_EQ(got.resends[0].channel, TeamChannel::kMaxSum);
  EXPECT_EQ(got.resends[0].round, 5);
  const BarrierMessage& r = got.barriers[0];
  EXPECT_EQ(r.sender, 1);
  EXPECT_EQ(r.cell, (Cell{1, 0}));
  EXPECT_EQ(r.action, 3);
  EXPECT_EQ(r.observation, 2);
  EXPECT_EQ(r.task_digest, -5);
  EXPECT_EQ(r.state_digest, 123456789012345);
  EXPECT_EQ(r.members, (std::vector<AgentId>{1, 2}));
}

// Heartbeats keep their phase and cell; a state transfer part reaches only its receiver, with
// the sender filled from the header.
TEST(TeamWire, HeartbeatsAndTransferPartsArrive) {
  auto bus = std::make_shared<MemoryBus>();
  const std::vector<AgentId> agents{1, 2, 3};
  MemoryTransport a(bus, test::RobotParts::config(1, agents));
  MemoryTransport b(bus, test::RobotParts::config(2, agents));
  TeamWire wa(a, 1), wb(b, 2);
  std::vector<HeartbeatMessage> beats;
  std::vector<StateTransferPart> parts;
  TeamHandlers h;
  h.heartbeat = [&](const Peer&, const HeartbeatMessage& m) { beats.push_back(m); };
  h.transfer = [&](const Peer&, const StateTransferPart& m) { parts.push_back(m); };
  wb.subscribe(h);
  StateTransferPart other;
  other.receiver = 3;
  other.step = 4;
  wa.publish(other);
  StateTransferPart supplement;
  supplement.receiver = 2;
  supplement.step = 4;
  supplement.index = 2;
  supplement.facts = {{1, {0, 0}, TaskId{5}}, {3, {2, 1}, std::nullopt}};
  TaskSpec task;
  task.id = 5;
  task.t0 = 0;
  task.tf = 10;
  task.goal = {{0, 0}};
  task.reward = {1.0};
  supplement.tasks = {task};  // the task its arrival names
  wa.publish(supplement);
  wa.publish(HeartbeatMessage{4, RobotPhase::kResolution, {2, 3}});
  ASSERT_TRUE(b.spinUntil([&] { return !beats.empty(); }, std::chrono::seconds(5)));
  EXPECT_EQ(beats[0].phase, RobotPhase::kResolution);
  EXPECT_EQ(beats[0].cell, (Cell{2, 3}));
  ASSERT_EQ(parts.size(), 1u);
  EXPECT_EQ(parts[0].sender, 1);
  EXPECT_EQ(parts[0].index, 2);
  ASSERT_EQ(parts[0].facts.size(), 2u);
  EXPECT_EQ(parts[0].facts[0].arrived_at, std::optional<TaskId>(5));
  EXPECT_EQ(parts[0].facts[1].robot, 3);
  EXPECT_EQ(parts[0].facts[1].cell, (Cell{2, 1}));
  EXPECT_EQ(parts[0].facts[1].arrived_at, std::nullopt);
  EXPECT_TRUE(parts[0].robots.empty());
}

// Value hosting: a task's values arrive with the host as sender and the doubles bit for bit;
// hostile values messages (valid header, bad content) are dropped and counted on VALUES, never
// delivered.
TEST(TeamWire, TaskValuesArriveExactlyAndBadOnesAreDroppedAndCounted) {
  auto bus = std::make_shared<MemoryBus>();
  const std::vector<AgentId> agents{1, 2, 3};
  TransportConfig ca = test::RobotParts::config(1, agents),
                  cb = test::RobotParts::config(2, agents);
  cb.limits.num_states = 50;
  MemoryTransport a(bus, ca);
  MemoryTransport b(bus, cb);
  TeamWire wa(a, 1), wb(b, 2);
  std::vector<TaskValuesMessage> got;
  TeamHandlers h;
  h.values = [&](const Peer& p, const TaskValuesMessage& m) {
    EXPECT_EQ(p.id, 1);
    got.push_back(m);
  };
  wb.subscribe(h);

  // Hostile: each a valid task_values_t but for one field, under robot 3's valid header.
  auto bad = [&](std::int64_t seq, const std::function<void(dtpp_lcm::task_values_t&)>& f) {
    dtpp_lcm::task_values_t v{};
    v.header = makeHeader(ca, 3, seq);
    v.step = 4;
    v.task = 2;
    v.steps_to_go = {3, 3};
    v.states = {1, 7};
    v.reach = {0.5, 0.75};
    v.value = {-1.0, -2.0};
    v.actions = {1, 4};
    normalizeCounts(v);
    f(v);
    const std::vector<std::uint8_t> bytes = encodeMessage(v);
    ASSERT_FALSE(bytes.empty());
    a.publishRaw(TeamChannel::kValues, bytes.data(), bytes.size());
  };
  const std::vector<std::function<void(dtpp_lcm::task_values_t&)>> attacks{
      [](auto& v) { v.reach[0] = 1.5; },
      [](auto& v) { v.value[1] = 0.5; },
      [](auto& v) { v.value[0] = std::numeric_limits<double>::quiet_NaN(); },
      [](auto& v) { v.states[1] = 50; },
      [](auto& v) { v.states[1] = 1; },  // repeated point
      [](auto& v) { v.actions[0] = 9; },
      [](auto& v) { v.steps_to_go[0] = -1; },
      [](auto& v) { v.task = -3; }};
  std::int64_t seq = 0;
  for (const auto& attack : attacks) bad(seq++, attack);

  const double third = 1.0 / 3.0;
  TaskValuesMessage m{6, 1, 11, -42, 987654321, {}};
  m.entries = {{4, 2, {third, -7.125, 3}}, {4, 9, {1.0, 0.0, 4}}, {6, 0, {0.0, -1e-17, 0}}};
  wa.publish(m);
  ASSERT_TRUE(b.spinUntil([&] { return !got.empty(); }, std::chrono::seconds(5)));
  ASSERT_EQ(got.size(), 1u);
  const TaskValuesMessage& r = got[0];
  EXPECT_EQ(r.step, 6);
  EXPECT_EQ(r.host, 1);
  EXPECT_EQ(r.task, 11);
  EXPECT_EQ(r.task_digest, -42);
  EXPECT_EQ(r.state_digest, 987654321);
  ASSERT_EQ(r.entries.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(r.entries[i].steps_to_go, m.entries[i].steps_to_go);
    EXPECT_EQ(r.entries[i].state, m.entries[i].state);
    EXPECT_EQ(r.entries[i].value.reach_probability, m.entries[i].value.reach_probability);
    EXPECT_EQ(r.entries[i].value.value_cost, m.entries[i].value.value_cost);
    EXPECT_EQ(r.entries[i].value.action, m.entries[i].value.action);
  }
  const ChannelCounters& c = b.stats().channels[channelIndex(TeamChannel::kValues)];
  EXPECT_EQ(c.dropped_out_of_range + c.dropped_malformed, attacks.size());
  EXPECT_EQ(c.received, 1u);
}

}  // namespace
}  // namespace dtpp
