// Fuzz (issue 6: "a fuzz test throws random and mutated bytes at every channel and every node
// survives"): many random, mutated and re-typed buffers on every channel, over MemoryTransport
// and LCM memq://. The transport must not crash, must account for every buffer, must only hand
// handlers messages that pass the range checks, and must keep working afterwards.
// Run it under -DDTPP_SANITIZE=ON as well: the decoder must not read out of bounds.

#include <gtest/gtest.h>

#include <memory>
#include <random>

#include "dtpp/comm/fuzz.hpp"
#include "dtpp/comm/lcm_transport.hpp"
#include "dtpp/comm/memory_transport.hpp"

namespace dtpp {
namespace {

using std::chrono::milliseconds;

TransportConfig config(AgentId self) {
  TransportConfig c;
  c.team = 2;
  c.self_id = self;
  c.incarnation = 9;
  c.fingerprint = 77;
  c.limits.agents = {1, 2, 3, 4, 5};
  c.limits.grid_width = 12;
  c.limits.grid_height = 9;
  c.limits.num_observations = 16;
  c.queue_capacity = 1 << 20;
  return c;
}

struct FuzzTally {
  std::uint64_t valid_sent = 0;  // untouched valid buffers: must all be delivered
  std::uint64_t delivered = 0;   // handler calls
  std::uint64_t bad_delivered = 0;
};

// Subscribes to every channel; each handler re-checks what it is given.
void subscribeAll(TeamTransport& t, FuzzTally& tally) {
  for (const TeamChannel c : kAllTeamChannels) {
    visitChannelType(c, [&](auto msg) {
      using Msg = decltype(msg);
      const MessageLimits lim = t.config().limits;
      t.subscribe<Msg>([&tally, lim, &t](const Msg& m) {
        ++tally.delivered;
        if (checkMessage(m, lim) != nullptr || m.header.team != t.config().team ||
            m.header.fingerprint != t.config().fingerprint ||
            m.header.sender == t.config().self_id) {
          ++tally.bad_delivered;
        }
      });
    });
  }
}

// Sends `per_channel` buffers on every channel through `tool` and polls `target` as it goes.
void fuzzChannels(TeamTransport& tool, TeamTransport& target, int per_channel, std::uint64_t seed,
                  FuzzTally& tally) {
  std::mt19937_64 rng(seed);
  TransportConfig sender = config(1);
  for (int i = 0; i < per_channel; ++i) {
    for (const TeamChannel c : kAllTeamChannels) {
      std::vector<std::uint8_t> buf;
      const int mode = static_cast<int>(rng() % 10);
      if (mode == 0) {
        buf = randomBytes(rng, 400);
      } else if (mode == 1) {  // a valid message of another channel's type
        const TeamChannel other = kAllTeamChannels[rng() % kNumTeamChannels];
        buf = randomValidBuffer(other, sender, 1, i, rng);
      } else if (mode == 2) {  // untouched valid message from a peer: must get through
        const AgentId peers[] = {1, 3, 4};
        buf = randomValidBuffer(c, sender, peers[rng() % 3], i, rng);
        ++tally.valid_sent;
      } else if (mode == 3) {  // valid message claiming the target's own id: ignored
        buf = randomValidBuffer(c, sender, target.config().self_id, i, rng);
      } else {  // mutated valid message: the interesting case
        buf = mutateBytes(randomValidBuffer(c, sender, 1, i, rng), rng);
      }
      ASSERT_EQ(tool.publishRaw(c, buf.data(), buf.size()), PublishStatus::kSent);
    }
    if (i % 64 == 0) target.poll(milliseconds(0));
  }
  while (target.poll(milliseconds(0)).status == PollStatus::kMessages) {
  }
}

void expectAccounted(const TeamTransport& t) {
  for (const TeamChannel c : kAllTeamChannels) {
    const auto& s = t.stats()[c];
    EXPECT_EQ(s.raw_received, s.received + s.ignored_own + s.dropped()) << teamChannelSuffix(c);
    EXPECT_GT(s.dropped_malformed, 0u) << teamChannelSuffix(c);
    EXPECT_GT(s.dropped_bad_fingerprint, 0u) << teamChannelSuffix(c);
    EXPECT_EQ(s.dropped_queue_overflow, 0u) << teamChannelSuffix(c);
  }
}

// After the storm a normal exchange still works.
void expectStillWorks(TeamTransport& tool, TeamTransport& target, FuzzTally& tally) {
  const auto before = tally.delivered;
  std::mt19937_64 rng(99);
  const auto buf = randomValidBuffer(TeamChannel::kBarrier, config(1), 3, 1, rng);
  tool.publishRaw(TeamChannel::kBarrier, buf.data(), buf.size());
  target.spinUntil([&] { return tally.delivered > before; }, milliseconds(5000));
  EXPECT_EQ(tally.delivered, before + 1);
}

TEST(TransportFuzz, MemoryTransportSurvivesEveryChannel) {
  auto bus = std::make_shared<MemoryBus>();
  MemoryTransport tool(bus, config(5)), target(bus, config(2));
  FuzzTally tally;
  subscribeAll(target, tally);
  fuzzChannels(tool, target, 20000, 1, tally);
  expectAccounted(target);
  const auto total = target.stats().total();
  EXPECT_EQ(total.raw_received, 20000u * kNumTeamChannels);
  EXPECT_EQ(tally.bad_delivered, 0u);
  EXPECT_GE(tally.delivered, tally.valid_sent);  // some mutations stay valid (digest bits)
  EXPECT_GT(total.dropped_out_of_range, 0u);
  EXPECT_GT(total.ignored_own, 0u);
  EXPECT_EQ(total.received, tally.delivered);
  expectStillWorks(tool, target, tally);
}

// Extreme int16 values written every 7 bytes across the most nested type (hits every count
// field of some message in the loop, plus ids and doubles).
TEST(TransportFuzz, HostileCountValuesAcrossAStateTransfer) {
  auto bus = std::make_shared<MemoryBus>();
  MemoryTransport tool(bus, config(5)), target(bus, config(2));
  FuzzTally tally;
  subscribeAll(target, tally);
  std::mt19937_64 rng(4);
  std::vector<std::uint8_t> base;
  do {
    base = randomValidBuffer(TeamChannel::kState, config(1), 1, 0, rng);
  } while (base.size() < 200);
  for (std::size_t at = 8; at + 1 < base.size(); at += 7) {
    for (int v : {-32768, -2, -1, 0, 1, 2, 3, 17, 255, 256, 4095, 32766, 32767}) {
      auto buf = base;
      buf[at] = static_cast<std::uint8_t>(static_cast<std::uint16_t>(v) >> 8);
      buf[at + 1] = static_cast<std::uint8_t>(v);
      tool.publishRaw(TeamChannel::kState, buf.data(), buf.size());
    }
    target.poll(milliseconds(0));
  }
  while (target.poll(milliseconds(0)).status == PollStatus::kMessages) {
  }
  const auto& s = target.stats()[TeamChannel::kState];
  EXPECT_EQ(s.raw_received, s.received + s.ignored_own + s.dropped());
  EXPECT_GT(s.dropped_malformed, 0u);
  EXPECT_EQ(tally.bad_delivered, 0u);
}

TEST(TransportFuzz, LcmMemqSurvivesEveryChannel) {
  // memq:// is one LCM instance: the tool publishes raw bytes through the target itself, whose
  // own id (2) differs from the senders in the buffers.
  LcmTransportOptions options;
  options.url = "memq://";
  LcmTransport target(config(2), options);
  FuzzTally tally;
  subscribeAll(target, tally);
  fuzzChannels(target, target, 5000, 2, tally);
  expectAccounted(target);
  EXPECT_EQ(target.stats().total().raw_received, 5000u * kNumTeamChannels);
  EXPECT_EQ(tally.bad_delivered, 0u);
  EXPECT_GE(tally.delivered, tally.valid_sent);
  expectStillWorks(target, target, tally);
}

}  // namespace
}  // namespace dtpp
