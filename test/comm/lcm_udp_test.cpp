// Two processes exchanging team messages over real LCM UDP multicast on loopback. Runs only in
// a private, loopback-only network namespace with the multicast route, i.e. through
//   launch_scripts/netns_run.sh <build>/devel/lib/dtpp/dtpp_lcm_udp_test
// and skips itself anywhere else (the project never touches a real network). The last test needs
// the namespace WITHOUT the route: launch_scripts/netns_run.sh --no-route <binary>.

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <random>

#include "dtpp/comm/fuzz.hpp"
#include "dtpp/comm/lcm_transport.hpp"
#include "dtpp/comm/multicast_route.hpp"
#include "dtpp/comm/transport_error.hpp"
#include "wire_fixtures.hpp"

namespace dtpp {
namespace {

using test::transferAck;

using std::chrono::milliseconds;

constexpr int kStopStep = 999999;

bool multicastNamespaceReady(std::string* why) {
  if (!onlyLoopbackNamespace()) {
    *why = "not inside a private loopback-only network namespace";
    return false;
  }
  const auto route = checkMulticastRoute(parseLcmUrl(kDefaultLcmUrl).group_host_order);
  if (!route.ok) *why = route.message;
  return route.ok;
}

#define DTPP_REQUIRE_MULTICAST_NETNS()                                                     \
  do {                                                                                     \
    std::string why;                                                                       \
    if (!multicastNamespaceReady(&why)) {                                                  \
      GTEST_SKIP() << why << " => run: launch_scripts/netns_run.sh <path to this binary>"; \
    }                                                                                      \
  } while (0)

std::string url(int port) {
  return "udpm://239.255.76.67:" + std::to_string(port) + "?ttl=0";
}

TransportConfig config(AgentId self) {
  TransportConfig c;
  c.team = 11;
  c.self_id = self;
  c.incarnation = 1000 + self;
  c.fingerprint = 4242;
  c.limits.agents = {1, 2};
  c.limits.grid_width = 20;
  c.limits.grid_height = 20;
  return c;
}

// What the child reports through a pipe when it stops.
struct ChildReport {
  std::uint64_t heartbeats = 0;
  std::uint64_t batches = 0;
  ChannelCounters total;
};

// The echo robot (id 2): acks heartbeats, echoes max-sum batches, stops on a barrier at
// kStopStep. Exits 0 after writing its report, 2 if the transport could not start.
[[noreturn]] void runEchoChild(int port, double drop_rate, int report_fd) {
  alarm(120);  // never outlive a crashed parent
  try {
    TransportConfig c = config(2);
    c.loss.receive_drop_rate = drop_rate;
    c.loss.seed = 3;
    LcmTransportOptions o;
    o.url = url(port);
    LcmTransport t(c, o);
    ChildReport report;
    bool stop = false;
    t.subscribe<dtpp_lcm::heartbeat_t>([&](const dtpp_lcm::heartbeat_t& m) {
      ++report.heartbeats;
      dtpp_lcm::ack_t ack = transferAck(m.header.sender, m.step);
      t.publish(ack);
    });
    t.subscribe<dtpp_lcm::maxsum_batch_t>([&](const dtpp_lcm::maxsum_batch_t& m) {
      ++report.batches;
      // Entries unchanged: retargeting them all to the sender could repeat a (kind, receiver,
      // task), which checkMessage refuses (issue 13).
      t.publish(m);
    });
    t.subscribe<dtpp_lcm::barrier_t>(
        [&](const dtpp_lcm::barrier_t& m) { stop = stop || m.step == kStopStep; });
    t.spinUntil([&] { return stop; }, milliseconds(60000));
    t.poll(milliseconds(0));
    report.total = t.stats().total();
    const bool written = ::write(report_fd, &report, sizeof(report)) == sizeof(report);
    _exit(stop && written ? 0 : 1);
  } catch (...) {
    _exit(2);
  }
}

class EchoPeer {
 public:
  EchoPeer(int port, double drop_rate) {
    int fds[2];
    if (::pipe(fds) != 0) throw std::runtime_error("pipe failed");
    pid_ = ::fork();
    if (pid_ == 0) {
      ::close(fds[0]);
      runEchoChild(port, drop_rate, fds[1]);
    }
    ::close(fds[1]);
    read_fd_ = fds[0];
  }
  ~EchoPeer() {
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
    ::close(read_fd_);
  }
  /// Waits for the child's report and exit status.
  bool finish(ChildReport* report, int* exit_code) {
    const bool got = ::read(read_fd_, report, sizeof(*report)) == sizeof(*report);
    int status = 0;
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
    *exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return got;
  }

 private:
  pid_t pid_ = -1;
  int read_fd_ = -1;
};

dtpp_lcm::heartbeat_t heartbeat(int step) {
  dtpp_lcm::heartbeat_t h{};
  h.step = step;
  return h;
}

// Re-sends heartbeat 0 until the child acks it: the child may still be starting.
bool handshake(LcmTransport& t, const std::vector<int>& acked) {
  for (int attempt = 0; attempt < 200; ++attempt) {
    t.publish(heartbeat(0));
    if (t.spinUntil([&] { return !acked.empty(); }, milliseconds(50))) return true;
  }
  return false;
}

void stopChild(LcmTransport& t) {
  dtpp_lcm::barrier_t stop{};
  stop.step = kStopStep;
  for (int i = 0; i < 5; ++i) {  // a few copies; the child stops on the first
    t.publish(stop);
    t.poll(milliseconds(10));
  }
}

TEST(LcmUdp, TwoProcessesExchangeOverMulticast) {
  DTPP_REQUIRE_MULTICAST_NETNS();
  const int port = 7701;
  EchoPeer child(port, 0.0);
  LcmTransportOptions o;
  o.url = url(port);
  LcmTransport t(config(1), o);
  EXPECT_GT(t.selfTestTime().count(), 0);
  EXPECT_EQ(t.effectiveUrl(), url(port));  // LCM only sends (issue 13): no recv_buf_size

  std::vector<int> acked;
  std::uint64_t all_acks = 0;
  std::vector<dtpp_lcm::maxsum_batch_t> echoes;
  t.subscribe<dtpp_lcm::ack_t>([&](const dtpp_lcm::ack_t& a) {
    EXPECT_EQ(a.addressee, 1);
    acked.push_back(a.step);
    ++all_acks;
  });
  t.subscribe<dtpp_lcm::maxsum_batch_t>(
      [&](const dtpp_lcm::maxsum_batch_t& m) { echoes.push_back(m); });
  ASSERT_TRUE(handshake(t, acked)) << "echo child never answered";
  t.poll(milliseconds(20));
  acked.clear();

  // Ping-pong: every heartbeat acked, in order.
  for (int s = 1; s <= 200; ++s) {
    t.publish(heartbeat(s));
    ASSERT_TRUE(
        t.spinUntil([&] { return !acked.empty() && acked.back() == s; }, milliseconds(5000)))
        << "no ack for step " << s;
  }
  EXPECT_EQ(acked.size(), 200u);

  // Max-sum batches come back bit-identical.
  std::mt19937_64 rng(8);
  std::vector<dtpp_lcm::maxsum_batch_t> sent;
  for (int i = 0; i < 300; ++i) {  // a burst: no waiting between publishes
    dtpp_lcm::maxsum_batch_t b{};
    b.header.sender = 1;
    randomizeMessage(b, t.config().limits, rng);
    b.step = 10;
    b.iteration = i;
    ASSERT_EQ(t.publish(b), PublishStatus::kSent);
    sent.push_back(b);
  }
  ASSERT_TRUE(t.spinUntil([&] { return echoes.size() >= sent.size(); }, milliseconds(10000)))
      << "only " << echoes.size() << " of " << sent.size() << " echoes";
  for (std::size_t i = 0; i < sent.size(); ++i) {
    ASSERT_EQ(echoes[i].iteration, sent[i].iteration);
    ASSERT_EQ(echoes[i].entries.size(), sent[i].entries.size());
    for (std::size_t k = 0; k < sent[i].entries.size(); ++k) {
      EXPECT_EQ(echoes[i].entries[k].values, sent[i].entries[k].values);
      EXPECT_EQ(echoes[i].entries[k].task, sent[i].entries[k].task);
    }
  }

  stopChild(t);
  ChildReport report;
  int code = -1;
  ASSERT_TRUE(child.finish(&report, &code));
  EXPECT_EQ(code, 0);
  t.poll(milliseconds(50));
  EXPECT_GE(report.heartbeats, 201u);  // the handshake may have repeated step 0
  EXPECT_EQ(all_acks, report.heartbeats);
  EXPECT_EQ(report.batches, 300u);
  EXPECT_EQ(report.total.dropped(), 0u);
  EXPECT_EQ(report.total.sequence_gaps, 0u);
  EXPECT_EQ(report.total.raw_received, report.total.received + report.total.ignored_own);
  EXPECT_EQ(t.stats().total().dropped(), 0u);
}

// Injected 20% receive loss in the child, over real UDP: the observed rate of the buffers the
// child got is within 5 binomial sigmas of 0.2, and exactly the delivered heartbeats are acked.
TEST(LcmUdp, InjectedLossOverMulticast) {
  DTPP_REQUIRE_MULTICAST_NETNS();
  const int port = 7702;
  constexpr double kP = 0.2;
  EchoPeer child(port, kP);
  LcmTransportOptions o;
  o.url = url(port);
  LcmTransport t(config(1), o);
  std::vector<int> acked;
  t.subscribe<dtpp_lcm::ack_t>([&](const dtpp_lcm::ack_t& a) { acked.push_back(a.step); });
  ASSERT_TRUE(handshake(t, acked));
  t.poll(milliseconds(20));
  constexpr int kN = 4000;
  for (int s = 1; s <= kN; ++s) {
    t.publish(heartbeat(s));
    if (s % 50 == 0) t.poll(milliseconds(2));  // pace: stay far below the socket buffers
  }
  t.spinUntil([] { return false; }, milliseconds(300));
  stopChild(t);
  ChildReport report;
  int code = -1;
  ASSERT_TRUE(child.finish(&report, &code));
  EXPECT_EQ(code, 0);
  const auto& s = report.total;
  EXPECT_EQ(s.raw_received, s.received + s.ignored_own + s.dropped());
  EXPECT_EQ(s.dropped() - s.dropped_injected, 0u);
  const double raw = static_cast<double>(s.raw_received - s.ignored_own);
  ASSERT_GT(raw, 0.95 * kN);
  EXPECT_NEAR(static_cast<double>(s.dropped_injected) / raw, kP,
              5.0 * std::sqrt(kP * (1 - kP) / raw));
  t.poll(milliseconds(50));
  EXPECT_EQ(acked.size(), report.heartbeats);
}

// LCM queues 30 messages per subscription by default and silently drops the rest: 500 buffers
// published before the first poll arrive completely with the raised capacity, and only 31 with
// LCM's default of 30. The loss is invisible to LCM's API; the sequence numbers reveal it.
TEST(LcmUdp, QueueCapacityDecidesWhatSurvivesABurst) {
  DTPP_REQUIRE_MULTICAST_NETNS();
  for (const int capacity : {1024, 30}) {
    TransportConfig c = config(1);
    c.queue_capacity = capacity;
    LcmTransportOptions o;
    o.url = url(7704);
    LcmTransport t(c, o);
    int got = 0;
    t.subscribe<dtpp_lcm::heartbeat_t>([&](const dtpp_lcm::heartbeat_t&) { ++got; });
    const TransportConfig peer = config(2);
    const auto send = [&](int i) {
      dtpp_lcm::heartbeat_t h{};
      h.header = makeHeader(peer, 2, i);
      h.step = i;
      const auto b = encodeMessage(h);
      t.publishRaw(TeamChannel::kHeartbeat, b.data(), b.size());
    };
    for (int i = 0; i < 500; ++i) send(i);
    ::usleep(300000);  // the receive thread queues (or drops) everything meanwhile
    while (t.poll(milliseconds(50)).status == PollStatus::kMessages) {
    }
    const int burst = got;
    send(500);  // a later message reveals the gap
    t.spinUntil([&] { return got > burst; }, milliseconds(2000));
    const auto& s = t.stats()[TeamChannel::kHeartbeat];
    if (capacity == 1024) {
      EXPECT_EQ(burst, 500);
      EXPECT_EQ(s.sequence_gaps, 0u);
    } else {
      // dtpp's receive thread (issue 13) keeps `capacity` messages per channel between polls,
      // as LCM's queue did (LCM 1.3.1 kept capacity + 1), and counts the rest.
      EXPECT_EQ(burst, 30);
      EXPECT_EQ(s.sequence_gaps, 500u - 30u);
      EXPECT_EQ(s.dropped_queue_overflow, 500u - 30u);
    }
    EXPECT_EQ(s.dropped(), 0u);
  }
}

// Inside a private namespace without the multicast route (netns_run.sh --no-route), the
// transport throws a TransportError that says how to fix it, at once instead of hanging.
TEST(LcmUdp, FailsFastWithoutMulticastRoute) {
  std::string why;
  if (!onlyLoopbackNamespace() || multicastNamespaceReady(&why)) {
    GTEST_SKIP() << "needs a private network namespace without the multicast route. Run: "
                    "launch_scripts/netns_run.sh --no-route <path to this binary>";
  }
  for (const bool check_route : {true, false}) {
    LcmTransportOptions o;
    o.url = url(7703);
    o.check_route = check_route;
    const auto start = std::chrono::steady_clock::now();
    try {
      LcmTransport t(config(1), o);
      ADD_FAILURE() << "LcmTransport started without a multicast route";
    } catch (const TransportError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("224.0.0.0/4"), std::string::npos) << msg;
      if (check_route) {
        EXPECT_NE(msg.find("no IPv4 route"), std::string::npos) << msg;
      }
    }
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
  }
}

}  // namespace
}  // namespace dtpp
