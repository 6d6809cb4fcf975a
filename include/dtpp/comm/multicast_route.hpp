#pragma once
// Up-front check that an LCM udpm multicast group is routable in this network namespace, so a
// node fails at once with a clear message instead of LCM printing to stderr and refusing to
// work (no route) or a first subscribe blocking for seconds (broken loopback), and helpers that
// tell tests whether they run inside a private, loopback-only namespace.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace dtpp {

struct MulticastRouteCheck {
  bool ok = false;
  std::string iface;    ///< interface of the route used ("lo"), empty when none
  std::string message;  ///< what is wrong and how to fix it (empty when ok)
};

/// Looks up the route that `group_host_order` would use in `route_table` (text of
/// /proc/net/route: longest prefix among up routes, then lowest metric), and checks that it is
/// neither a reject/blackhole route nor on an interface that is down. `iface_flags(name)`
/// returns the interface's IFF_* flags, or -1 when unknown.
MulticastRouteCheck checkMulticastRoute(const std::string& route_table,
                                        std::uint32_t group_host_order,
                                        const std::function<int(const std::string&)>& iface_flags);
/// Same on this namespace's /proc/net/route and live interface flags.
MulticastRouteCheck checkMulticastRoute(std::uint32_t group_host_order);

/// Names of the network interfaces of this namespace (from /proc/net/dev).
std::vector<std::string> networkInterfaces();
/// True when this namespace has no interface but "lo" (e.g. inside `unshare -n`).
bool onlyLoopbackNamespace();

}  // namespace dtpp
