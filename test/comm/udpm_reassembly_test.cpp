// dtpp's udpm receive path (issue 13): datagram parsing, fragment reassembly with checked
// arithmetic and bounded memory, and the LCM 1.3.1 crash pair, without sockets.

#include <gtest/gtest.h>

#include <chrono>
#include <numeric>
#include <random>

#include "dtpp/comm/fragment_reassembler.hpp"
#include "dtpp/comm/udpm_wire.hpp"

namespace dtpp {
namespace {

using Clock = FragmentReassembler::Clock;
const auto kAll = [](std::string_view) { return true; };

std::vector<std::uint8_t> pattern(std::size_t n, std::uint8_t seed = 7) {
  std::vector<std::uint8_t> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<std::uint8_t>(seed + i * 31 + (i >> 8));
  return v;
}

TEST(UdpmWire, ShortDatagramRoundTrip) {
  const auto payload = pattern(100);
  const auto d = udpmDatagrams(42, "DTPP_0_BARRIER", payload.data(), payload.size());
  ASSERT_EQ(d.size(), 1u);
  // Bytes as LCM sends them: "LC02", seqno, channel, NUL, payload.
  EXPECT_EQ(d[0][0], 'L');
  EXPECT_EQ(d[0][3], '2');
  EXPECT_EQ(d[0].size(), 8 + 15 + payload.size());
  const UdpmDatagram p = parseUdpmDatagram(d[0].data(), d[0].size());
  ASSERT_EQ(p.kind, UdpmDatagram::Kind::kShort);
  EXPECT_EQ(p.seqno, 42u);
  EXPECT_EQ(p.channel, "DTPP_0_BARRIER");
  ASSERT_EQ(p.payload_size, payload.size());
  EXPECT_TRUE(std::equal(payload.begin(), payload.end(), p.payload));
}

TEST(UdpmWire, RejectsBadDatagrams) {
  const std::uint8_t tiny[4] = {'L', 'C', '0', '2'};
  EXPECT_EQ(parseUdpmDatagram(tiny, 4).kind, UdpmDatagram::Kind::kInvalid);
  std::vector<std::uint8_t> d = {'X', 'C', '0', '2', 0, 0, 0, 1, 'A', 0};
  EXPECT_EQ(parseUdpmDatagram(d.data(), d.size()).kind, UdpmDatagram::Kind::kInvalid);
  // Unterminated channel name.
  d = {'L', 'C', '0', '2', 0, 0, 0, 1, 'A', 'B'};
  EXPECT_EQ(parseUdpmDatagram(d.data(), d.size()).kind, UdpmDatagram::Kind::kInvalid);
  // Channel of 64 characters (LCM's limit is 63).
  const std::string long_name(64, 'C');
  auto l = udpmDatagrams(1, long_name, d.data(), 1);
  EXPECT_EQ(parseUdpmDatagram(l[0].data(), l[0].size()).kind, UdpmDatagram::Kind::kInvalid);
  const std::string ok_name(63, 'C');
  l = udpmDatagrams(1, ok_name, d.data(), 1);
  EXPECT_EQ(parseUdpmDatagram(l[0].data(), l[0].size()).kind, UdpmDatagram::Kind::kShort);
  // Fragment header cut short.
  const auto f = udpmFragmentDatagram(1, 10, 0, 1, 2, "", d.data(), 1);
  EXPECT_EQ(parseUdpmDatagram(f.data(), 19).kind, UdpmDatagram::Kind::kInvalid);
}

// Splits like LCM for a message too large for one datagram, reassembles in order and shuffled
// (fragment 0 first).
TEST(UdpmReassembly, LargeMessageLikeLcm) {
  const auto payload = pattern(200000);
  const std::string channel = "DTPP_0_STATE";
  auto d = udpmDatagrams(9, channel, payload.data(), payload.size());
  // LCM: ceil((channel + 1 + size) / 65487) fragments.
  EXPECT_EQ(d.size(), (channel.size() + 1 + payload.size() + kUdpmFragmentPayloadMax - 1) /
                          kUdpmFragmentPayloadMax);
  std::mt19937 rng(3);
  std::shuffle(d.begin() + 1, d.end(), rng);
  FragmentReassembler r;
  std::optional<FragmentReassembler::Message> m;
  for (std::size_t i = 0; i < d.size(); ++i) {
    ASSERT_FALSE(m);
    const UdpmDatagram p = parseUdpmDatagram(d[i].data(), d[i].size());
    ASSERT_EQ(p.kind, UdpmDatagram::Kind::kFragment);
    m = r.add(5, p, Clock::now(), kAll);
  }
  ASSERT_TRUE(m);
  EXPECT_EQ(m->channel, channel);
  EXPECT_EQ(m->bytes, payload);
  EXPECT_EQ(r.messagesInProgress(), 0u);
  EXPECT_EQ(r.bytesInUse(), 0u);
}

// The pair that crashes LCM 1.3.1: fragment 0 names a subscribed channel and announces a small
// message; fragment 1 has an offset near 2^32, so offset + size wraps in 32 bits.
TEST(UdpmReassembly, LcmWrapAroundPairIsRefused) {
  const auto bytes = pattern(64);
  const auto f0 = udpmFragmentDatagram(7, 100, 0, 0, 2, "DTPP_0_BARRIER", bytes.data(), 10);
  const auto f1 = udpmFragmentDatagram(7, 100, 0xFFFFFFF0u, 1, 2, "", bytes.data(), 64);
  // In 32 bits the LCM check passes: 0xFFFFFFF0 + 64 wraps to 48 <= 100.
  EXPECT_LE(static_cast<std::uint32_t>(0xFFFFFFF0u + 64u), 100u);
  FragmentReassembler r;
  const auto now = Clock::now();
  EXPECT_FALSE(r.add(1, parseUdpmDatagram(f0.data(), f0.size()), now, kAll));
  EXPECT_FALSE(r.add(1, parseUdpmDatagram(f1.data(), f1.size()), now, kAll));
  EXPECT_EQ(r.stats().invalid, 1u);
  EXPECT_EQ(r.stats().completed, 0u);
}

TEST(UdpmReassembly, ChecksEveryFragmentField) {
  const auto b = pattern(100);
  FragmentReassembler::Message dummy;
  struct Case {
    std::uint32_t size, offset;
    std::uint16_t no, n;
    std::size_t len;
  };
  const Case bad[] = {
      {0, 0, 0, 1, 1},             // empty message
      {10, 0, 1, 1, 5},            // fragment_no >= fragments_in_msg
      {10, 0, 0, 0, 5},            // zero fragments
      {10, 8, 0, 2, 2},            // fragment 0 not at offset 0
      {10, 0, 0, 2, 11},           // beyond the message
      {(2u << 20), 0, 0, 40, 10},  // larger than max_message_bytes
      {3, 0, 0, 4, 1},             // more fragments than bytes
  };
  for (const Case& c : bad) {
    FragmentReassembler r;
    const auto f = udpmFragmentDatagram(1, c.size, c.offset, c.no, c.n, "X", b.data(), c.len);
    EXPECT_FALSE(r.add(1, parseUdpmDatagram(f.data(), f.size()), Clock::now(), kAll));
    EXPECT_EQ(r.stats().invalid, 1u) << c.size << " " << c.offset << " " << c.no;
    EXPECT_EQ(r.messagesInProgress(), 0u);
  }
}

TEST(UdpmReassembly, DuplicatesUnsolicitedUnwanted) {
  const auto b = pattern(20);
  FragmentReassembler r;
  const auto now = Clock::now();
  const auto f0 = udpmFragmentDatagram(3, 20, 0, 0, 2, "A", b.data(), 10);
  const auto f1 = udpmFragmentDatagram(3, 20, 10, 1, 2, "", b.data() + 10, 10);
  // Fragment 1 first: no message in progress (as LCM 1.3.1, a message starts with fragment 0).
  EXPECT_FALSE(r.add(1, parseUdpmDatagram(f1.data(), f1.size()), now, kAll));
  EXPECT_EQ(r.stats().unsolicited, 1u);
  // A channel nobody wants.
  EXPECT_FALSE(r.add(1, parseUdpmDatagram(f0.data(), f0.size()), now,
                     [](std::string_view c) { return c != "A"; }));
  EXPECT_EQ(r.stats().unwanted, 1u);
  // Fragment 0 twice: the second is a duplicate and cannot complete the message.
  EXPECT_FALSE(r.add(1, parseUdpmDatagram(f0.data(), f0.size()), now, kAll));
  EXPECT_FALSE(r.add(1, parseUdpmDatagram(f0.data(), f0.size()), now, kAll));
  EXPECT_EQ(r.stats().duplicates, 1u);
  const auto m = r.add(1, parseUdpmDatagram(f1.data(), f1.size()), now, kAll);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->bytes, b);
  // Same seqno from another sender is another message.
  EXPECT_FALSE(r.add(2, parseUdpmDatagram(f0.data(), f0.size()), now, kAll));
  EXPECT_EQ(r.messagesInProgress(), 1u);
}

TEST(UdpmReassembly, MemoryBoundedPerSenderAndInTotal) {
  ReassemblyLimits lim;
  lim.max_messages_per_sender = 3;
  lim.max_messages = 10;
  lim.max_bytes = 50000;
  lim.max_bytes_per_sender = 30000;
  FragmentReassembler r(lim);
  const auto b = pattern(10);
  const auto now = Clock::now();
  // One sender opens 100 messages of 8000 bytes: at most 3 stay (24000 bytes).
  for (std::uint32_t s = 0; s < 100; ++s) {
    const auto f = udpmFragmentDatagram(s, 8000, 0, 0, 2, "A", b.data(), b.size());
    r.add(1, parseUdpmDatagram(f.data(), f.size()), now + std::chrono::microseconds(s), kAll);
    EXPECT_LE(r.messagesInProgress(), 3u);
  }
  // Many senders: the total stays within 10 messages and 50000 bytes.
  for (std::uint64_t sender = 2; sender < 1000; ++sender) {
    const auto f = udpmFragmentDatagram(1, 9000, 0, 0, 2, "A", b.data(), b.size());
    r.add(sender, parseUdpmDatagram(f.data(), f.size()), now, kAll);
    EXPECT_LE(r.messagesInProgress(), 10u);
    EXPECT_LE(r.bytesInUse(), 50000u);
  }
  EXPECT_GT(r.stats().evicted, 900u);
  // A message larger than a sender may hold is refused outright.
  const auto big = udpmFragmentDatagram(5, 40000, 0, 0, 2, "A", b.data(), b.size());
  r.add(7777, parseUdpmDatagram(big.data(), big.size()), now, kAll);
  EXPECT_LE(r.bytesInUse(), 50000u);
}

TEST(UdpmReassembly, PartialMessagesTimeOut) {
  FragmentReassembler r;  // timeout 1 s
  const auto b = pattern(10);
  const auto t0 = Clock::now();
  const auto f0 = udpmFragmentDatagram(1, 20, 0, 0, 2, "A", b.data(), 10);
  const auto f1 = udpmFragmentDatagram(1, 20, 10, 1, 2, "", b.data(), 10);
  r.add(1, parseUdpmDatagram(f0.data(), f0.size()), t0, kAll);
  r.expire(t0 + std::chrono::milliseconds(900));
  EXPECT_EQ(r.messagesInProgress(), 1u);
  r.expire(t0 + std::chrono::milliseconds(1100));
  EXPECT_EQ(r.messagesInProgress(), 0u);
  EXPECT_EQ(r.stats().timed_out, 1u);
  EXPECT_FALSE(r.add(1, parseUdpmDatagram(f1.data(), f1.size()), t0, kAll));
}

// 1e6 random and mutated fragment datagrams: never a crash (run under ASan in CI), memory within
// the bounds, and the reassembler still reassembles a real message afterwards.
TEST(UdpmReassembly, FuzzMillionDatagrams) {
  ReassemblyLimits lim;
  FragmentReassembler r(lim);
  std::mt19937_64 rng(13);
  const auto base = pattern(150000);
  const auto real = udpmDatagrams(77, "DTPP_0_MAXSUM", base.data(), base.size());
  std::vector<std::uint8_t> buf;
  const auto t0 = Clock::now();
  std::uint64_t completed_garbage = 0;
  for (int i = 0; i < 1000000; ++i) {
    const int mode = static_cast<int>(rng() % 3);
    if (mode == 0) {  // random header fields, biased to the interesting values
      const std::uint32_t sizes[] = {1,        100,         65536,
                                     1u << 20, 0xFFFFFFFFu, static_cast<std::uint32_t>(rng())};
      const std::uint32_t size = sizes[rng() % 6];
      const std::uint32_t offs[] = {0, size, size - 1, 0xFFFFFFF0u,
                                    static_cast<std::uint32_t>(rng())};
      const std::uint16_t n = static_cast<std::uint16_t>(rng() % 4 == 0 ? rng() : rng() % 4 + 1);
      const std::uint16_t no = static_cast<std::uint16_t>(rng() % 3 == 0 ? rng() : rng() % 4);
      const std::size_t len = rng() % 200;
      buf = udpmFragmentDatagram(static_cast<std::uint32_t>(rng() % 8), size, offs[rng() % 5], no,
                                 n, "DTPP_0_BARRIER", base.data(), len);
    } else {  // a real fragment, mutated
      buf = real[rng() % real.size()];
      const int flips = 1 + static_cast<int>(rng() % 4);
      for (int k = 0; k < flips; ++k) {
        const std::size_t at = rng() % std::min<std::size_t>(buf.size(), 40);
        buf[at] = static_cast<std::uint8_t>(rng());
      }
      if (mode == 2) buf.resize(rng() % buf.size() + 1);
    }
    const UdpmDatagram d = parseUdpmDatagram(buf.data(), buf.size());
    if (d.kind != UdpmDatagram::Kind::kFragment) continue;
    if (r.add(rng() % 16, d, t0 + std::chrono::microseconds(i), kAll)) ++completed_garbage;
    ASSERT_LE(r.bytesInUse(), lim.max_bytes);
    ASSERT_LE(r.messagesInProgress(), lim.max_messages);
  }
  EXPECT_EQ(r.stats().fragments + 0, r.stats().fragments);
  // Still works.
  std::optional<FragmentReassembler::Message> m;
  for (const auto& f : real) m = r.add(999, parseUdpmDatagram(f.data(), f.size()), t0, kAll);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->bytes, base);
}

}  // namespace
}  // namespace dtpp
