// LCM transport benchmark (issue 6): round-trip latency of team messages over UDP multicast on
// loopback between two processes (median, p99), the in-process cost of the transport pipeline
// (encode + decode + checks), and the wire sizes of typical max-sum batches for 2, 4 and 8
// robots. Must run inside a private network namespace:
//   launch_scripts/netns_run.sh <build>/devel/lib/dtpp/bench_comm [--round-trips N]

#include <sys/wait.h>
#include <unistd.h>

#include <signal.h>
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "bench_clock.hpp"
#include "dtpp/comm/lcm_transport.hpp"
#include "dtpp/comm/memory_transport.hpp"
#include "dtpp/comm/multicast_route.hpp"
#include "dtpp/comm/transport_error.hpp"

namespace {

using namespace dtpp;
using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

constexpr int kStop = 999999;

TransportConfig config(AgentId self, int robots) {
  TransportConfig c;
  c.team = 1;
  c.self_id = self;
  c.fingerprint = 1;
  for (AgentId id = 0; id < robots; ++id) c.limits.agents.push_back(id);
  return c;
}

// Max-sum batch of robot `sender` in a team of n robots with k tasks, in the binary message form
// of the core max-sum (dtpp::QMessage / RMessage: two doubles, chose and not_chose, per entry).
// dense:  J_k = every robot (the paper's default); robot 0, the lowest id, hosts every factor and
//         sends r_{k->i} to the n-1 others for each task; every other robot sends q_{i->k} to it.
// sparse: task k has candidates {k, k+1 mod n}; its factor lives on the lower id of the two.
dtpp_lcm::maxsum_batch_t typicalBatch(int n, int k, AgentId sender, bool dense) {
  dtpp_lcm::maxsum_batch_t b{};
  b.step = 3;
  b.iteration = 7;
  b.changed = 1;
  std::mt19937_64 rng(static_cast<std::uint64_t>(sender));
  std::uniform_real_distribution<double> value(-10.0, 10.0);
  const auto entry = [&](std::int8_t kind, AgentId receiver, int task, int domain) {
    dtpp_lcm::maxsum_entry_t e{};
    e.kind = kind;
    e.receiver = receiver;
    e.task = task;
    for (int v = 0; v < domain; ++v) e.values.push_back(value(rng));
    b.entries.push_back(e);
  };
  for (int t = 0; t < k; ++t) {
    if (dense) {
      if (sender == 0) {
        for (AgentId j = 1; j < n; ++j) entry(dtpp_lcm::maxsum_entry_t::KIND_R, j, t, 2);
      } else {
        entry(dtpp_lcm::maxsum_entry_t::KIND_Q, 0, t, 2);
      }
    } else {
      const AgentId a = t % n, c = (t + 1) % n;
      const AgentId host = std::min(a, c), other = std::max(a, c);
      if (sender == host) entry(dtpp_lcm::maxsum_entry_t::KIND_R, other, t, 2);
      if (sender == other) entry(dtpp_lcm::maxsum_entry_t::KIND_Q, host, t, 2);
    }
  }
  normalizeCounts(b);
  return b;
}

// LCM udpm datagram of a small message: 4 magic + 4 sequence + channel + NUL + payload.
std::size_t datagramBytes(const std::string& channel, std::size_t payload) {
  return 8 + channel.size() + 1 + payload;
}

struct Percentiles {
  double median_us, p99_us, max_us;
};

Percentiles percentiles(const std::vector<double>& v) {
  return {bench::quantile(v, 0.5), bench::quantile(v, 0.99), bench::quantile(v, 1.0)};
}

void printSizes() {
  std::printf("## Max-sum batch sizes (bytes)\n\n");
  std::printf(
      "Per iteration of one step, binary messages (2 doubles per q or r). Payload = the\n"
      "LCM-encoded message; a datagram adds LCM's small-message header and the channel name\n"
      "(UDP/IP headers not counted). Dense: J_k = all robots, every factor on robot 0. Sparse:\n"
      "J_k = {k, k+1 mod n}, factor on the lower id.\n\n");
  std::printf(
      "| robots | tasks | J_k | largest batch payload | smallest batch payload | "
      "datagrams | datagram bytes / iteration |\n|---|---|---|---|---|---|---|\n");
  const std::string channel = teamChannelName(1, TeamChannel::kMaxSum);
  for (const bool dense : {true, false}) {
    for (const int n : {2, 4, 8}) {
      const int k = dense ? std::max(1, n / 2) : n;
      std::size_t largest = 0, smallest = 0, total = 0;
      int datagrams = 0;
      for (AgentId i = 0; i < n; ++i) {
        auto b = typicalBatch(n, k, i, dense);
        if (b.entries.empty()) continue;
        b.header = dtpp_lcm::header_t{};
        const auto size = static_cast<std::size_t>(b.getEncodedSize());
        largest = std::max(largest, size);
        smallest = datagrams == 0 ? size : std::min(smallest, size);
        total += datagramBytes(channel, size);
        ++datagrams;
      }
      std::printf("| %d | %d | %s | %zu | %zu | %d | %zu |\n", n, k,
                  dense ? "all robots" : "2 robots", largest, smallest, datagrams, total);
    }
  }
  dtpp_lcm::barrier_t barrier{};
  barrier.members = {0, 1, 2, 3, 4, 5, 6, 7};
  barrier.acks = barrier.members;
  normalizeCounts(barrier);
  dtpp_lcm::heartbeat_t beat{};
  std::printf(
      "\nOther messages: barrier (8 members, 8 acks) %d bytes, heartbeat %d bytes, "
      "header %d bytes of each.\n\n",
      barrier.getEncodedSize(), beat.getEncodedSize(),
      dtpp_lcm::header_t{}._getEncodedSizeNoHash());
}

void printPipelineCost(int reps) {
  // One thread, one bus: publish (normalise, stamp, check, encode, copy) + poll (decode, check,
  // dispatch) of the 8-robot dense host batch.
  auto bus = std::make_shared<MemoryBus>();
  MemoryTransport a(bus, config(0, 8)), b(bus, config(1, 8));
  int got = 0;
  b.subscribe<dtpp_lcm::maxsum_batch_t>([&](const dtpp_lcm::maxsum_batch_t&) { ++got; });
  const auto batch = typicalBatch(8, 4, 0, true);
  std::vector<double> us;
  for (int r = 0; r < reps; ++r) {
    const auto t0 = Clock::now();
    a.publish(batch);
    b.poll(milliseconds(0));
    us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
  }
  const auto p = percentiles(us);
  std::printf(
      "## In-process pipeline (MemoryTransport)\n\nPublish + poll of the 8-robot host "
      "batch (%d entries, %d bytes), %d reps: median %.2f us, p99 %.2f us.\n\n",
      batch.num_entries, batch.getEncodedSize(), reps, p.median_us, p.p99_us);
}

[[noreturn]] void echoChild(const std::string& url) {
  alarm(300);
  try {
    LcmTransportOptions o;
    o.url = url;
    LcmTransport t(config(1, 8), o);
    bool stop = false;
    t.subscribe<dtpp_lcm::heartbeat_t>([&](const dtpp_lcm::heartbeat_t& m) {
      if (m.step == kStop) stop = true;
      t.publish(m);  // echoed with our own header
    });
    t.subscribe<dtpp_lcm::maxsum_batch_t>([&](const dtpp_lcm::maxsum_batch_t& m) { t.publish(m); });
    t.spinUntil([&] { return stop; }, milliseconds(280000));
    _exit(0);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "echo child: %s\n", e.what());
    _exit(2);
  }
}

template <class Msg>
Percentiles roundTrips(LcmTransport& t, Msg msg, int n, int* lost) {
  int replies = 0;
  std::int32_t expect = -1;
  t.subscribe<Msg>([&](const Msg& m) {
    if (m.step == expect) ++replies;
  });
  std::vector<double> us;
  *lost = 0;
  for (int i = -100; i < n; ++i) {  // 100 warm-up round trips
    msg.step = expect = 10 + (i + 100);
    const int before = replies;
    const auto t0 = Clock::now();
    t.publish(msg);
    if (!t.spinUntil([&] { return replies > before; }, milliseconds(1000))) {
      ++*lost;
      continue;
    }
    if (i >= 0) us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
  }
  return percentiles(us);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"dtpp LCM transport benchmark (run inside launch_scripts/netns_run.sh)"};
  int n = 5000;
  std::string url = "udpm://239.255.76.67:7690?ttl=0";
  app.add_option("--round-trips", n, "measured round trips per message type")
      ->check(CLI::Range(10, 1000000));
  app.add_option("--url", url, "LCM URL");
  CLI11_PARSE(app, argc, argv);

  printSizes();
  printPipelineCost(20000);

  if (!onlyLoopbackNamespace() || !checkMulticastRoute(parseLcmUrl(url).group_host_order).ok) {
    std::fprintf(stderr,
                 "bench_comm: round trips need a private loopback-only network namespace with "
                 "the multicast route; run: launch_scripts/netns_run.sh %s\n",
                 argv[0]);
    return 2;
  }
  const pid_t child = fork();
  if (child == 0) echoChild(url);
  int status = 0;
  try {
    LcmTransportOptions o;
    o.url = url;
    LcmTransport t(config(0, 8), o);
    // Wait for the child to be up.
    bool up = false;
    t.subscribe<dtpp_lcm::heartbeat_t>([&](const dtpp_lcm::heartbeat_t& m) { up |= m.step == 1; });
    for (int i = 0; i < 100 && !up; ++i) {
      dtpp_lcm::heartbeat_t h{};
      h.step = 1;
      t.publish(h);
      t.spinUntil([&] { return up; }, milliseconds(50));
    }
    if (!up) throw TransportError("echo child did not answer");

    std::printf("## LCM round trip on loopback (udpm, ttl=0, two processes)\n\n");
    std::printf(
        "Publish -> peer's LcmTransport decodes, checks, re-publishes -> ours decodes "
        "and checks; %d round trips after 100 warm-up.\n\n",
        n);
    std::printf(
        "| message | bytes | median us | p99 us | max us | lost |\n|---|---|---|---|---|---|\n");
    int lost = 0;
    dtpp_lcm::heartbeat_t beat{};
    const auto hp = roundTrips(t, beat, n, &lost);
    std::printf("| heartbeat | %d | %.1f | %.1f | %.1f | %d |\n", beat.getEncodedSize(),
                hp.median_us, hp.p99_us, hp.max_us, lost);
    auto batch = typicalBatch(8, 4, 0, true);
    const auto bp = roundTrips(t, batch, n, &lost);
    std::printf("| max-sum batch, 8 robots (host) | %d | %.1f | %.1f | %.1f | %d |\n",
                batch.getEncodedSize(), bp.median_us, bp.p99_us, bp.max_us, lost);
    std::printf("\nSelf-test round trip at start-up: %lld us.\n",
                static_cast<long long>(t.selfTestTime().count()));
    dtpp_lcm::heartbeat_t stop{};
    stop.step = kStop;
    for (int i = 0; i < 3; ++i) t.publish(stop);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_comm: %s\n", e.what());
    kill(child, SIGKILL);
    waitpid(child, &status, 0);
    return 1;
  }
  waitpid(child, &status, 0);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? 0 : 1;
}
