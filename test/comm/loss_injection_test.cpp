// Injected message loss (issue 6, item 5: "an injectable drop rate for tests"): the observed
// loss matches the configured rate within a stated binomial tolerance, is reproducible from the
// seed, respects the channel mask, and is independent per receiver as on a multicast network.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <set>

#include "dtpp/comm/memory_transport.hpp"

namespace dtpp {
namespace {

using std::chrono::milliseconds;

TransportConfig config(AgentId self) {
  TransportConfig c;
  c.team = 1;
  c.self_id = self;
  c.limits.agents = {1, 2, 3};
  c.queue_capacity = 100000;
  return c;
}

dtpp_lcm::heartbeat_t heartbeat(int step) {
  dtpp_lcm::heartbeat_t h{};
  h.step = step;
  return h;
}

// Received sequence numbers of `n` heartbeats sent by robot 1 to a receiver with `rx`.
std::set<std::int64_t> receivedSeqs(const TransportConfig& rx, int n) {
  auto bus = std::make_shared<MemoryBus>();
  MemoryTransport tx(bus, config(1)), r(bus, rx);
  std::set<std::int64_t> got;
  r.subscribe<dtpp_lcm::heartbeat_t>(
      [&](const dtpp_lcm::heartbeat_t& m) { got.insert(m.header.seq); });
  for (int i = 0; i < n; ++i) tx.publish(heartbeat(i));
  while (r.poll(milliseconds(0)).status == PollStatus::kMessages) {
  }
  return got;
}

// 5 standard deviations of a binomial proportion: a correct implementation fails this with
// probability below 1e-6 for a given seed (and the seeds are fixed, so the test is exact).
double tolerance(double p, int n) {
  return 5.0 * std::sqrt(p * (1.0 - p) / n);
}

TEST(LossInjection, ReceiveRateMatchesWithinFiveSigma) {
  constexpr int kN = 20000;
  for (const double p : {0.05, 0.2, 0.5}) {
    for (const std::uint64_t seed : {1u, 2u, 3u}) {
      TransportConfig rx = config(2);
      rx.loss.receive_drop_rate = p;
      rx.loss.seed = seed;
      const auto got = receivedSeqs(rx, kN);
      const double observed = 1.0 - static_cast<double>(got.size()) / kN;
      EXPECT_NEAR(observed, p, tolerance(p, kN)) << "p=" << p << " seed=" << seed;
    }
  }
}

TEST(LossInjection, SameSeedSameLossesOtherSeedOtherLosses) {
  TransportConfig rx = config(2);
  rx.loss.receive_drop_rate = 0.2;
  rx.loss.seed = 11;
  const auto a = receivedSeqs(rx, 2000);
  const auto b = receivedSeqs(rx, 2000);
  EXPECT_EQ(a, b);
  rx.loss.seed = 12;
  EXPECT_NE(a, receivedSeqs(rx, 2000));
}

TEST(LossInjection, ZeroAndOneAreExact) {
  TransportConfig rx = config(2);
  rx.loss.receive_drop_rate = 0.0;
  EXPECT_EQ(receivedSeqs(rx, 500).size(), 500u);
  rx.loss.receive_drop_rate = 1.0;
  EXPECT_TRUE(receivedSeqs(rx, 500).empty());
}

TEST(LossInjection, SendSideLossIsSeenByEveryReceiver) {
  constexpr int kN = 20000;
  constexpr double kP = 0.3;
  auto bus = std::make_shared<MemoryBus>();
  TransportConfig txc = config(1);
  txc.loss.send_drop_rate = kP;
  txc.loss.seed = 5;
  MemoryTransport tx(bus, txc), r2(bus, config(2)), r3(bus, config(3));
  std::set<std::int64_t> got2, got3;
  r2.subscribe<dtpp_lcm::heartbeat_t>([&](const auto& m) { got2.insert(m.header.seq); });
  r3.subscribe<dtpp_lcm::heartbeat_t>([&](const auto& m) { got3.insert(m.header.seq); });
  int dropped = 0;
  for (int i = 0; i < kN; ++i) {
    const PublishStatus s = tx.publish(heartbeat(i));
    ASSERT_TRUE(s == PublishStatus::kSent || s == PublishStatus::kDroppedInjected);
    dropped += s == PublishStatus::kDroppedInjected;
  }
  while (r2.poll(milliseconds(0)).status == PollStatus::kMessages) {
  }
  while (r3.poll(milliseconds(0)).status == PollStatus::kMessages) {
  }
  EXPECT_NEAR(static_cast<double>(dropped) / kN, kP, tolerance(kP, kN));
  EXPECT_EQ(got2, got3);  // everyone misses the same messages
  EXPECT_EQ(got2.size(), static_cast<std::size_t>(kN - dropped));
  EXPECT_EQ(tx.stats()[TeamChannel::kHeartbeat].send_dropped_injected,
            static_cast<std::uint64_t>(dropped));
  // Dropped messages still consumed sequence numbers, so receivers see them as gaps.
  const auto last_seq = static_cast<std::uint64_t>(*got2.rbegin());
  EXPECT_EQ(r2.stats()[TeamChannel::kHeartbeat].sequence_gaps,
            last_seq + 1 - got2.size() - static_cast<std::uint64_t>(*got2.begin()));
}

TEST(LossInjection, ReceiversLoseIndependently) {
  constexpr int kN = 20000;
  constexpr double kP = 0.2;
  auto bus = std::make_shared<MemoryBus>();
  TransportConfig c2 = config(2), c3 = config(3);
  c2.loss.receive_drop_rate = c3.loss.receive_drop_rate = kP;
  c2.loss.seed = 21;
  c3.loss.seed = 22;
  MemoryTransport tx(bus, config(1)), r2(bus, c2), r3(bus, c3);
  std::set<std::int64_t> got2, got3;
  r2.subscribe<dtpp_lcm::heartbeat_t>([&](const auto& m) { got2.insert(m.header.seq); });
  r3.subscribe<dtpp_lcm::heartbeat_t>([&](const auto& m) { got3.insert(m.header.seq); });
  for (int i = 0; i < kN; ++i) tx.publish(heartbeat(i));
  while (r2.poll(milliseconds(0)).status == PollStatus::kMessages) {
  }
  while (r3.poll(milliseconds(0)).status == PollStatus::kMessages) {
  }
  // Both lost: expected p^2 of the messages.
  int both = 0;
  for (int i = 0; i < kN; ++i) both += !got2.count(i) && !got3.count(i);
  EXPECT_NEAR(static_cast<double>(both) / kN, kP * kP, tolerance(kP * kP, kN));
}

TEST(LossInjection, ChannelMaskLimitsWhereLossApplies) {
  auto bus = std::make_shared<MemoryBus>();
  TransportConfig rx = config(2);
  rx.loss.receive_drop_rate = 1.0;
  rx.loss.channel_mask = 1u << channelIndex(TeamChannel::kMaxSum);
  MemoryTransport tx(bus, config(1)), r(bus, rx);
  int beats = 0, batches = 0;
  r.subscribe<dtpp_lcm::heartbeat_t>([&](const auto&) { ++beats; });
  r.subscribe<dtpp_lcm::maxsum_batch_t>([&](const auto&) { ++batches; });
  for (int i = 0; i < 50; ++i) {
    tx.publish(heartbeat(i));
    tx.publish(dtpp_lcm::maxsum_batch_t{});
  }
  while (r.poll(milliseconds(0)).status == PollStatus::kMessages) {
  }
  EXPECT_EQ(beats, 50);
  EXPECT_EQ(batches, 0);
  EXPECT_EQ(r.stats()[TeamChannel::kMaxSum].dropped_injected, 50u);
}

}  // namespace
}  // namespace dtpp
