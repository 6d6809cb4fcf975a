#include "dtpp/comm/team_transport.hpp"

#include <cmath>
#include <stdexcept>

#include "dtpp/comm/transport_error.hpp"
#include "dtpp/core/error.hpp"

namespace dtpp {
namespace {

constexpr const char* kConfigSource = "transport config";
// Senders tracked for sequence gaps; beyond this, new (sender, channel) pairs are not tracked,
// so a flood of fake ids cannot grow memory without bound.
constexpr std::size_t kMaxTrackedSenders = 4096;
// Distinct streams for send- and receive-side loss, so enabling one does not shift the other.
constexpr std::uint64_t kSendStreamSalt = 0x9e3779b97f4a7c15ull;

void requireConfig(bool ok, const std::string& field, const std::string& value,
                   const std::string& what) {
  if (!ok) throw InputError(kConfigSource, field, value, what);
}

void validateConfig(const TransportConfig& c) {
  requireConfig(c.team >= 0 && c.team <= kMaxTeamId, "team", std::to_string(c.team),
                "must be in [0, " + std::to_string(kMaxTeamId) + "]");
  const auto rate_ok = [](double r) { return std::isfinite(r) && r >= 0.0 && r <= 1.0; };
  requireConfig(rate_ok(c.loss.receive_drop_rate), "loss.receive_drop_rate",
                std::to_string(c.loss.receive_drop_rate), "must be in [0, 1]");
  requireConfig(rate_ok(c.loss.send_drop_rate), "loss.send_drop_rate",
                std::to_string(c.loss.send_drop_rate), "must be in [0, 1]");
  requireConfig(c.queue_capacity >= 1, "queue_capacity", std::to_string(c.queue_capacity),
                "must be at least 1");
  requireConfig(c.max_message_bytes >= 8, "max_message_bytes", std::to_string(c.max_message_bytes),
                "must be at least 8");
  requireConfig(c.auth.freshness.count() > 0, "auth.freshness",
                std::to_string(c.auth.freshness.count()), "must be positive (ms)");
  requireConfig(c.auth.replay_window >= 1 && c.auth.replay_window <= 64, "auth.replay_window",
                std::to_string(c.auth.replay_window), "must be in [1, 64]");
  const MessageLimits& l = c.limits;
  requireConfig(l.grid_width >= 1 && l.grid_height >= 1, "limits.grid_width/grid_height",
                std::to_string(l.grid_width) + "x" + std::to_string(l.grid_height),
                "must be positive");
  requireConfig(l.num_actions >= 1, "limits.num_actions", std::to_string(l.num_actions),
                "must be positive");
  requireConfig(l.min_agent_id <= l.max_agent_id, "limits.min_agent_id/max_agent_id",
                std::to_string(l.min_agent_id) + ".." + std::to_string(l.max_agent_id),
                "empty range");
}

// header_t.sender of an encoded team message: after the 8-byte type hash, protocol_version (4),
// fingerprint (8) and team (4). Only for naming the claimed sender in a warning; -1 when short.
std::int64_t claimedSender(const std::uint8_t* data, std::size_t size) {
  if (size < 28) return -1;
  const std::uint8_t* p = data + 24;
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(p[0]) << 24 |
                                   static_cast<std::uint32_t>(p[1]) << 16 |
                                   static_cast<std::uint32_t>(p[2]) << 8 | p[3]);
}

bool drawLoss(std::mt19937_64& rng, double rate) {
  // 53 random bits -> uniform in [0, 1); exact and portable, unlike uniform_real_distribution.
  return static_cast<double>(rng() >> 11) * 0x1.0p-53 < rate;
}

}  // namespace

const char* publishStatusName(PublishStatus s) {
  switch (s) {
    case PublishStatus::kSent:
      return "sent";
    case PublishStatus::kDroppedInjected:
      return "dropped (injected loss)";
    case PublishStatus::kRejected:
      return "rejected";
    case PublishStatus::kTooLarge:
      return "too large";
    case PublishStatus::kBackendError:
      return "backend error";
  }
  return "unknown";
}

TeamTransport::TeamTransport(TransportConfig config)
    : config_(std::move(config)),
      loss_rng_(config_.loss.seed),
      replay_(config_.auth.freshness, config_.auth.replay_window, kMaxTrackedSenders) {
  validateConfig(config_);
  if (config_.auth.key) authenticator_ = std::make_unique<MessageAuthenticator>(*config_.auth.key);
  send_loss_rng_.seed(config_.loss.seed ^ kSendStreamSalt);
  for (const TeamChannel c : kAllTeamChannels) {
    names_[channelIndex(c)] = teamChannelName(config_.team, c);
  }
}

TeamTransport::~TeamTransport() = default;

PollResult TeamTransport::poll(std::chrono::milliseconds timeout) {
  if (polling_) throw std::logic_error("TeamTransport::poll() called from a message handler");
  struct Guard {
    bool& flag;
    ~Guard() { flag = false; }
  } guard{polling_};
  polling_ = true;

  if (timeout.count() < 0) timeout = std::chrono::milliseconds(0);
  const bool ok = backendWait(pending_.empty() ? timeout : std::chrono::milliseconds(0));
  PollResult result;
  while (!pending_.empty()) {
    Pending p = std::move(pending_.front());
    pending_.pop_front();
    ++result.processed;
    if (processBuffer(p.channel, p.bytes.data(), p.bytes.size(), p.arrival_us)) {
      ++result.delivered;
    }
  }
  if (!ok) {
    result.status = PollStatus::kBackendError;
  } else {
    result.status = result.processed > 0 ? PollStatus::kMessages : PollStatus::kTimeout;
  }
  return result;
}

bool TeamTransport::spinUntil(const std::function<bool()>& done,
                              std::chrono::milliseconds timeout) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + timeout;
  for (;;) {
    if (done()) return true;
    // Poll at least once, even with a zero timeout, in slices of at most 100 ms.
    const auto now = Clock::now();
    auto left = now < deadline ? std::chrono::ceil<std::chrono::milliseconds>(deadline - now)
                               : std::chrono::milliseconds(0);
    if (left > std::chrono::milliseconds(100)) left = std::chrono::milliseconds(100);
    if (poll(left).status == PollStatus::kBackendError) {
      throw TransportError("team transport backend failed while waiting");
    }
    if (Clock::now() >= deadline) return done();
  }
}

PublishStatus TeamTransport::publishRaw(TeamChannel c, const void* data, std::size_t size) {
  const auto* bytes = static_cast<const std::uint8_t*>(data);
  ChannelCounters& cnt = stats_.channels[channelIndex(c)];
  if (!backendPublish(c, names_[channelIndex(c)], bytes, size)) {
    ++cnt.publish_failed;
    last_publish_error_ = "backend failed to send";
    return PublishStatus::kBackendError;
  }
  ++cnt.published;
  cnt.published_bytes += size;
  return PublishStatus::kSent;
}

void TeamTransport::enqueueReceived(TeamChannel c, const void* data, std::size_t size) noexcept {
  try {
    const auto* bytes = static_cast<const std::uint8_t*>(data);
    pending_.push_back(Pending{c, std::vector<std::uint8_t>(bytes, bytes + size), arrivalClock()});
  } catch (...) {  // out of memory: the buffer is lost like a queue overflow
    ++stats_.channels[channelIndex(c)].dropped_queue_overflow;
  }
}

void TeamTransport::enqueueReceived(TeamChannel c, std::vector<std::uint8_t>&& bytes) noexcept {
  enqueueReceived(c, std::move(bytes), arrivalClock());
}

void TeamTransport::enqueueReceived(TeamChannel c, std::vector<std::uint8_t>&& bytes,
                                    std::int64_t arrival_us) noexcept {
  try {
    pending_.push_back(Pending{c, std::move(bytes), arrival_us});
  } catch (...) {
    ++stats_.channels[channelIndex(c)].dropped_queue_overflow;
  }
}

void TeamTransport::countQueueOverflow(TeamChannel c, std::uint64_t n) {
  stats_.channels[channelIndex(c)].dropped_queue_overflow += n;
  if (drop_observer_ && n > 0) drop_observer_(c, DropReason::kQueueOverflow, "queue full");
}

bool TeamTransport::processBuffer(TeamChannel c, const std::uint8_t* data, std::size_t size,
                                  std::int64_t arrival_us) {
  SlotBase* slot = slots_[channelIndex(c)].get();
  if (!slot) return false;  // backends only receive subscribed channels
  ChannelCounters& cnt = stats_.channels[channelIndex(c)];
  ++cnt.raw_received;
  cnt.received_bytes += size;
  if (injectLoss(c, config_.loss.receive_drop_rate)) {
    drop(c, DropReason::kInjected, "injected loss");
    return false;
  }
  if (authenticator_) {
    // Multicast loops our own messages back: skip their MAC (whatever claims our id is ignored).
    if (claimedSender(data, size) == config_.self_id) {
      ++cnt.ignored_own;
      return false;
    }
    const auto v = authenticator_->verify(names_[channelIndex(c)], data, size);
    if (v.verdict != MessageAuthenticator::Verdict::kOk) {
      const bool none = v.verdict == MessageAuthenticator::Verdict::kNoTrailer;
      const DropReason r = none ? DropReason::kUnauthenticated : DropReason::kBadMac;
      const char* why = none ? "no authentication trailer" : "MAC does not verify";
      drop(c, r, why);
      warnDrop(c, r, why, claimedSender(data, size));
      return false;
    }
    current_send_time_us_ = v.send_time_us;
    current_arrival_us_ = arrival_us;
    size = v.message_size;
  }
  return slot->process(*this, c, data, size);
}

bool TeamTransport::acceptHeader(TeamChannel c, const dtpp_lcm::header_t& h) {
  if (h.team != config_.team) {
    drop(c, DropReason::kForeignTeam, "header.team differs");
    return false;
  }
  if (h.protocol_version != kTeamProtocolVersion) {
    drop(c, DropReason::kBadFingerprint, "header.protocol_version differs");
    return false;
  }
  if (h.fingerprint != config_.fingerprint) {
    drop(c, DropReason::kBadFingerprint, "header.fingerprint differs");
    return false;
  }
  if (h.sender == config_.self_id) {
    ++stats_.channels[channelIndex(c)].ignored_own;
    return false;
  }
  if (!agentAllowed(h.sender, config_.limits)) {
    drop(c, DropReason::kOutOfRange, "header.sender unknown");
    return false;
  }
  if (h.seq < 0) {
    drop(c, DropReason::kOutOfRange, "header.seq negative");
    return false;
  }
  if (authenticator_) {
    const auto v = replay_.check(c, h.sender, h.incarnation, h.seq, current_send_time_us_,
                                 current_arrival_us_);
    if (v != ReplayFilter::Verdict::kAccept) {
      const DropReason r =
          v == ReplayFilter::Verdict::kStale ? DropReason::kStale : DropReason::kReplayed;
      drop(c, r, ReplayFilter::verdictName(v));
      warnDrop(c, r, ReplayFilter::verdictName(v), h.sender);
      return false;
    }
  }
  return true;
}

void TeamTransport::drop(TeamChannel c, DropReason r, const char* detail) {
  ChannelCounters& cnt = stats_.channels[channelIndex(c)];
  switch (r) {
    case DropReason::kMalformed:
      ++cnt.dropped_malformed;
      break;
    case DropReason::kForeignTeam:
      ++cnt.dropped_foreign_team;
      break;
    case DropReason::kBadFingerprint:
      ++cnt.dropped_bad_fingerprint;
      break;
    case DropReason::kOutOfRange:
      ++cnt.dropped_out_of_range;
      break;
    case DropReason::kInjected:
      ++cnt.dropped_injected;
      break;
    case DropReason::kQueueOverflow:
      ++cnt.dropped_queue_overflow;
      break;
    case DropReason::kUnauthenticated:
      ++cnt.dropped_unauthenticated;
      break;
    case DropReason::kBadMac:
      ++cnt.dropped_bad_mac;
      break;
    case DropReason::kReplayed:
      ++cnt.dropped_replayed;
      break;
    case DropReason::kStale:
      ++cnt.dropped_stale;
      break;
  }
  if (drop_observer_) drop_observer_(c, r, detail);
}

void TeamTransport::warnDrop(TeamChannel c, DropReason r, const char* detail,
                             std::int64_t claimed_sender) {
  if (!config_.warn) return;
  WarnState& w = warn_state_[static_cast<std::size_t>(r) % warn_state_.size()];
  const auto now = std::chrono::steady_clock::now();
  if (w.any && now - w.last < config_.warn_interval) {
    ++w.suppressed;
    return;
  }
  std::string text = "team transport (robot " + std::to_string(config_.self_id) + "): dropped " +
                     std::string(dropReasonName(r)) + " message on " + names_[channelIndex(c)] +
                     " claiming sender " +
                     (claimed_sender < 0 ? std::string("?") : std::to_string(claimed_sender)) +
                     ": " + detail;
  if (w.suppressed > 0) {
    text += " (" + std::to_string(w.suppressed) + " more since the last such warning)";
  }
  w = WarnState{now, 0, true};
  config_.warn(text);
}

void TeamTransport::noteDelivered(TeamChannel c, const dtpp_lcm::header_t& h) {
  ChannelCounters& cnt = stats_.channels[channelIndex(c)];
  ++cnt.received;
  const auto key = std::make_pair(channelIndex(c), h.sender);
  auto it = seq_state_.find(key);
  if (it == seq_state_.end()) {
    if (seq_state_.size() < kMaxTrackedSenders) seq_state_[key] = SeqState{h.incarnation, h.seq};
    return;
  }
  SeqState& s = it->second;
  if (s.incarnation != h.incarnation) {
    s = SeqState{h.incarnation, h.seq};  // restarted sender: we cannot know what it sent before
  } else if (h.seq > s.last_seq) {
    cnt.sequence_gaps += static_cast<std::uint64_t>(h.seq - s.last_seq - 1);
    s.last_seq = h.seq;
  }
}

void TeamTransport::stampHeader(TeamChannel c, dtpp_lcm::header_t& h) const {
  h.protocol_version = kTeamProtocolVersion;
  h.fingerprint = config_.fingerprint;
  h.team = config_.team;
  h.sender = config_.self_id;
  h.incarnation = config_.incarnation;
  h.seq = next_seq_[channelIndex(c)];
}

PublishStatus TeamTransport::rejectPublish(TeamChannel c, PublishStatus s, const char* why) {
  ++stats_.channels[channelIndex(c)].publish_rejected;
  last_publish_error_ = why;
  return s;
}

PublishStatus TeamTransport::sendStamped(TeamChannel c) {
  const int i = channelIndex(c);
  if (scratch_.size() > config_.max_message_bytes) {
    return rejectPublish(c, PublishStatus::kTooLarge, "encoded size exceeds max_message_bytes");
  }
  if (authenticator_) {
    if (scratch_.size() + kAuthTrailerBytes > config_.max_message_bytes) {
      return rejectPublish(c, PublishStatus::kTooLarge, "encoded size exceeds max_message_bytes");
    }
    authenticator_->sign(names_[i], config_.auth.nowMicros(), &scratch_);
  }
  ++next_seq_[i];
  ChannelCounters& cnt = stats_.channels[i];
  if ((config_.loss.channel_mask >> i & 1u) && config_.loss.send_drop_rate > 0.0 &&
      drawLoss(send_loss_rng_, config_.loss.send_drop_rate)) {
    ++cnt.send_dropped_injected;
    return PublishStatus::kDroppedInjected;
  }
  if (!backendPublish(c, names_[i], scratch_.data(), scratch_.size())) {
    ++cnt.publish_failed;
    last_publish_error_ = "backend failed to send";
    return PublishStatus::kBackendError;
  }
  ++cnt.published;
  cnt.published_bytes += scratch_.size();
  return PublishStatus::kSent;
}

bool TeamTransport::injectLoss(TeamChannel c, double rate) {
  if (rate <= 0.0 || !(config_.loss.channel_mask >> channelIndex(c) & 1u)) return false;
  return drawLoss(loss_rng_, rate);
}

void TeamTransport::ensureSubscribed(TeamChannel c) {
  backendSubscribe(c, names_[channelIndex(c)]);
}

}  // namespace dtpp
