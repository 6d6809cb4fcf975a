#pragma once
// Configuration shared by every TeamTransport implementation: identity, the fields every header
// carries, receive checks, queue sizes and injectable message loss (issue 6, item 5).

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

#include "dtpp/comm/message_limits.hpp"
#include "dtpp/comm/team_auth.hpp"
#include "dtpp/comm/team_channel.hpp"
#include "dtpp/core/types.hpp"

namespace dtpp {

/// Injected message loss for tests. Decisions come from a std::mt19937_64 seeded with `seed`, one
/// draw per message in processing order, so the same traffic gives the same losses.
struct LossInjection {
  /// Probability in [0, 1] that a received buffer is discarded before decoding (counted as
  /// dropped_injected). Models per-receiver loss, as on a multicast network.
  double receive_drop_rate = 0.0;
  /// Probability in [0, 1] that publish() does not send at all (counted as
  /// send_dropped_injected); every receiver misses the message.
  double send_drop_rate = 0.0;
  std::uint64_t seed = 0;
  /// Bit channelIndex(c) set: injection applies to channel c. Default: every channel.
  std::uint32_t channel_mask = 0xFFu;
};

struct TransportConfig {
  TeamId team = 0;               ///< 0 <= team <= kMaxTeamId.
  AgentId self_id = 0;           ///< This robot's id: stamped as sender; own messages ignored.
  std::int64_t incarnation = 0;  ///< Stamped in headers; change it when a robot restarts.
  std::int64_t fingerprint = 0;  ///< Team configuration fingerprint; must match to be received.
  MessageLimits limits;          ///< Checks on received (and published) messages.
  LossInjection loss;            ///< Injected loss, off by default.
  /// Messages a channel queues between two poll() calls before the backend drops the rest. LCM's
  /// default is 30; a team of 8 exchanging batches needs more.
  int queue_capacity = 1024;
  /// Larger buffers are dropped as malformed before decoding; larger messages are not published.
  std::size_t max_message_bytes = 1u << 20;
  /// Team key, freshness and replay window (issue 13); no key: unauthenticated as before.
  TeamAuthConfig auth;
  /// Receives rate-limited warnings about dropped unauthenticated, forged, replayed or stale
  /// messages (at most one per drop reason per warn_interval, naming the claimed sender). The
  /// library prints nothing itself; a node passes its logger.
  std::function<void(const std::string&)> warn;
  std::chrono::milliseconds warn_interval{5000};
};

}  // namespace dtpp
