#pragma once
// Parsing and checking of LCM provider URLs accepted by LcmTransport.

#include <cstdint>
#include <string>

namespace dtpp {

/// The URL every dtpp node uses unless told otherwise: LCM's standard group, TTL 0 (packets never
/// leave the host).
constexpr const char* kDefaultLcmUrl = "udpm://239.255.76.67:7667?ttl=0";

struct LcmUrl {
  enum class Provider { kUdpm, kMemq };
  Provider provider = Provider::kUdpm;
  std::string group;  ///< dotted IPv4 multicast group (udpm only)
  std::uint32_t group_host_order = 0;
  int port = 0;           ///< 1..65535 (udpm only)
  int ttl = 0;            ///< 0..255; LCM's default 0 when the URL has no ttl option
  int recv_buf_size = 0;  ///< bytes from the recv_buf_size option; 0 when absent
};

/// Accepts "udpm://A.B.C.D:PORT[?opt=v&...]" with A.B.C.D in 224.0.0.0/4, and "memq://". An
/// empty string means kDefaultLcmUrl. Throws InputError (file "lcm_url", field "lcm_url", the
/// value) naming what is wrong.
LcmUrl parseLcmUrl(const std::string& url);

}  // namespace dtpp
