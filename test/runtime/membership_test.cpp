// Membership and the message store on a test clock: time passes only in the polls, so timeouts
// of seconds take a few milliseconds and no test sleeps.

#include "dtpp/runtime/membership.hpp"

#include <gtest/gtest.h>

#include "protocol_parts.hpp"

namespace dtpp {
namespace {

using test::barrierOf;
using test::RobotParts;

const std::vector<AgentId> kAgents{1, 2, 3};

TEST(Membership, ASilentMemberIsGoneAfterTheTimeoutOfWaiting) {
  auto bus = std::make_shared<MemoryBus>();
  auto clock = std::make_shared<ManualRuntimeClock>(std::chrono::milliseconds(500));
  RobotParts one(bus, 1, kAgents, clock), two(bus, 2, kAgents, clock);
  one.subscribeStore();
  two.wire.publish(barrierOf(2, 0, {1, 2, 3}));
  one.store.pollOnce(0);
  EXPECT_FALSE(one.membership.gone(2));
  EXPECT_FALSE(one.membership.gone(3));  // never heard: startup_timeout (30 s)
  while (one.store.waited() <= 10.5) one.store.pollOnce(0);
  EXPECT_TRUE(one.membership.gone(2));  // heard once, then silent for member_timeout (10 s)
  EXPECT_FALSE(one.membership.gone(3));
  EXPECT_FALSE(one.membership.gone(1));  // never self
  while (one.store.waited() <= 30.5) one.store.pollOnce(0);
  EXPECT_TRUE(one.membership.gone(3));
}

TEST(Membership, TheBarrierAdoptsASmallerProposal) {
  auto bus = std::make_shared<MemoryBus>();
  auto clock = std::make_shared<ManualRuntimeClock>(std::chrono::milliseconds(1));
  RobotParts one(bus, 1, kAgents, clock), two(bus, 2, kAgents, clock);
  one.subscribeStore();
  two.wire.publish(barrierOf(2, 4, {1, 2}));  // 2 has found 3 gone
  auto result = one.membership.barrier(4, {1, 2, 3}, barrierOf(1, 4, {}));
  ASSERT_TRUE(std::holds_alternative<std::set<AgentId>>(result));
  EXPECT_EQ(std::get<std::set<AgentId>>(result), (std::set<AgentId>{1, 2}));
  EXPECT_EQ(one.store.barrier(4, 1)->members, (std::vector<AgentId>{1, 2}));  // republished
}

TEST(Membership, AProposalWithoutUsIsAnExclusionNotAnException) {
  auto bus = std::make_shared<MemoryBus>();
  auto clock = std::make_shared<ManualRuntimeClock>(std::chrono::milliseconds(1));
  RobotParts one(bus, 1, kAgents, clock), two(bus, 2, kAgents, clock);
  one.subscribeStore();
  two.wire.publish(barrierOf(2, 4, {2, 3}));
  auto result = one.membership.barrier(4, {1, 2, 3}, barrierOf(1, 4, {}));
  ASSERT_TRUE(std::holds_alternative<StepInterrupt>(result));
  EXPECT_EQ(std::get<StepInterrupt>(result).kind, StepInterrupt::Kind::kExcluded);
}

TEST(Membership, ASmallerProposalAfterTheBarrierRestartsTheStep) {
  auto bus = std::make_shared<MemoryBus>();
  auto clock = std::make_shared<ManualRuntimeClock>(std::chrono::milliseconds(1));
  RobotParts one(bus, 1, kAgents, clock), two(bus, 2, kAgents, clock);
  one.subscribeStore();
  const std::set<AgentId> v{1, 2, 3};
  one.store.put(barrierOf(1, 4, {1, 2, 3}));
  two.wire.publish(barrierOf(2, 4, {1, 2, 3}));
  one.store.pollOnce(0);
  EXPECT_EQ(one.membership.checkRestart(4, v, false), std::nullopt);
  EXPECT_TRUE(one.membership.inView(4, 2, v));
  two.wire.publish(barrierOf(2, 4, {1, 2}));
  one.store.pollOnce(0);
  const auto stop = one.membership.checkRestart(4, v, false);
  ASSERT_TRUE(stop.has_value());
  EXPECT_EQ(stop->kind, StepInterrupt::Kind::kRestart);
  EXPECT_EQ(stop->proposal, (std::set<AgentId>{1, 2}));
  EXPECT_FALSE(one.membership.inView(4, 2, v));
}

TEST(MessageStore, ANewProposalVoidsTheSendersMessagesOfTheStep) {
  auto bus = std::make_shared<MemoryBus>();
  auto clock = std::make_shared<ManualRuntimeClock>();
  RobotParts one(bus, 1, kAgents, clock);
  one.store.put(barrierOf(2, 4, {1, 2, 3}));
  one.store.put(ReadyMessage{4, 2, std::nullopt});
  one.store.put(ReadyMessage{4, 3, std::nullopt});
  one.store.put(barrierOf(2, 4, {1, 2, 3}));  // the same proposal again: nothing voided
  EXPECT_NE(one.store.ready(4, 2), nullptr);
  one.store.put(barrierOf(2, 4, {1, 2}));
  EXPECT_EQ(one.store.ready(4, 2), nullptr);
  EXPECT_NE(one.store.ready(4, 3), nullptr);
  one.store.forget(5);
  EXPECT_EQ(one.store.ready(4, 3), nullptr);
  EXPECT_EQ(one.store.barrier(4, 2), nullptr);
}

TEST(MessageStore, ARequestedMessageIsPublishedAgain) {
  auto bus = std::make_shared<MemoryBus>();
  auto clock =
      std::make_shared<ManualRuntimeClock>();  // still: no periodic re-send after the first
  RobotParts one(bus, 1, kAgents, clock), two(bus, 2, kAgents, clock);
  one.subscribeStore();
  two.subscribeStore();
  int sent = 0;
  two.store.send(TeamChannel::kAck, 4, kReadyRound, [&] {
    ++sent;
    two.wire.publish(ReadyMessage{4, 2, std::nullopt});
  });
  two.store.pollOnce(0);  // the first poll's periodic duties
  one.store.pollOnce(0);
  ASSERT_NE(one.store.ready(4, 2), nullptr);
  const int before = sent;
  one.store.request(TeamChannel::kAck, 2, 4, kReadyRound);
  two.store.pollOnce(0);
  EXPECT_EQ(sent, before + 1);
  one.store.request(TeamChannel::kAck, 2, 4, kBarrierRound);  // never sent: nothing to re-send
  one.store.request(TeamChannel::kAck, 3, 4, kReadyRound);    // addressed to robot 3
  two.store.pollOnce(0);
  EXPECT_EQ(sent, before + 1);
}

}  // namespace
}  // namespace dtpp
