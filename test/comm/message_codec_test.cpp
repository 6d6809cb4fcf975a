// Encoding/decoding of the dtpp_lcm team messages: round trips, and the defensive decoder's
// verdict on truncated, extended, re-typed and hostile-count buffers.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "dtpp/comm/digest.hpp"
#include "dtpp/comm/fuzz.hpp"
#include "dtpp/comm/message_checks.hpp"
#include "dtpp/comm/message_codec.hpp"

namespace dtpp {
namespace {

constexpr std::size_t kMax = 1u << 20;

TransportConfig testConfig() {
  TransportConfig c;
  c.team = 7;
  c.self_id = 1;
  c.incarnation = 42;
  c.fingerprint = 0x1234567890abcdefLL;
  c.limits.agents = {1, 2, 3, 5, 8};
  c.limits.grid_width = 10;
  c.limits.grid_height = 6;
  c.limits.num_observations = 8;
  return c;
}

dtpp_lcm::barrier_t sampleBarrier() {
  dtpp_lcm::barrier_t m{};
  m.header = makeHeader(testConfig(), 2, 17);
  m.step = 12;
  m.cell.x = 3;
  m.cell.y = 4;
  m.action = 2;
  m.observation = 5;
  m.task_digest = -77;
  m.belief_digest = 0x0102030405060708LL;
  m.members = {1, 2, 3};
  m.acks = {1, 3};
  normalizeCounts(m);
  return m;
}

TEST(MessageCodec, BarrierRoundTripKeepsEveryField) {
  const auto m = sampleBarrier();
  const auto bytes = encodeMessage(m);
  ASSERT_EQ(bytes.size(), static_cast<std::size_t>(m.getEncodedSize()));
  dtpp_lcm::barrier_t d{};
  ASSERT_EQ(decodeMessage(bytes.data(), bytes.size(), kMax, &d), DecodeStatus::kOk);
  EXPECT_EQ(d.header.protocol_version, kTeamProtocolVersion);
  EXPECT_EQ(d.header.fingerprint, 0x1234567890abcdefLL);
  EXPECT_EQ(d.header.team, 7);
  EXPECT_EQ(d.header.sender, 2);
  EXPECT_EQ(d.header.incarnation, 42);
  EXPECT_EQ(d.header.seq, 17);
  EXPECT_EQ(d.step, 12);
  EXPECT_EQ(d.cell.x, 3);
  EXPECT_EQ(d.cell.y, 4);
  EXPECT_EQ(d.action, 2);
  EXPECT_EQ(d.observation, 5);
  EXPECT_EQ(d.task_digest, -77);
  EXPECT_EQ(d.belief_digest, 0x0102030405060708LL);
  EXPECT_EQ(d.members, (std::vector<std::int32_t>{1, 2, 3}));
  EXPECT_EQ(d.acks, (std::vector<std::int32_t>{1, 3}));
}

TEST(MessageCodec, MaxSumBatchValuesAreBitIdentical) {
  dtpp_lcm::maxsum_batch_t m{};
  m.header = makeHeader(testConfig(), 3, 0);
  m.step = 4;
  m.iteration = 9;
  m.changed = 1;
  const std::vector<double> values = {0.1, -1e-300, 123456.789, std::nextafter(1.0, 2.0), -0.0};
  for (int k = 0; k < 3; ++k) {
    dtpp_lcm::maxsum_entry_t e{};
    e.kind = k % 2 ? dtpp_lcm::maxsum_entry_t::KIND_R : dtpp_lcm::maxsum_entry_t::KIND_Q;
    e.receiver = 5;
    e.task = 100 + k;
    e.values = values;
    m.entries.push_back(e);
  }
  normalizeCounts(m);
  EXPECT_EQ(m.num_entries, 3);
  EXPECT_EQ(m.entries[0].num_values, 5);
  const auto bytes = encodeMessage(m);
  dtpp_lcm::maxsum_batch_t d{};
  ASSERT_EQ(decodeMessage(bytes.data(), bytes.size(), kMax, &d), DecodeStatus::kOk);
  ASSERT_EQ(d.entries.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(d.entries[k].kind, k % 2);
    EXPECT_EQ(d.entries[k].task, 100 + k);
    ASSERT_EQ(d.entries[k].values.size(), values.size());
    EXPECT_EQ(std::memcmp(d.entries[k].values.data(), values.data(), values.size() * 8), 0);
  }
  // Wire size: 8 hash + 36 header + 4 step + 4 iteration + 1 changed + 1 phase + 4 decision
  // + 2 count, and per entry 1 kind + 4 receiver + 4 task + 2 count + 8 per value.
  EXPECT_EQ(bytes.size(), 8u + 36 + 4 + 4 + 1 + 1 + 4 + 2 + 3 * (1 + 4 + 4 + 2 + 8 * 5));
}

TEST(MessageCodec, StateTransferRoundTripWithNoTaskCommitment) {
  dtpp_lcm::state_transfer_t m{};
  m.header = makeHeader(testConfig(), 1, 3);
  m.receiver = 8;
  m.step = 30;
  dtpp_lcm::task_t t{};
  t.id = 4;
  t.t0 = 10;
  t.tf = 18;
  t.goal.resize(2);
  t.goal[1].x = 9;
  t.goal[1].y = 5;
  t.reward = {0, 10, 18};
  t.candidates = {2, 1};
  m.tasks = {t};
  m.belief = {0.25, 0.75};
  m.robots = {1, 2};
  m.cells.resize(2);
  m.commitments = {4, dtpp_lcm::state_transfer_t::NO_TASK};
  normalizeCounts(m);
  ASSERT_EQ(checkMessage(m, testConfig().limits), nullptr);
  const auto bytes = encodeMessage(m);
  dtpp_lcm::state_transfer_t d{};
  ASSERT_EQ(decodeMessage(bytes.data(), bytes.size(), kMax, &d), DecodeStatus::kOk);
  ASSERT_EQ(d.tasks.size(), 1u);
  EXPECT_EQ(d.tasks[0].goal[1].x, 9);
  EXPECT_EQ(d.tasks[0].reward, (std::vector<double>{0, 10, 18}));
  EXPECT_EQ(d.tasks[0].candidates, (std::vector<std::int32_t>{2, 1}));
  EXPECT_EQ(d.belief, (std::vector<double>{0.25, 0.75}));
  EXPECT_EQ(d.commitments[1], std::numeric_limits<std::int32_t>::min());
}

// Random valid messages of every type: decode(encode(m)) re-encodes to the same bytes and
// still passes the range checks.
TEST(MessageCodec, RandomMessagesRoundTripOnEveryChannel) {
  const auto config = testConfig();
  std::mt19937_64 rng(1);
  for (const TeamChannel c : kAllTeamChannels) {
    for (int i = 0; i < 500; ++i) {
      const auto bytes = randomValidBuffer(c, config, 2, i, rng);
      ASSERT_FALSE(bytes.empty());
      visitChannelType(c, [&](auto msg) {
        ASSERT_EQ(decodeMessage(bytes.data(), bytes.size(), kMax, &msg), DecodeStatus::kOk)
            << teamChannelSuffix(c);
        EXPECT_EQ(checkMessage(msg, config.limits), nullptr) << teamChannelSuffix(c);
        EXPECT_EQ(encodeMessage(msg), bytes) << teamChannelSuffix(c);
      });
    }
  }
}

TEST(MessageCodec, EveryTruncationIsRejected) {
  const auto config = testConfig();
  std::mt19937_64 rng(2);
  for (const TeamChannel c : kAllTeamChannels) {
    const auto bytes = randomValidBuffer(c, config, 3, 0, rng);
    for (std::size_t n = 0; n < bytes.size(); ++n) {
      visitChannelType(c, [&](auto msg) {
        const auto s = decodeMessage(bytes.data(), n, kMax, &msg);
        EXPECT_NE(s, DecodeStatus::kOk) << teamChannelSuffix(c) << " prefix " << n;
        EXPECT_EQ(s, n < 8 ? DecodeStatus::kTooShort : DecodeStatus::kMalformed);
      });
    }
  }
}

TEST(MessageCodec, TrailingBytesWrongTypeAndOversizeAreRejected) {
  auto bytes = encodeMessage(sampleBarrier());
  dtpp_lcm::barrier_t b{};
  dtpp_lcm::heartbeat_t h{};
  EXPECT_EQ(decodeMessage(bytes.data(), bytes.size(), kMax, &h), DecodeStatus::kWrongType);
  EXPECT_EQ(decodeMessage(bytes.data(), bytes.size(), bytes.size() - 1, &b),
            DecodeStatus::kTooLarge);
  bytes.push_back(0);
  EXPECT_EQ(decodeMessage(bytes.data(), bytes.size(), kMax, &b), DecodeStatus::kTrailingBytes);
}

// Offset of barrier_t.num_members: 8 (hash) + 36 (header) + 4 step + 8 cell + 4 action
// + 4 observation + 8 + 8 digests.
constexpr std::size_t kNumMembersOffset = 8 + 36 + 4 + 8 + 4 + 4 + 8 + 8;

void writeInt16(std::vector<std::uint8_t>& b, std::size_t at, std::int16_t v) {
  b[at] = static_cast<std::uint8_t>(static_cast<std::uint16_t>(v) >> 8);
  b[at + 1] = static_cast<std::uint8_t>(v);
}

TEST(MessageCodec, HostileCountsAreMalformedNotFatal) {
  const auto good = encodeMessage(sampleBarrier());
  ASSERT_EQ(good[kNumMembersOffset], 0);  // the offset above is right: big-endian count 3
  ASSERT_EQ(good[kNumMembersOffset + 1], 3);
  for (const std::int16_t count : {std::int16_t{-1}, std::int16_t{-32768}, std::int16_t{32767},
                                   std::int16_t{5}, std::int16_t{1000}}) {
    auto bad = good;
    writeInt16(bad, kNumMembersOffset, count);
    dtpp_lcm::barrier_t d{};
    EXPECT_EQ(decodeMessage(bad.data(), bad.size(), kMax, &d), DecodeStatus::kMalformed)
        << "count " << count;
  }
  // Count 4 happens to consume the buffer exactly (the 4th member swallows num_acks and half an
  // ack; what is left reads as one ack), so it decodes; the range checks then reject it.
  auto four = good;
  writeInt16(four, kNumMembersOffset, 4);
  dtpp_lcm::barrier_t d4{};
  ASSERT_EQ(decodeMessage(four.data(), four.size(), kMax, &d4), DecodeStatus::kOk);
  EXPECT_EQ(d4.members[3], 0x00020000);
  EXPECT_NE(checkMessage(d4, testConfig().limits), nullptr);
  // A smaller count leaves bytes over (or misreads the rest): never accepted as is.
  auto fewer = good;
  writeInt16(fewer, kNumMembersOffset, 2);
  dtpp_lcm::barrier_t d{};
  EXPECT_NE(decodeMessage(fewer.data(), fewer.size(), kMax, &d), DecodeStatus::kOk);
}

// Independent FNV-1a 64 reference (test vectors from the FNV specification) and SplitMix64.
std::uint64_t splitMixFinal(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

TEST(Digest64, MatchesFnv1aTestVectorsAfterFinaliser) {
  EXPECT_EQ(static_cast<std::uint64_t>(Digest64().value()),
            splitMixFinal(0xcbf29ce484222325ull));  // empty input
  EXPECT_EQ(static_cast<std::uint64_t>(Digest64().addBytes("a", 1).value()),
            splitMixFinal(0xaf63dc4c8601ec8cull));
  EXPECT_EQ(static_cast<std::uint64_t>(Digest64().addBytes("foobar", 6).value()),
            splitMixFinal(0x85944171f73967e8ull));
}

TEST(Digest64, SensitiveToOrderValueAndBitPattern) {
  EXPECT_EQ(Digest64().addInt(1).addInt(2).value(), Digest64().addInt(1).addInt(2).value());
  EXPECT_NE(Digest64().addInt(1).addInt(2).value(), Digest64().addInt(2).addInt(1).value());
  EXPECT_NE(Digest64().addDouble(0.0).value(), Digest64().addDouble(-0.0).value());
  EXPECT_NE(Digest64().addString("ab").addString("c").value(),
            Digest64().addString("a").addString("bc").value());
  // addInt is width independent: the little-endian 8 bytes of 258.
  const unsigned char le[8] = {2, 1, 0, 0, 0, 0, 0, 0};
  EXPECT_EQ(Digest64().addInt(258).value(), Digest64().addBytes(le, 8).value());
}

}  // namespace
}  // namespace dtpp
