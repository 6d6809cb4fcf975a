#include "dtpp/comm/lcm_url.hpp"

#include <arpa/inet.h>

#include <cstdlib>
#include <sstream>

#include "dtpp/core/error.hpp"

namespace dtpp {
namespace {

[[noreturn]] void fail(const std::string& url, const std::string& what) {
  throw InputError("lcm_url", "lcm_url", url, what);
}

// Strict non-negative decimal integer (no sign, no spaces), -1 when not one or too long.
long parseDecimal(const std::string& s) {
  if (s.empty() || s.size() > 9) return -1;
  for (const char ch : s) {
    if (ch < '0' || ch > '9') return -1;
  }
  return std::strtol(s.c_str(), nullptr, 10);
}

}  // namespace

LcmUrl parseLcmUrl(const std::string& url_in) {
  const std::string url = url_in.empty() ? std::string(kDefaultLcmUrl) : url_in;
  LcmUrl out;
  if (url == "memq://") {
    out.provider = LcmUrl::Provider::kMemq;
    return out;
  }
  const std::string scheme = "udpm://";
  if (url.compare(0, scheme.size(), scheme) != 0) {
    fail(url, "unsupported LCM provider; expected udpm://GROUP:PORT?ttl=0 or memq://");
  }
  out.provider = LcmUrl::Provider::kUdpm;
  const std::string rest = url.substr(scheme.size());
  const auto qmark = rest.find('?');
  const std::string address = rest.substr(0, qmark);
  const std::string options = qmark == std::string::npos ? "" : rest.substr(qmark + 1);

  const auto colon = address.rfind(':');
  if (colon == std::string::npos) fail(url, "missing ':PORT' after the multicast group");
  out.group = address.substr(0, colon);
  in_addr addr{};
  if (inet_pton(AF_INET, out.group.c_str(), &addr) != 1) {
    fail(url, "'" + out.group + "' is not a dotted IPv4 address");
  }
  out.group_host_order = ntohl(addr.s_addr);
  if ((out.group_host_order >> 28) != 0xEu) {
    fail(url, "'" + out.group + "' is not a multicast group (224.0.0.0/4)");
  }
  const long port = parseDecimal(address.substr(colon + 1));
  if (port < 1 || port > 65535) fail(url, "port must be an integer in [1, 65535]");
  out.port = static_cast<int>(port);

  std::stringstream opts(options);
  std::string item;
  while (std::getline(opts, item, '&')) {
    if (item.empty()) continue;
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0) fail(url, "option '" + item + "' is not key=value");
    const std::string key = item.substr(0, eq);
    const std::string value = item.substr(eq + 1);
    if (key == "ttl") {
      const long ttl = parseDecimal(value);
      if (ttl < 0 || ttl > 255) fail(url, "ttl must be an integer in [0, 255]");
      out.ttl = static_cast<int>(ttl);
    } else if (key == "recv_buf_size") {
      const long size = parseDecimal(value);
      if (size < 1) fail(url, "recv_buf_size must be a positive integer (bytes)");
      out.recv_buf_size = static_cast<int>(size);
    }
  }
  return out;
}

}  // namespace dtpp
