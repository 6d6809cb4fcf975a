// The up-front multicast route check and the LCM URL parser, on crafted route tables.

#include <gtest/gtest.h>

#include <net/if.h>

#include <string>

#include "dtpp/comm/lcm_url.hpp"
#include "dtpp/comm/multicast_route.hpp"
#include "dtpp/core/error.hpp"

namespace dtpp {
namespace {

// 239.255.76.67, LCM's default group.
constexpr std::uint32_t kGroup = (239u << 24) | (255u << 16) | (76u << 8) | 67u;

const std::string kTitle =
    "Iface\tDestination\tGateway \tFlags\tRefCnt\tUse\tMetric\tMask\t\tMTU\tWindow\tIRTT\n";
// Lines as the kernel prints them on this (little-endian) host; the check must not depend on it.
const std::string kMulticastOnLo = "lo\t000000E0\t00000000\t0001\t0\t0\t0\t000000F0\t0\t0\t0\n";
const std::string kDefaultViaEth = "eth0\t00000000\t0100A8C0\t0003\t0\t0\t100\t00000000\t0\t0\t0\n";
const std::string kBlackhole = "*\t000000E0\t00000000\t0001\t0\t0\t0\t000000F0\t0\t0\t0\n";
const std::string kPrivateNet = "eth0\t0000000A\t00000000\t0001\t0\t0\t0\t000000FF\t0\t0\t0\n";

int allUp(const std::string&) {
  return IFF_UP | IFF_MULTICAST;
}

TEST(MulticastRoute, MulticastRouteOnLoopbackIsOk) {
  const auto r = checkMulticastRoute(kTitle + kMulticastOnLo, kGroup, allUp);
  EXPECT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.iface, "lo");
}

TEST(MulticastRoute, NoRouteIsReportedWithTheFix) {
  for (const std::string& table : {kTitle, kTitle + kPrivateNet, std::string()}) {
    const auto r = checkMulticastRoute(table, kGroup, allUp);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.message.find("no IPv4 route"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("239.255.76.67"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("ip route add 224.0.0.0/4 dev lo"), std::string::npos);
  }
}

TEST(MulticastRoute, LongestPrefixWinsOverTheDefaultRoute) {
  EXPECT_EQ(checkMulticastRoute(kTitle + kDefaultViaEth, kGroup, allUp).iface, "eth0");
  const auto r = checkMulticastRoute(kTitle + kDefaultViaEth + kMulticastOnLo, kGroup, allUp);
  EXPECT_TRUE(r.ok);
  EXPECT_EQ(r.iface, "lo");
}

TEST(MulticastRoute, BlackholeDownAndNotUpRoutesFail) {
  const auto hole = checkMulticastRoute(kTitle + kBlackhole, kGroup, allUp);
  EXPECT_FALSE(hole.ok);
  EXPECT_NE(hole.message.find("blackhole"), std::string::npos);
  const auto down =
      checkMulticastRoute(kTitle + kMulticastOnLo, kGroup, [](const std::string&) { return 0; });
  EXPECT_FALSE(down.ok);
  EXPECT_NE(down.message.find("'lo', which is down"), std::string::npos);
  const std::string not_up = "lo\t000000E0\t00000000\t0000\t0\t0\t0\t000000F0\t0\t0\t0\n";
  EXPECT_FALSE(checkMulticastRoute(kTitle + not_up, kGroup, allUp).ok);
  // Unknown interface flags (-1) do not fail the check.
  EXPECT_TRUE(checkMulticastRoute(kTitle + kMulticastOnLo, kGroup, [](const std::string&) {
                return -1;
              }).ok);
}

TEST(MulticastRoute, GarbageLinesAreIgnored) {
  const std::string table =
      kTitle + "lo zz yy\n\n" + "lo\tXYZ\t0\t1\t0\t0\t0\t0\n" + kMulticastOnLo;
  EXPECT_TRUE(checkMulticastRoute(table, kGroup, allUp).ok);
}

TEST(LcmUrl, DefaultAndValidUrls) {
  const LcmUrl d = parseLcmUrl("");
  EXPECT_EQ(d.provider, LcmUrl::Provider::kUdpm);
  EXPECT_EQ(d.group, "239.255.76.67");
  EXPECT_EQ(d.group_host_order, kGroup);
  EXPECT_EQ(d.port, 7667);
  EXPECT_EQ(d.ttl, 0);
  const LcmUrl u = parseLcmUrl("udpm://224.1.2.3:1?ttl=1&recv_buf_size=1000000");
  EXPECT_EQ(u.port, 1);
  EXPECT_EQ(u.ttl, 1);
  EXPECT_EQ(u.recv_buf_size, 1000000);
  EXPECT_EQ(d.recv_buf_size, 0);
  EXPECT_EQ(parseLcmUrl("udpm://239.0.0.1:65535").ttl, 0);
  EXPECT_EQ(parseLcmUrl("memq://").provider, LcmUrl::Provider::kMemq);
}

TEST(LcmUrl, BadUrlsNameTheProblem) {
  const std::pair<const char*, const char*> cases[] = {
      {"tcpq://127.0.0.1:7700", "unsupported LCM provider"},
      {"udpm://10.0.0.1:7667", "not a multicast group"},
      {"udpm://239.255.76.67", "missing ':PORT'"},
      {"udpm://239.255.76.67:0", "port"},
      {"udpm://239.255.76.67:70000", "port"},
      {"udpm://239.255.76.67:-5", "port"},
      {"udpm://239.255.76:7667", "not a dotted IPv4"},
      {"udpm://239.255.76.67:7667?ttl=256", "ttl"},
      {"udpm://239.255.76.67:7667?ttl=", "ttl"},
      {"udpm://239.255.76.67:7667?ttl", "key=value"},
      {"memq://x", "unsupported"},
      {"udpm://239.255.76.67:7667?recv_buf_size=0", "recv_buf_size"},
  };
  for (const auto& c : cases) {
    try {
      parseLcmUrl(c.first);
      ADD_FAILURE() << "accepted " << c.first;
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), "lcm_url");
      EXPECT_EQ(e.value(), c.first);
      EXPECT_NE(std::string(e.what()).find(c.second), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace dtpp
