#pragma once
// Counters kept by every TeamTransport, per channel. Every buffer a subscribed channel receives
// ends in exactly one of: received, ignored_own, or one dropped_* counter, so
// raw_received == received + ignored_own + dropped().

#include <array>
#include <cstdint>

#include "dtpp/comm/team_channel.hpp"

namespace dtpp {

/// Why a received buffer was not delivered.
enum class DropReason : std::uint8_t {
  kMalformed,       ///< too short, too long, truncated, trailing bytes, undecodable
  kForeignTeam,     ///< header.team differs from ours
  kBadFingerprint,  ///< LCM type hash, protocol version or configuration fingerprint differs
  kOutOfRange,      ///< decoded fine but a value violates MessageLimits (or a user check)
  kInjected,        ///< discarded by LossInjection::receive_drop_rate
  kQueueOverflow,   ///< queue_capacity reached (MemoryTransport, udpm LcmTransport)
  // With a team key (TeamAuthConfig, issue 13):
  kUnauthenticated,  ///< no authentication trailer
  kBadMac,           ///< trailer present but the MAC does not verify (wrong key or altered)
  kReplayed,         ///< authentic but seen before: duplicate or old sequence, old incarnation
  kStale,            ///< authentic but its send time is outside the freshness bound
};
const char* dropReasonName(DropReason r);

struct ChannelCounters {
  // Sending side.
  std::uint64_t published = 0;              ///< messages handed to the backend successfully
  std::uint64_t published_bytes = 0;        ///< their encoded sizes (LCM payload, no UDP header)
  std::uint64_t publish_rejected = 0;       ///< refused: failed MessageLimits or too large
  std::uint64_t publish_failed = 0;         ///< backend reported an error
  std::uint64_t send_dropped_injected = 0;  ///< not sent because of LossInjection::send_drop_rate
  // Receiving side.
  std::uint64_t raw_received = 0;    ///< buffers taken from the backend
  std::uint64_t received_bytes = 0;  ///< their sizes
  std::uint64_t received = 0;        ///< decoded, checked and delivered to the handlers
  std::uint64_t ignored_own = 0;     ///< sent by self_id (multicast loops our messages back)
  std::uint64_t dropped_malformed = 0;
  std::uint64_t dropped_foreign_team = 0;
  std::uint64_t dropped_bad_fingerprint = 0;
  std::uint64_t dropped_out_of_range = 0;
  std::uint64_t dropped_injected = 0;
  std::uint64_t dropped_unauthenticated = 0;  ///< team key set, message carries no trailer
  std::uint64_t dropped_bad_mac = 0;          ///< team key set, MAC does not verify
  std::uint64_t dropped_replayed = 0;         ///< duplicate / old sequence / old incarnation
  std::uint64_t dropped_stale = 0;            ///< send time outside the freshness bound
  std::uint64_t dropped_queue_overflow = 0;   ///< not part of raw_received (never got that far)
  /// Gaps in per-(sender, channel) sequence numbers of delivered messages: an estimate of
  /// messages lost anywhere (network, LCM queue, injection on either side).
  std::uint64_t sequence_gaps = 0;

  /// Sum of the dropped_* counters that are part of raw_received (all but queue overflow).
  std::uint64_t dropped() const {
    return dropped_malformed + dropped_foreign_team + dropped_bad_fingerprint +
           dropped_out_of_range + dropped_injected + dropped_unauthenticated + dropped_bad_mac +
           dropped_replayed + dropped_stale;
  }
  ChannelCounters& operator+=(const ChannelCounters& o);
};

struct TransportStats {
  std::array<ChannelCounters, kNumTeamChannels> channels{};
  const ChannelCounters& operator[](TeamChannel c) const { return channels[channelIndex(c)]; }
  /// Counters summed over all channels.
  ChannelCounters total() const;
};

}  // namespace dtpp
