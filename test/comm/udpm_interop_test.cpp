// dtpp's own udpm receiver against real LCM 1.3.1 over UDP multicast (issue 13): LCM's short and
// fragmented messages are received bit-exactly, datagrams made by udpmDatagrams are understood by
// an LCM subscriber (the wire format is LCM's), LcmTransport never starts LCM's receive thread,
// and the LCM 1.3.1 crash pair leaves a receiving LcmTransport working. Skips itself unless run
// in a private loopback-only namespace: launch_scripts/netns_run.sh <this binary>.

#include <arpa/inet.h>
#include <dirent.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <lcm/lcm-cpp.hpp>

#include "dtpp/comm/lcm_transport.hpp"
#include "dtpp/comm/multicast_route.hpp"
#include "dtpp/comm/udpm_receiver.hpp"
#include "dtpp/comm/udpm_wire.hpp"

namespace dtpp {
namespace {

using std::chrono::milliseconds;

#define DTPP_REQUIRE_NETNS()                                                               \
  do {                                                                                     \
    if (!onlyLoopbackNamespace() ||                                                        \
        !checkMulticastRoute(parseLcmUrl(kDefaultLcmUrl).group_host_order).ok) {           \
      GTEST_SKIP() << "needs a private loopback-only namespace with the multicast route: " \
                      "launch_scripts/netns_run.sh <this binary>";                         \
    }                                                                                      \
  } while (0)

std::string url(int port) {
  return "udpm://239.255.76.67:" + std::to_string(port) + "?ttl=0";
}

std::vector<std::uint8_t> pattern(std::size_t n) {
  std::vector<std::uint8_t> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<std::uint8_t>(i * 13 + (i >> 9));
  return v;
}

// Threads of this process other than dtpp's own udpm receive threads ("dtpp_udpm_rx").
int foreignThreadCount() {
  int n = 0;
  if (DIR* d = opendir("/proc/self/task")) {
    while (dirent* e = readdir(d)) {
      if (e->d_name[0] == '.') continue;
      std::ifstream comm(std::string("/proc/self/task/") + e->d_name + "/comm");
      std::string name;
      std::getline(comm, name);
      n += name != "dtpp_udpm_rx";
    }
    closedir(d);
  }
  return n;
}

// One socket for all datagrams: LCM and UdpmReceiver key fragments by source address and port.
void sendRaw(int port, const std::vector<std::uint8_t>& d) {
  static const int fd = [] {
    const int s = ::socket(AF_INET, SOCK_DGRAM, 0);
    const unsigned char ttl = 0;
    ::setsockopt(s, IPPROTO_IP, IP_MULTICAST_TTL, &ttl, sizeof(ttl));
    return s;
  }();
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(parseLcmUrl(url(port)).group_host_order);
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  ASSERT_GE(::sendto(fd, d.data(), d.size(), 0, reinterpret_cast<sockaddr*>(&a), sizeof(a)), 0);
}

TEST(UdpmInterop, ReceivesLcmShortAndFragmentedMessages) {
  DTPP_REQUIRE_NETNS();
  const int port = 7771;
  UdpmReceiver rx(parseLcmUrl(url(port)), 4 << 20);
  rx.addChannel("A_CHANNEL", 3);
  lcm::LCM lcm(url(port));
  ASSERT_TRUE(lcm.good());
  std::vector<std::vector<std::uint8_t>> got;
  const auto sink = [&](int tag, const std::uint8_t* d, std::size_t n) {
    EXPECT_EQ(tag, 3);
    got.emplace_back(d, d + n);
  };
  for (const std::size_t size : {std::size_t{10}, std::size_t{65000}, std::size_t{300000}}) {
    const auto msg = pattern(size);
    ASSERT_EQ(lcm.publish("A_CHANNEL", msg.data(), static_cast<unsigned>(msg.size())), 0);
    ASSERT_EQ(lcm.publish("OTHER", msg.data(), static_cast<unsigned>(msg.size())), 0);
    got.clear();
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (got.empty() && std::chrono::steady_clock::now() < deadline)
      rx.receive(milliseconds(100), 1000, sink);
    ASSERT_EQ(got.size(), 1u) << size;
    EXPECT_EQ(got[0], msg) << size;
  }
  EXPECT_GT(rx.stats().fragments.completed, 0u);
  EXPECT_GT(rx.stats().fragments.unwanted + rx.stats().unwanted_short, 0u);
}

TEST(UdpmInterop, LcmUnderstandsUdpmDatagrams) {
  DTPP_REQUIRE_NETNS();
  const int port = 7772;
  lcm::LCM lcm(url(port));
  ASSERT_TRUE(lcm.good());
  std::vector<std::vector<std::uint8_t>> got;
  struct H {
    std::vector<std::vector<std::uint8_t>>* got;
    void on(const lcm::ReceiveBuffer* rb, const std::string&) {
      const auto* p = static_cast<const std::uint8_t*>(rb->data);
      got->emplace_back(p, p + rb->data_size);
    }
  } h{&got};
  lcm.subscribe("B_CHANNEL", &H::on, &h);
  for (const std::size_t size : {std::size_t{10}, std::size_t{200000}}) {
    const auto msg = pattern(size);
    got.clear();
    for (const auto& d : udpmDatagrams(5, "B_CHANNEL", msg.data(), msg.size())) sendRaw(port, d);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (got.empty() && std::chrono::steady_clock::now() < deadline) lcm.handleTimeout(100);
    ASSERT_EQ(got.size(), 1u) << size;
    EXPECT_EQ(got[0], msg) << size;
  }
}

TransportConfig cfg(AgentId self) {
  TransportConfig c;
  c.self_id = self;
  c.limits.agents = {1, 2};
  c.limits.grid_width = 8;
  c.limits.grid_height = 8;
  TeamKey k{};
  k[0] = 42;
  c.auth.key = k;
  return c;
}

// LcmTransport receives through UdpmReceiver: LCM's receive thread (which holds the fragment
// bug) never starts, the crash pair is refused, and signed traffic still arrives.
TEST(UdpmInterop, LcmTransportSurvivesTheLcmCrashPair) {
  DTPP_REQUIRE_NETNS();
  const int port = 7773;
  LcmTransportOptions o;
  o.url = url(port);
  const int before = foreignThreadCount();
  LcmTransport a(cfg(1), o), b(cfg(2), o);
  int got = 0;
  b.subscribe<dtpp_lcm::heartbeat_t>([&](const dtpp_lcm::heartbeat_t& h) { got += h.step; });
  EXPECT_EQ(foreignThreadCount(), before) << "LCM started a receive thread";
  const std::vector<std::uint8_t> junk(64, 0x41);
  const std::string channel = b.channelName(TeamChannel::kHeartbeat);
  for (int i = 0; i < 50; ++i) {
    sendRaw(port, udpmFragmentDatagram(i, 100, 0, 0, 2, channel, junk.data(), 10));
    sendRaw(port, udpmFragmentDatagram(i, 100, 0xFFFFFFF0u, 1, 2, "", junk.data(), 64));
  }
  dtpp_lcm::heartbeat_t h{};
  h.step = 7;
  h.cell = {1, 1};
  ASSERT_EQ(a.publish(h), PublishStatus::kSent);
  b.spinUntil([&] { return got > 0; }, milliseconds(3000));
  EXPECT_EQ(got, 7);
  ASSERT_TRUE(b.receiverStats());
  EXPECT_EQ(b.receiverStats()->fragments.invalid, 50u);
  EXPECT_EQ(b.stats()[TeamChannel::kHeartbeat].received, 1u);
}

}  // namespace
}  // namespace dtpp
