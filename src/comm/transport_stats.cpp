#include "dtpp/comm/transport_stats.hpp"

namespace dtpp {

const char* dropReasonName(DropReason r) {
  switch (r) {
    case DropReason::kMalformed:
      return "malformed";
    case DropReason::kForeignTeam:
      return "foreign team";
    case DropReason::kBadFingerprint:
      return "bad fingerprint";
    case DropReason::kOutOfRange:
      return "out of range";
    case DropReason::kInjected:
      return "injected loss";
    case DropReason::kQueueOverflow:
      return "queue overflow";
    case DropReason::kUnauthenticated:
      return "unauthenticated";
    case DropReason::kBadMac:
      return "bad MAC";
    case DropReason::kReplayed:
      return "replayed";
    case DropReason::kStale:
      return "stale";
  }
  return "unknown";
}

ChannelCounters& ChannelCounters::operator+=(const ChannelCounters& o) {
  published += o.published;
  published_bytes += o.published_bytes;
  publish_rejected += o.publish_rejected;
  publish_failed += o.publish_failed;
  send_dropped_injected += o.send_dropped_injected;
  raw_received += o.raw_received;
  received_bytes += o.received_bytes;
  received += o.received;
  ignored_own += o.ignored_own;
  dropped_malformed += o.dropped_malformed;
  dropped_foreign_team += o.dropped_foreign_team;
  dropped_bad_fingerprint += o.dropped_bad_fingerprint;
  dropped_out_of_range += o.dropped_out_of_range;
  dropped_injected += o.dropped_injected;
  dropped_unauthenticated += o.dropped_unauthenticated;
  dropped_bad_mac += o.dropped_bad_mac;
  dropped_replayed += o.dropped_replayed;
  dropped_stale += o.dropped_stale;
  dropped_queue_overflow += o.dropped_queue_overflow;
  sequence_gaps += o.sequence_gaps;
  return *this;
}

ChannelCounters TransportStats::total() const {
  ChannelCounters sum;
  for (const auto& c : channels) sum += c;
  return sum;
}

}  // namespace dtpp
