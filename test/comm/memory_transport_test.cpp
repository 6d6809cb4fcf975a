// TeamTransport's receive pipeline and publish path over the in-process MemoryTransport: header
// stamping, own-message filtering, every drop counter, sequence gaps, queue capacity, polling
// semantics, handler exceptions and multi-threaded use.

#include <gtest/gtest.h>

#include <atomic>
#include <map>
#include <memory>
#include <random>
#include <stdexcept>
#include <thread>

#include "dtpp/comm/fuzz.hpp"
#include "dtpp/comm/memory_transport.hpp"
#include "dtpp/core/error.hpp"
#include "wire_fixtures.hpp"

namespace dtpp {
namespace {

using std::chrono::milliseconds;

TransportConfig config(AgentId self) {
  TransportConfig c;
  c.team = 3;
  c.self_id = self;
  c.incarnation = 100 + self;
  c.fingerprint = 0xfeed;
  c.limits.agents = {1, 2, 3, 4};
  c.limits.grid_width = 8;
  c.limits.grid_height = 8;
  return c;
}

using test::transferAck;

dtpp_lcm::heartbeat_t heartbeat(int step) {
  dtpp_lcm::heartbeat_t h{};
  h.step = step;
  h.phase = dtpp_lcm::heartbeat_t::PHASE_BARRIER;
  h.cell.x = 1;
  h.cell.y = 2;
  return h;
}

// Drains everything already queued (MemoryTransport delivers synchronously on publish).
void drain(TeamTransport& t) {
  while (t.poll(milliseconds(0)).status == PollStatus::kMessages) {
  }
}

TEST(MemoryTransport, PublishStampsHeaderAndPeersReceive) {
  auto bus = std::make_shared<MemoryBus>();
  MemoryTransport a(bus, config(1)), b(bus, config(2));
  std::vector<dtpp_lcm::barrier_t> got;
  b.subscribe<dtpp_lcm::barrier_t>([&](const dtpp_lcm::barrier_t& m) { got.push_back(m); });
  dtpp_lcm::barrier_t m{};
  m.step = 4;
  m.cell.x = 7;
  m.members = {1, 2};  // counts are filled by publish()
  m.header.team = 99;  // overwritten by publish()
  ASSERT_EQ(a.publish(m), PublishStatus::kSent);
  m.step = 5;
  ASSERT_EQ(a.publish(m), PublishStatus::kSent);
  const PollResult r = b.poll(milliseconds(0));
  EXPECT_EQ(r.status, PollStatus::kMessages);
  EXPECT_EQ(r.processed, 2);
  EXPECT_EQ(r.delivered, 2);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].header.team, 3);
  EXPECT_EQ(got[0].header.sender, 1);
  EXPECT_EQ(got[0].header.incarnation, 101);
  EXPECT_EQ(got[0].header.fingerprint, 0xfeed);
  EXPECT_EQ(got[0].header.protocol_version, kTeamProtocolVersion);
  EXPECT_EQ(got[0].header.seq, 0);
  EXPECT_EQ(got[1].header.seq, 1);
  EXPECT_EQ(got[1].step, 5);
  EXPECT_EQ(got[1].num_members, 2);
  EXPECT_EQ(a.stats()[TeamChannel::kBarrier].published, 2u);
  EXPECT_EQ(b.stats()[TeamChannel::kBarrier].received, 2u);
  EXPECT_EQ(b.stats()[TeamChannel::kBarrier].received_bytes,
            a.stats()[TeamChannel::kBarrier].published_bytes);
}

TEST(MemoryTransport, OwnMessagesAreIgnoredNotDropped) {
  auto bus = std::make_shared<MemoryBus>();
  MemoryTransport a(bus, config(1));
  int calls = 0;
  a.subscribe<dtpp_lcm::heartbeat_t>([&](const dtpp_lcm::heartbeat_t&) { ++calls; });
  ASSERT_EQ(a.publish(heartbeat(1)), PublishStatus::kSent);
  drain(a);
  EXPECT_EQ(calls, 0);
  const auto& s = a.stats()[TeamChannel::kHeartbeat];
  EXPECT_EQ(s.raw_received, 1u);
  EXPECT_EQ(s.ignored_own, 1u);
  EXPECT_EQ(s.dropped(), 0u);
}

TEST(MemoryTransport, ChannelsArePrefixedByTeamAndTeamsAreIsolated) {
  auto bus = std::make_shared<MemoryBus>();
  TransportConfig other = config(2);
  other.team = 4;
  MemoryTransport a(bus, config(1)), b(bus, other);
  EXPECT_EQ(a.channelName(TeamChannel::kBarrier), "DTPP_3_BARRIER");
  EXPECT_EQ(b.channelName(TeamChannel::kMaxSum), "DTPP_4_MAXSUM");
  int calls = 0;
  b.subscribe<dtpp_lcm::heartbeat_t>([&](const dtpp_lcm::heartbeat_t&) { ++calls; });
  a.publish(heartbeat(0));
  drain(b);
  EXPECT_EQ(calls, 0);
  EXPECT_EQ(b.stats().total().raw_received, 0u);  // never reached team 4's channel
}

// Crafted buffers on our own channel: each lands in the counter its defect names.
TEST(MemoryTransport, EveryDropReasonIsCounted) {
  auto bus = std::make_shared<MemoryBus>();
  MemoryTransport tool(bus, config(4)), b(bus, config(2));
  int calls = 0;
  b.subscribe<dtpp_lcm::heartbeat_t>([&](const dtpp_lcm::heartbeat_t&) { ++calls; });
  std::vector<std::pair<DropReason, std::string>> observed;
  b.setDropObserver([&](TeamChannel c, DropReason r, const char* detail) {
    EXPECT_EQ(c, TeamChannel::kHeartbeat);
    observed.emplace_back(r, detail);
  });

  const auto send = [&](dtpp_lcm::heartbeat_t m, const dtpp_lcm::header_t& h) {
    m.header = h;
    const auto bytes = encodeMessage(m);
    ASSERT_EQ(tool.publishRaw(TeamChannel::kHeartbeat, bytes.data(), bytes.size()),
              PublishStatus::kSent);
  };
  const TransportConfig cfg = config(1);
  send(heartbeat(1), makeHeader(cfg, 1, 0));  // valid: delivered
  TransportConfig foreign = cfg;
  foreign.team = 9;
  send(heartbeat(1), makeHeader(foreign, 1, 1));
  TransportConfig print = cfg;
  print.fingerprint = 0xbeef;
  send(heartbeat(1), makeHeader(print, 1, 2));
  auto version = makeHeader(cfg, 1, 3);
  version.protocol_version = kTeamProtocolVersion + 1;
  send(heartbeat(1), version);
  send(heartbeat(1), makeHeader(cfg, 7, 4));   // unknown sender
  send(heartbeat(1), makeHeader(cfg, 1, -5));  // negative sequence number
  auto off_grid = heartbeat(1);
  off_grid.cell.x = 8;
  send(off_grid, makeHeader(cfg, 1, 6));
  const std::uint8_t junk[5] = {1, 2, 3, 4, 5};
  tool.publishRaw(TeamChannel::kHeartbeat, junk, sizeof(junk));
  const auto barrier_bytes = encodeMessage(dtpp_lcm::barrier_t{});
  tool.publishRaw(TeamChannel::kHeartbeat, barrier_bytes.data(), barrier_bytes.size());

  drain(b);
  EXPECT_EQ(calls, 1);
  const auto& s = b.stats()[TeamChannel::kHeartbeat];
  EXPECT_EQ(s.raw_received, 9u);
  EXPECT_EQ(s.received, 1u);
  EXPECT_EQ(s.dropped_foreign_team, 1u);
  EXPECT_EQ(s.dropped_bad_fingerprint, 3u);  // fingerprint, version, LCM type hash
  EXPECT_EQ(s.dropped_out_of_range, 3u);     // sender, seq, cell
  EXPECT_EQ(s.dropped_malformed, 1u);
  EXPECT_EQ(s.raw_received, s.received + s.ignored_own + s.dropped());
  ASSERT_EQ(observed.size(), 8u);
  EXPECT_EQ(observed[0].first, DropReason::kForeignTeam);
  EXPECT_EQ(observed[1].second, "header.fingerprint differs");
  EXPECT_EQ(observed[2].second, "header.protocol_version differs");
  EXPECT_EQ(observed[3].second, "header.sender unknown");
  EXPECT_EQ(observed[5].second, "heartbeat.cell outside the grid");
  EXPECT_EQ(observed[6].first, DropReason::kMalformed);
  EXPECT_EQ(observed[7].second, "LCM type hash differs");
}

TEST(MemoryTransport, UserChecksRejectAsOutOfRange) {
  auto bus = std::make_shared<MemoryBus>();
  MemoryTransport a(bus, config(1)), b(bus, config(2));
  std::vector<int> steps;
  b.subscribe<dtpp_lcm::heartbeat_t>(
      [&](const dtpp_lcm::heartbeat_t& m) { steps.push_back(m.step); },
      [](const dtpp_lcm::heartbeat_t& m) { return m.step % 2 ? "odd step" : nullptr; });
  b.subscribe<dtpp_lcm::heartbeat_t>([&](const dtpp_lcm::heartbeat_t& m) {
    steps.push_back(100 + m.step);  // second handler, called after the first
  });
  for (int s = 0; s < 4; ++s) a.publish(heartbeat(s));
  drain(b);
  EXPECT_EQ(steps, (std::vector<int>{0, 100, 2, 102}));
  EXPECT_EQ(b.stats()[TeamChannel::kHeartbeat].dropped_out_of_range, 2u);
}

TEST(MemoryTransport, InvalidMessagesAreRejectedOnPublishWithoutUsingASequenceNumber) {
  auto bus = std::make_shared<MemoryBus>();
  MemoryTransport a(bus, config(1)), b(bus, config(2));
  std::vector<std::int64_t> seqs;
  b.subscribe<dtpp_lcm::heartbeat_t>(
      [&](const dtpp_lcm::heartbeat_t& m) { seqs.push_back(m.header.seq); });
  auto bad = heartbeat(0);
  bad.cell.y = -3;
  EXPECT_EQ(a.publish(bad), PublishStatus::kRejected);
  EXPECT_STREQ(a.lastPublishError(), "heartbeat.cell outside the grid");
  EXPECT_EQ(a.publish(heartbeat(0)), PublishStatus::kSent);
  drain(b);
  EXPECT_EQ(seqs, (std::vector<std::int64_t>{0}));
  EXPECT_EQ(a.stats()[TeamChannel::kHeartbeat].publish_rejected, 1u);

  TransportConfig outsider = config(9);  // not in limits.agents
  MemoryTransport c(bus, outsider);
  EXPECT_EQ(c.publish(heartbeat(0)), PublishStatus::kRejected);
}

TEST(MemoryTransport, TooLargeMessagesAreNotSent) {
  auto bus = std::make_shared<MemoryBus>();
  TransportConfig cfg = config(1);
  cfg.max_message_bytes = 200;
  MemoryTransport a(bus, cfg);
  dtpp_lcm::state_transfer_t s{};
  s.receiver = -1;
  s.belief.assign(32, 1.0 / 32);  // 256 bytes of belief alone
  EXPECT_EQ(a.publish(s), PublishStatus::kTooLarge);
  s.belief.assign(4, 0.25);
  EXPECT_EQ(a.publish(s), PublishStatus::kSent);
}

TEST(MemoryTransport, SequenceGapsCountMissingMessages) {
  auto bus = std::make_shared<MemoryBus>();
  MemoryTransport tool(bus, config(4)), b(bus, config(2));
  b.subscribe<dtpp_lcm::heartbeat_t>([](const dtpp_lcm::heartbeat_t&) {});
  const auto send = [&](std::int64_t incarnation, std::int64_t seq) {
    TransportConfig cfg = config(1);
    cfg.incarnation = incarnation;
    auto m = heartbeat(0);
    m.header = makeHeader(cfg, 1, seq);
    const auto bytes = encodeMessage(m);
    tool.publishRaw(TeamChannel::kHeartbeat, bytes.data(), bytes.size());
  };
  send(1, 0);
  send(1, 1);
  send(1, 5);  // 2, 3, 4 missing
  send(1, 4);  // late: delivered, no accounting
  send(2, 0);  // restart: new incarnation starts over
  send(2, 2);  // 1 missing
  drain(b);
  EXPECT_EQ(b.stats()[TeamChannel::kHeartbeat].received, 6u);
  EXPECT_EQ(b.stats()[TeamChannel::kHeartbeat].sequence_gaps, 4u);
}

TEST(MemoryTransport, QueueCapacityBoundsWhatWaitsBetweenPolls) {
  auto bus = std::make_shared<MemoryBus>();
  TransportConfig small = config(2);
  small.queue_capacity = 10;
  MemoryTransport a(bus, config(1)), b(bus, small), c(bus, config(3));
  int got_b = 0, got_c = 0;
  b.subscribe<dtpp_lcm::heartbeat_t>([&](const dtpp_lcm::heartbeat_t&) { ++got_b; });
  c.subscribe<dtpp_lcm::heartbeat_t>([&](const dtpp_lcm::heartbeat_t&) { ++got_c; });
  for (int s = 0; s < 25; ++s) a.publish(heartbeat(s));
  drain(b);
  drain(c);
  EXPECT_EQ(got_b, 10);
  EXPECT_EQ(b.stats()[TeamChannel::kHeartbeat].dropped_queue_overflow, 15u);
  EXPECT_EQ(got_c, 25);  // default capacity 1024
  // After a poll the queue has room again.
  for (int s = 0; s < 10; ++s) a.publish(heartbeat(s));
  drain(b);
  EXPECT_EQ(got_b, 20);
}

TEST(MemoryTransport, PollTimesOutWithoutMessages) {
  auto bus = std::make_shared<MemoryBus>();
  MemoryTransport a(bus, config(1));
  a.subscribe<dtpp_lcm::heartbeat_t>([](const dtpp_lcm::heartbeat_t&) {});
  EXPECT_EQ(a.poll(milliseconds(0)).status, PollStatus::kTimeout);
  EXPECT_EQ(a.poll(milliseconds(5)).status, PollStatus::kTimeout);
  EXPECT_EQ(a.poll(milliseconds(-3)).status, PollStatus::kTimeout);
  EXPECT_FALSE(a.spinUntil([] { return false; }, milliseconds(10)));
  EXPECT_TRUE(a.spinUntil([] { return true; }, milliseconds(0)));
  // A zero timeout still polls once, so a message already queued is seen.
  MemoryTransport b(bus, config(2));
  b.publish(heartbeat(0));
  int got = 0;
  EXPECT_FALSE(a.spinUntil([&] { return got > 0; }, milliseconds(0)));  // no handler counts yet
  a.subscribe<dtpp_lcm::heartbeat_t>([&](const dtpp_lcm::heartbeat_t&) { ++got; });
  b.publish(heartbeat(1));
  EXPECT_TRUE(a.spinUntil([&] { return got > 0; }, milliseconds(0)));
}

TEST(MemoryTransport, HandlerExceptionsPropagateAndKeepTheRestQueued) {
  auto bus = std::make_shared<MemoryBus>();
  MemoryTransport a(bus, config(1)), b(bus, config(2));
  std::vector<int> steps;
  b.subscribe<dtpp_lcm::heartbeat_t>([&](const dtpp_lcm::heartbeat_t& m) {
    if (m.step == 1) throw std::runtime_error("handler failed");
    steps.push_back(m.step);
  });
  for (int s = 0; s < 3; ++s) a.publish(heartbeat(s));
  EXPECT_THROW(b.poll(milliseconds(0)), std::runtime_error);
  EXPECT_EQ(steps, (std::vector<int>{0}));
  b.poll(milliseconds(0));
  EXPECT_EQ(steps, (std::vector<int>{0, 2}));
}

TEST(MemoryTransport, HandlersMayPublishAndSubscribeButNotPoll) {
  auto bus = std::make_shared<MemoryBus>();
  MemoryTransport a(bus, config(1)), b(bus, config(2));
  int acks = 0;
  a.subscribe<dtpp_lcm::ack_t>([&](const dtpp_lcm::ack_t&) { ++acks; });
  b.subscribe<dtpp_lcm::heartbeat_t>([&](const dtpp_lcm::heartbeat_t& m) {
    dtpp_lcm::ack_t ack = transferAck(m.header.sender, m.step);
    EXPECT_EQ(b.publish(ack), PublishStatus::kSent);
    b.subscribe<dtpp_lcm::barrier_t>([](const dtpp_lcm::barrier_t&) {});
    if (m.step == 1) b.poll(milliseconds(0));
  });
  a.publish(heartbeat(0));
  drain(b);
  drain(a);
  EXPECT_EQ(acks, 1);
  a.publish(heartbeat(1));
  EXPECT_THROW(b.poll(milliseconds(0)), std::logic_error);
}

TEST(MemoryTransport, InvalidConfigurationIsAnInputError) {
  auto bus = std::make_shared<MemoryBus>();
  TransportConfig c = config(1);
  c.team = -1;
  EXPECT_THROW(MemoryTransport(bus, c), InputError);
  c = config(1);
  c.loss.receive_drop_rate = 1.5;
  EXPECT_THROW(MemoryTransport(bus, c), InputError);
  c = config(1);
  c.queue_capacity = 0;
  EXPECT_THROW(MemoryTransport(bus, c), InputError);
  c = config(1);
  c.limits.grid_width = 0;
  EXPECT_THROW(MemoryTransport(bus, c), InputError);
}

// Four endpoints in four threads run a lock-step barrier for 200 steps: each publishes its step
// once and waits until it holds step s from all three others. Exercises the bus's thread safety:
// a lost message stalls (caught by the timeout), a duplicated one breaks the exact counts.
TEST(MemoryTransport, ThreadedLockStepBarrier) {
  auto bus = std::make_shared<MemoryBus>();
  constexpr int kSteps = 200;
  constexpr int kRobots = 4;
  std::vector<std::unique_ptr<MemoryTransport>> ts;
  std::vector<std::map<int, int>> seen(kRobots);  // per endpoint: step -> peers heard from
  for (int i = 0; i < kRobots; ++i) {
    ts.push_back(std::make_unique<MemoryTransport>(bus, config(i + 1)));
    ts[i]->subscribe<dtpp_lcm::heartbeat_t>(
        [&seen, i](const dtpp_lcm::heartbeat_t& m) { ++seen[i][m.step]; });
  }
  std::atomic<int> failures{0};
  std::vector<std::thread> threads;
  for (int i = 0; i < kRobots; ++i) {
    threads.emplace_back([&, i] {
      for (int s = 0; s < kSteps; ++s) {
        ts[i]->publish(heartbeat(s));
        if (!ts[i]->spinUntil([&] { return seen[i][s] >= kRobots - 1; }, milliseconds(20000))) {
          ++failures;
          return;
        }
      }
    });
  }
  for (auto& th : threads) th.join();
  EXPECT_EQ(failures.load(), 0);
  for (int i = 0; i < kRobots; ++i) {
    ts[i]->poll(milliseconds(0));  // late messages of the last step
    const auto& s = ts[i]->stats()[TeamChannel::kHeartbeat];
    EXPECT_EQ(s.received, static_cast<std::uint64_t>(kSteps * (kRobots - 1)));
    EXPECT_EQ(s.ignored_own, static_cast<std::uint64_t>(kSteps));
    EXPECT_EQ(s.dropped() + s.dropped_queue_overflow, 0u);
    for (int step = 0; step < kSteps; ++step) EXPECT_EQ(seen[i][step], kRobots - 1);
  }
}

}  // namespace
}  // namespace dtpp
