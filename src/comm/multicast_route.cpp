#include "dtpp/comm/multicast_route.hpp"

#include <arpa/inet.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <bitset>
#include <cstring>
#include <fstream>
#include <sstream>

namespace dtpp {
namespace {

constexpr unsigned kRtfUp = 0x0001;
constexpr unsigned kRtfReject = 0x0200;

std::string dotted(std::uint32_t host_order) {
  in_addr a{};
  a.s_addr = htonl(host_order);
  char buf[INET_ADDRSTRLEN] = {0};
  inet_ntop(AF_INET, &a, buf, sizeof(buf));
  return buf;
}

std::string fixHint() {
  return " Inside a private network namespace (unshare -n) run `ip link set lo up multicast on; "
         "ip route add 224.0.0.0/4 dev lo` (launch_scripts/netns_run.sh does this), or use "
         "lcm_url memq:// for a single process.";
}

int liveInterfaceFlags(const std::string& name) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) return -1;
  ifreq req{};
  std::strncpy(req.ifr_name, name.c_str(), IFNAMSIZ - 1);
  const int rc = ::ioctl(fd, SIOCGIFFLAGS, &req);
  ::close(fd);
  return rc < 0 ? -1 : static_cast<int>(static_cast<unsigned short>(req.ifr_flags));
}

}  // namespace

MulticastRouteCheck checkMulticastRoute(const std::string& route_table,
                                        std::uint32_t group_host_order,
                                        const std::function<int(const std::string&)>& iface_flags) {
  // /proc/net/route prints each __be32 as the host integer of its bytes, so compare against the
  // group in network byte order read the same way.
  const std::uint32_t group_raw = htonl(group_host_order);
  std::istringstream lines(route_table);
  std::string line;
  std::getline(lines, line);  // column titles
  bool found = false;
  std::string best_iface;
  unsigned best_flags = 0;
  int best_prefix = -1;
  long best_metric = 0;
  while (std::getline(lines, line)) {
    std::istringstream f(line);
    std::string iface, dest_s, gw_s, flags_s, refcnt, use, metric_s, mask_s;
    if (!(f >> iface >> dest_s >> gw_s >> flags_s >> refcnt >> use >> metric_s >> mask_s)) continue;
    std::uint32_t dest = 0, mask = 0;
    unsigned flags = 0;
    long metric = 0;
    try {
      dest = static_cast<std::uint32_t>(std::stoul(dest_s, nullptr, 16));
      mask = static_cast<std::uint32_t>(std::stoul(mask_s, nullptr, 16));
      flags = static_cast<unsigned>(std::stoul(flags_s, nullptr, 16));
      metric = std::stol(metric_s);
    } catch (...) {
      continue;
    }
    if (!(flags & kRtfUp) || (group_raw & mask) != (dest & mask)) continue;
    const int prefix = static_cast<int>(std::bitset<32>(mask).count());
    if (!found || prefix > best_prefix || (prefix == best_prefix && metric < best_metric)) {
      found = true;
      best_iface = iface;
      best_flags = flags;
      best_prefix = prefix;
      best_metric = metric;
    }
  }
  MulticastRouteCheck out;
  const std::string group = dotted(group_host_order);
  if (!found) {
    out.message = "no IPv4 route for the LCM multicast group " + group +
                  " in this network namespace (/proc/net/route); LCM cannot send or receive." +
                  fixHint();
    return out;
  }
  out.iface = best_iface;
  if (best_iface == "*" || (best_flags & kRtfReject)) {
    out.message = "the route for the LCM multicast group " + group +
                  " is a reject or blackhole route." + fixHint();
    return out;
  }
  const int flags = iface_flags(best_iface);
  if (flags >= 0 && !(flags & IFF_UP)) {
    out.message = "the route for the LCM multicast group " + group + " uses interface '" +
                  best_iface + "', which is down." + fixHint();
    return out;
  }
  out.ok = true;
  return out;
}

MulticastRouteCheck checkMulticastRoute(std::uint32_t group_host_order) {
  std::ifstream in("/proc/net/route");
  if (!in) {
    MulticastRouteCheck out;
    out.ok = true;  // cannot check here; LCM's own start-up check still applies
    out.message = "could not read /proc/net/route; multicast route not checked";
    return out;
  }
  std::stringstream text;
  text << in.rdbuf();
  return checkMulticastRoute(text.str(), group_host_order, liveInterfaceFlags);
}

std::vector<std::string> networkInterfaces() {
  std::vector<std::string> names;
  std::ifstream in("/proc/net/dev");  // per network namespace, unlike /sys/class/net
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    if (++n <= 2) continue;  // two title lines
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    const auto start = line.find_first_not_of(' ');
    names.push_back(line.substr(start, colon - start));
  }
  return names;
}

bool onlyLoopbackNamespace() {
  const auto names = networkInterfaces();
  return names.size() == 1 && names[0] == "lo";
}

}  // namespace dtpp
