// LcmTransport over LCM's in-process memq:// provider (no network needed): raw subscriptions,
// the queue capacity above LCM's default of 30, malformed buffers, and the configuration errors.
// The real UDP multicast path is in lcm_udp_test.cpp (private network namespace only).

#include <gtest/gtest.h>

#include "dtpp/comm/fuzz.hpp"
#include "dtpp/comm/lcm_transport.hpp"
#include "dtpp/comm/transport_error.hpp"
#include "dtpp/core/error.hpp"

namespace dtpp {
namespace {

using std::chrono::milliseconds;

TransportConfig config(AgentId self, int capacity = 1024) {
  TransportConfig c;
  c.team = 5;
  c.self_id = self;
  c.limits.agents = {1, 2};
  c.queue_capacity = capacity;
  return c;
}

LcmTransportOptions memq() {
  LcmTransportOptions o;
  o.url = "memq://";
  return o;
}

// Encoded heartbeat from robot `sender` (memq has one instance, so peers are simulated).
std::vector<std::uint8_t> peerHeartbeat(AgentId sender, int step) {
  dtpp_lcm::heartbeat_t h{};
  h.header = makeHeader(config(sender), sender, step);
  h.step = step;
  return encodeMessage(h);
}

TEST(LcmTransport, MemqDeliversPeerMessagesAndIgnoresOwn) {
  LcmTransport t(config(1), memq());
  std::vector<int> steps;
  t.subscribe<dtpp_lcm::heartbeat_t>(
      [&](const dtpp_lcm::heartbeat_t& m) { steps.push_back(m.step); });
  dtpp_lcm::heartbeat_t own{};
  own.step = 3;
  ASSERT_EQ(t.publish(own), PublishStatus::kSent);
  const auto peer = peerHeartbeat(2, 4);
  ASSERT_EQ(t.publishRaw(TeamChannel::kHeartbeat, peer.data(), peer.size()), PublishStatus::kSent);
  EXPECT_TRUE(t.spinUntil([&] { return !steps.empty(); }, milliseconds(2000)));
  t.poll(milliseconds(0));
  EXPECT_EQ(steps, (std::vector<int>{4}));
  EXPECT_EQ(t.stats()[TeamChannel::kHeartbeat].ignored_own, 1u);
  EXPECT_EQ(t.selfTestTime().count(), 0);  // no self-test on memq
  EXPECT_EQ(t.effectiveUrl(), "memq://");  // recv_buf_size is udpm only
}

// 500 messages published before the first poll all arrive, in order. (memq:// in LCM 1.3.1 does
// not apply the subscription queue capacity; lcm_udp_test shows the capacity over udpm.)
TEST(LcmTransport, BurstBeforePollingArrivesInOrder) {
  LcmTransport t(config(1), memq());
  std::vector<int> steps;
  t.subscribe<dtpp_lcm::heartbeat_t>(
      [&](const dtpp_lcm::heartbeat_t& m) { steps.push_back(m.step); });
  for (int i = 0; i < 500; ++i) {
    const auto b = peerHeartbeat(2, i);
    t.publishRaw(TeamChannel::kHeartbeat, b.data(), b.size());
  }
  while (t.poll(milliseconds(0)).status == PollStatus::kMessages) {
  }
  ASSERT_EQ(steps.size(), 500u);
  for (int i = 0; i < 500; ++i) EXPECT_EQ(steps[i], i);
  EXPECT_EQ(t.stats()[TeamChannel::kHeartbeat].sequence_gaps, 0u);
}

TEST(LcmTransport, MalformedBuffersAreCountedAndDropped) {
  LcmTransport t(config(1), memq());
  int got = 0;
  t.subscribe<dtpp_lcm::heartbeat_t>([&](const dtpp_lcm::heartbeat_t&) { ++got; });
  auto b = peerHeartbeat(2, 1);
  b.resize(b.size() - 3);
  t.publishRaw(TeamChannel::kHeartbeat, b.data(), b.size());
  t.publishRaw(TeamChannel::kHeartbeat, b.data(), 0);
  while (t.poll(milliseconds(0)).status == PollStatus::kMessages) {
  }
  EXPECT_EQ(got, 0);
  EXPECT_EQ(t.stats()[TeamChannel::kHeartbeat].dropped_malformed, 2u);
}

TEST(LcmTransport, BadUrlIsAnInputError) {
  LcmTransportOptions o;
  o.url = "udpm://127.0.0.1:7667";
  EXPECT_THROW(LcmTransport(config(1), o), InputError);
  o.url = "file:///tmp/log";
  EXPECT_THROW(LcmTransport(config(1), o), InputError);
  o = memq();
  o.recv_buf_size = -1;
  EXPECT_THROW(LcmTransport(config(1), o), InputError);
}

TEST(LcmTransport, DefaultsAreTheDocumentedOnes) {
  const LcmTransportOptions o;
  EXPECT_EQ(o.url, "udpm://239.255.76.67:7667?ttl=0");
  EXPECT_TRUE(o.check_route);
  EXPECT_GT(o.self_test_timeout_ms, 0);
  EXPECT_EQ(o.recv_buf_size, 2 << 20);
  EXPECT_GT(TransportConfig{}.queue_capacity, 30);
}

}  // namespace
}  // namespace dtpp
