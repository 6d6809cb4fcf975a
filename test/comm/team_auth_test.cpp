// Authenticated team traffic (issue 13): key files, MAC trailer, replay filter, and the whole
// receive pipeline over MemoryTransport with forged, altered, replayed and stale messages.

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <memory>

#include "dtpp/comm/memory_transport.hpp"
#include "dtpp/comm/replay_filter.hpp"
#include "dtpp/comm/team_auth.hpp"
#include "dtpp/core/error.hpp"

namespace dtpp {
namespace {

TeamKey key(std::uint8_t v) {
  TeamKey k{};
  for (std::size_t i = 0; i < k.size(); ++i) k[i] = static_cast<std::uint8_t>(v + i);
  return k;
}

std::string writeFile(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

TEST(TeamKeyFile, LoadsHexAndRejectsEverythingElse) {
  const std::string hex = "000102030405060708090a0b0c0d0e0f101112131415161718191a1b1c1d1e1f";
  EXPECT_EQ(loadTeamKeyFile(writeFile("k1", " " + hex + "\n")), key(0));
  EXPECT_THROW(loadTeamKeyFile(writeFile("k2", hex.substr(2))), InputError);
  EXPECT_THROW(loadTeamKeyFile(writeFile("k3", hex + "00")), InputError);
  EXPECT_THROW(loadTeamKeyFile(writeFile("k4", "zz" + hex.substr(2))), InputError);
  EXPECT_THROW(loadTeamKeyFile(::testing::TempDir() + "no_such_key"), InputError);
  try {
    loadTeamKeyFile(writeFile("k5", "secret"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find("secret"), std::string::npos);  // never echo a key
    EXPECT_EQ(e.field(), "team_key");
  }
}

TEST(TeamKeyFile, ParameterThenEnvironment) {
  ::unsetenv(kTeamKeyFileEnv);
  EXPECT_EQ(teamKeyFilePath(""), "");
  ::setenv(kTeamKeyFileEnv, "/tmp/env.key", 1);
  EXPECT_EQ(teamKeyFilePath(""), "/tmp/env.key");
  EXPECT_EQ(teamKeyFilePath("/p.key"), "/p.key");
  ::unsetenv(kTeamKeyFileEnv);
}

TEST(MessageAuthenticator, SignVerifyTamper) {
  const MessageAuthenticator a(key(1)), other(key(2));
  std::vector<std::uint8_t> m = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  a.sign("DTPP_0_BARRIER", 1234567, &m);
  ASSERT_EQ(m.size(), 9 + kAuthTrailerBytes);
  auto r = a.verify("DTPP_0_BARRIER", m.data(), m.size());
  EXPECT_EQ(r.verdict, MessageAuthenticator::Verdict::kOk);
  EXPECT_EQ(r.message_size, 9u);
  EXPECT_EQ(r.send_time_us, 1234567);
  // Wrong key, other channel, any flipped bit (message, time, MAC): refused.
  EXPECT_EQ(other.verify("DTPP_0_BARRIER", m.data(), m.size()).verdict,
            MessageAuthenticator::Verdict::kBadMac);
  EXPECT_EQ(a.verify("DTPP_0_HEARTBEAT", m.data(), m.size()).verdict,
            MessageAuthenticator::Verdict::kBadMac);
  for (std::size_t i = 0; i < m.size(); ++i) {
    if (i >= 9 && i < 13) continue;  // the magic: a different verdict, checked below
    auto t = m;
    t[i] ^= 0x10;
    EXPECT_EQ(a.verify("DTPP_0_BARRIER", t.data(), t.size()).verdict,
              MessageAuthenticator::Verdict::kBadMac)
        << i;
  }
  auto t = m;
  t[9] ^= 1;
  EXPECT_EQ(a.verify("DTPP_0_BARRIER", t.data(), t.size()).verdict,
            MessageAuthenticator::Verdict::kNoTrailer);
  EXPECT_EQ(a.verify("DTPP_0_BARRIER", m.data(), 20).verdict,
            MessageAuthenticator::Verdict::kNoTrailer);
}

TEST(ReplayFilter, WindowIncarnationFreshness) {
  using V = ReplayFilter::Verdict;
  ReplayFilter f(std::chrono::milliseconds(5000), 4);
  const TeamChannel c = TeamChannel::kBarrier;
  const std::int64_t now = 1'000'000'000;
  EXPECT_EQ(f.check(c, 1, 10, 0, now, now), V::kAccept);
  EXPECT_EQ(f.check(c, 1, 10, 0, now, now), V::kDuplicate);
  EXPECT_EQ(f.check(c, 1, 10, 5, now, now), V::kAccept);
  EXPECT_EQ(f.check(c, 1, 10, 3, now, now), V::kAccept);  // reordered, inside the window
  EXPECT_EQ(f.check(c, 1, 10, 3, now, now), V::kDuplicate);
  EXPECT_EQ(f.check(c, 1, 10, 1, now, now), V::kBelowWindow);                   // 5 - 1 >= 4
  EXPECT_EQ(f.check(TeamChannel::kHeartbeat, 1, 10, 0, now, now), V::kAccept);  // per channel
  EXPECT_EQ(f.check(c, 2, 10, 0, now, now), V::kAccept);                        // per sender
  // Freshness, both directions, at the bound and just beyond.
  EXPECT_EQ(f.check(c, 1, 10, 6, now - 5'000'000, now), V::kAccept);
  EXPECT_EQ(f.check(c, 1, 10, 7, now - 5'000'001, now), V::kStale);
  EXPECT_EQ(f.check(c, 1, 10, 8, now + 5'000'001, now), V::kStale);
  EXPECT_EQ(f.check(c, 1, 10, 9, INT64_MIN, INT64_MAX), V::kStale);
  // A new incarnation starts anew; the old one is refused from then on.
  EXPECT_EQ(f.check(c, 1, 11, 0, now, now), V::kAccept);
  EXPECT_EQ(f.check(c, 1, 10, 100, now, now), V::kOldIncarnation);
  EXPECT_EQ(f.check(c, 1, 11, 0, now, now), V::kDuplicate);
  ReplayFilter small(std::chrono::milliseconds(1000), 64, 2);
  EXPECT_EQ(small.check(c, 1, 0, 0, now, now), V::kAccept);
  EXPECT_EQ(small.check(c, 2, 0, 0, now, now), V::kAccept);
  EXPECT_EQ(small.check(c, 3, 0, 0, now, now), V::kTooManySenders);
}

// --- whole pipeline over MemoryTransport -----------------------------------------------------

struct Clock {
  std::int64_t now = 1'800'000'000'000'000;
};

TransportConfig config(AgentId self, std::optional<TeamKey> k, std::shared_ptr<Clock> clock) {
  TransportConfig c;
  c.team = 0;
  c.self_id = self;
  c.incarnation = 500;
  c.fingerprint = 77;
  c.limits.agents = {1, 2, 3};
  c.limits.grid_width = 8;
  c.limits.grid_height = 8;
  c.auth.key = k;
  c.auth.clock_us = [clock] { return clock->now; };
  return c;
}

dtpp_lcm::heartbeat_t heartbeat(int step) {
  dtpp_lcm::heartbeat_t h{};
  h.step = step;
  h.phase = dtpp_lcm::heartbeat_t::PHASE_BARRIER;
  h.cell.x = 1;
  h.cell.y = 1;
  return h;
}

class AuthPipeline : public ::testing::Test {
 protected:
  void SetUp() override {
    clock = std::make_shared<Clock>();
    bus = std::make_shared<MemoryBus>();
    sender = std::make_unique<MemoryTransport>(bus, config(1, key(9), clock));
    auto rc = config(2, key(9), clock);
    rc.warn = [this](const std::string& w) { warnings.push_back(w); };
    receiver = std::make_unique<MemoryTransport>(bus, rc);
    receiver->subscribe<dtpp_lcm::heartbeat_t>(
        [this](const dtpp_lcm::heartbeat_t& h) { got.push_back(h.step); });
  }
  void pump() {
    for (int i = 0; i < 3; ++i) receiver->poll(std::chrono::milliseconds(0));
  }
  const ChannelCounters& hb() const { return receiver->stats()[TeamChannel::kHeartbeat]; }

  std::shared_ptr<Clock> clock;
  std::shared_ptr<MemoryBus> bus;
  std::unique_ptr<MemoryTransport> sender, receiver;
  std::vector<int> got;
  std::vector<std::string> warnings;
};

TEST_F(AuthPipeline, DeliversSignedMessages) {
  ASSERT_TRUE(sender->authenticated());
  ASSERT_EQ(sender->publish(heartbeat(4)), PublishStatus::kSent);
  pump();
  EXPECT_EQ(got, std::vector<int>{4});
  EXPECT_EQ(hb().received, 1u);
  EXPECT_TRUE(warnings.empty());
}

TEST_F(AuthPipeline, UnsignedAndWrongKeyAreDroppedAndWarned) {
  MemoryTransport outsider(bus, config(1, std::nullopt, clock));  // claims robot 1, no key
  MemoryTransport wrong(bus, config(3, key(10), clock));          // claims robot 3, other key
  outsider.publish(heartbeat(1));
  wrong.publish(heartbeat(2));
  wrong.publish(heartbeat(3));
  pump();
  EXPECT_TRUE(got.empty());
  EXPECT_EQ(hb().dropped_unauthenticated, 1u);
  EXPECT_EQ(hb().dropped_bad_mac, 2u);
  EXPECT_EQ(hb().raw_received, hb().received + hb().ignored_own + hb().dropped());
  // One warning per reason within the interval, naming the claimed sender.
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_NE(warnings[0].find("claiming sender 1"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[1].find("claiming sender 3"), std::string::npos) << warnings[1];
  EXPECT_NE(warnings[1].find("bad MAC"), std::string::npos) << warnings[1];
}

TEST_F(AuthPipeline, AlteredSignedMessageIsDropped) {
  // Re-sign nothing: take a valid signed buffer, flip the step, publish raw.
  MemoryTransport forger(bus, config(3, std::nullopt, clock));
  // The signed bytes robot 1 would send.
  dtpp_lcm::heartbeat_t h = heartbeat(6);
  h.header.protocol_version = kTeamProtocolVersion;
  h.header.fingerprint = 77;
  h.header.sender = 1;
  h.header.incarnation = 500;
  h.header.seq = 0;
  auto bytes = encodeMessage(h);
  MessageAuthenticator(key(9)).sign("DTPP_0_HEARTBEAT", clock->now, &bytes);
  auto altered = bytes;
  altered[8 + 4 + 8 + 4 + 4 + 8 + 8 + 2] ^= 1;  // inside the heartbeat body
  forger.publishRaw(TeamChannel::kHeartbeat, altered.data(), altered.size());
  pump();
  EXPECT_TRUE(got.empty());
  EXPECT_EQ(hb().dropped_bad_mac, 1u);
  forger.publishRaw(TeamChannel::kHeartbeat, bytes.data(), bytes.size());  // the genuine one
  pump();
  EXPECT_EQ(got, std::vector<int>{6});
}

TEST_F(AuthPipeline, ReplaysAndStaleTrafficAreDropped) {
  // Three heartbeats exactly as robot 1's publish() signs them (what a sniffer captures).
  std::vector<std::vector<std::uint8_t>> captured;
  for (int s = 0; s < 3; ++s) {
    dtpp_lcm::heartbeat_t h = heartbeat(s);
    h.header.protocol_version = kTeamProtocolVersion;
    h.header.fingerprint = 77;
    h.header.sender = 1;
    h.header.incarnation = 500;
    h.header.seq = s;
    auto bytes = encodeMessage(h);
    MessageAuthenticator(key(9)).sign("DTPP_0_HEARTBEAT", clock->now, &bytes);
    captured.push_back(bytes);
  }
  MemoryTransport attacker(bus, config(3, std::nullopt, clock));
  for (const auto& b : captured) attacker.publishRaw(TeamChannel::kHeartbeat, b.data(), b.size());
  pump();
  EXPECT_EQ(got, (std::vector<int>{0, 1, 2}));
  // Live replay: every copy is refused.
  for (const auto& b : captured) attacker.publishRaw(TeamChannel::kHeartbeat, b.data(), b.size());
  pump();
  EXPECT_EQ(got.size(), 3u);
  EXPECT_EQ(hb().dropped_replayed, 3u);
  // A receiver that never saw them, 6 s later: stale (freshness 5 s).
  auto fresh_cfg = config(2, key(9), clock);
  fresh_cfg.self_id = 3;
  MemoryTransport late(bus, fresh_cfg);
  int late_got = 0;
  late.subscribe<dtpp_lcm::heartbeat_t>([&](const dtpp_lcm::heartbeat_t&) { ++late_got; });
  clock->now += 6'000'000;
  for (const auto& b : captured) attacker.publishRaw(TeamChannel::kHeartbeat, b.data(), b.size());
  late.poll(std::chrono::milliseconds(0));
  EXPECT_EQ(late_got, 0);
  EXPECT_EQ(late.stats()[TeamChannel::kHeartbeat].dropped_stale, 3u);
  // The sender restarts with a higher incarnation: accepted; the old life is refused after.
  auto restarted = config(1, key(9), clock);
  restarted.incarnation = 501;
  MemoryTransport again(bus, restarted);
  again.publish(heartbeat(10));
  pump();
  EXPECT_EQ(got.back(), 10);
  clock->now -= 6'000'000;  // make the old capture fresh again: still an old incarnation
  attacker.publishRaw(TeamChannel::kHeartbeat, captured[0].data(), captured[0].size());
  pump();
  EXPECT_EQ(got.back(), 10);
  EXPECT_EQ(hb().dropped_replayed, 4u);
}

// A publish-only endpoint that keeps every buffer it sends (what a sniffer on the wire records).
class RecordingTransport final : public TeamTransport {
 public:
  RecordingTransport(std::shared_ptr<MemoryBus> bus, TransportConfig config)
      : TeamTransport(std::move(config)), bus_(std::move(bus)) {}
  std::vector<std::vector<std::uint8_t>> sent;

 protected:
  bool backendPublish(TeamChannel, const std::string& channel, const std::uint8_t* data,
                      std::size_t size) override {
    sent.emplace_back(data, data + size);
    bus_->deliver(channel, data, size);
    return true;
  }
  void backendSubscribe(TeamChannel, const std::string&) override {}
  bool backendWait(std::chrono::milliseconds) override { return true; }

 private:
  std::shared_ptr<MemoryBus> bus_;
};

TEST_F(AuthPipeline, EarlierIncarnationReplayedAfterRestartIsDropped) {
  MemoryTransport attacker(bus, config(3, std::nullopt, clock));
  auto replay = [&](const RecordingTransport& life) {
    for (const auto& b : life.sent)
      attacker.publishRaw(TeamChannel::kHeartbeat, b.data(), b.size());
  };
  // Robot 1's first life (incarnation 500): five heartbeats, sequence numbers 0..4.
  RecordingTransport life1(bus, config(1, key(9), clock));
  for (int s = 0; s < 5; ++s) life1.publish(heartbeat(s));
  pump();
  ASSERT_EQ(got, (std::vector<int>{0, 1, 2, 3, 4}));
  // It restarts (incarnation 501): its sequence numbers start at 0 again.
  auto restarted = config(1, key(9), clock);
  restarted.incarnation = 501;
  RecordingTransport life2(bus, restarted);
  life2.publish(heartbeat(10));
  pump();
  ASSERT_EQ(got.back(), 10);
  // Life 1 replayed 1 s later (fresh, and its numbers 1..4 above life 2's 0): only the
  // incarnation tells it apart, and every copy is refused.
  clock->now += 1'000'000;
  replay(life1);
  pump();
  EXPECT_EQ(got.size(), 6u);
  EXPECT_EQ(hb().dropped_replayed, 5u);
  // Life 2 goes on with the numbers life 1 used: accepted; its own copies are duplicates.
  life2.publish(heartbeat(11));
  life2.publish(heartbeat(12));
  pump();
  EXPECT_EQ(got.back(), 12);
  replay(life2);
  pump();
  EXPECT_EQ(got.size(), 8u);
  EXPECT_EQ(hb().dropped_replayed, 8u);
  // A receiver that starts now and hears life 2 first refuses life 1 as well.
  auto late_cfg = config(2, key(9), clock);
  late_cfg.self_id = 3;
  MemoryTransport late(bus, late_cfg);
  std::vector<int> late_got;
  late.subscribe<dtpp_lcm::heartbeat_t>(
      [&](const dtpp_lcm::heartbeat_t& h) { late_got.push_back(h.step); });
  life2.publish(heartbeat(13));
  late.poll(std::chrono::milliseconds(0));
  replay(life1);
  late.poll(std::chrono::milliseconds(0));
  EXPECT_EQ(late_got, std::vector<int>{13});
  EXPECT_EQ(late.stats()[TeamChannel::kHeartbeat].dropped_replayed, 5u);
  // Beyond the freshness bound nobody takes life 1, whatever it heard before.
  clock->now += 5'000'000;
  MemoryTransport fresh(bus, late_cfg);
  int fresh_got = 0;
  fresh.subscribe<dtpp_lcm::heartbeat_t>([&](const dtpp_lcm::heartbeat_t&) { ++fresh_got; });
  replay(life1);
  fresh.poll(std::chrono::milliseconds(0));
  EXPECT_EQ(fresh_got, 0);
  EXPECT_EQ(fresh.stats()[TeamChannel::kHeartbeat].dropped_stale, 5u);
}

TEST_F(AuthPipeline, WithoutKeyBehavesAsBefore) {
  auto a = config(1, std::nullopt, clock), b = config(2, std::nullopt, clock);
  MemoryTransport tx(bus, a), rx(bus, b);
  EXPECT_FALSE(tx.authenticated());
  int n = 0;
  rx.subscribe<dtpp_lcm::heartbeat_t>([&](const dtpp_lcm::heartbeat_t&) { ++n; });
  tx.publish(heartbeat(1));
  tx.publish(heartbeat(1));
  rx.poll(std::chrono::milliseconds(0));
  EXPECT_EQ(n, 2);
  // A signed message is not understood without a key (trailing bytes).
  sender->publish(heartbeat(2));
  rx.poll(std::chrono::milliseconds(0));
  EXPECT_EQ(n, 2);
  EXPECT_EQ(rx.stats()[TeamChannel::kHeartbeat].dropped_malformed, 1u);
}

}  // namespace
}  // namespace dtpp
