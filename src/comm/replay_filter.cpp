#include "dtpp/comm/replay_filter.hpp"

#include <algorithm>

namespace dtpp {

const char* ReplayFilter::verdictName(Verdict v) {
  switch (v) {
    case Verdict::kAccept:
      return "accepted";
    case Verdict::kStale:
      return "send time outside the freshness bound";
    case Verdict::kOldIncarnation:
      return "older incarnation than seen before";
    case Verdict::kDuplicate:
      return "sequence number seen before (replay)";
    case Verdict::kBelowWindow:
      return "sequence number below the replay window";
    case Verdict::kTooManySenders:
      return "too many senders tracked";
  }
  return "unknown";
}

ReplayFilter::ReplayFilter(std::chrono::milliseconds freshness, int window, std::size_t max_senders)
    : freshness_us_(std::chrono::duration_cast<std::chrono::microseconds>(freshness).count()),
      window_(std::clamp(window, 1, 64)),
      max_senders_(max_senders) {}

ReplayFilter::Verdict ReplayFilter::check(TeamChannel c, AgentId sender, std::int64_t incarnation,
                                          std::int64_t seq, std::int64_t send_time_us,
                                          std::int64_t now_us) {
  // |now - sent| <= freshness without overflow for any int64 inputs.
  const bool late =
      now_us >= send_time_us
          ? static_cast<std::uint64_t>(now_us) - static_cast<std::uint64_t>(send_time_us) >
                static_cast<std::uint64_t>(freshness_us_)
          : static_cast<std::uint64_t>(send_time_us) - static_cast<std::uint64_t>(now_us) >
                static_cast<std::uint64_t>(freshness_us_);
  if (late || seq < 0) return Verdict::kStale;
  auto it = senders_.find(sender);
  if (it == senders_.end()) {
    if (senders_.size() >= max_senders_) return Verdict::kTooManySenders;
    it = senders_.emplace(sender, Sender{incarnation, {}}).first;
  }
  Sender& s = it->second;
  if (incarnation < s.incarnation) return Verdict::kOldIncarnation;
  if (incarnation > s.incarnation) s = Sender{incarnation, {}};  // restarted: a new life
  Window& w = s.channels[channelIndex(c)];
  if (seq > w.highest) {
    const std::int64_t shift = w.highest < 0 ? 64 : seq - w.highest;
    w.seen = shift >= 64 ? 0 : w.seen << shift;
    w.seen |= 1u;
    w.highest = seq;
    return Verdict::kAccept;
  }
  const std::int64_t back = w.highest - seq;
  if (back >= window_) return Verdict::kBelowWindow;
  const std::uint64_t bit = std::uint64_t{1} << back;
  if (w.seen & bit) return Verdict::kDuplicate;
  w.seen |= bit;
  return Verdict::kAccept;
}

}  // namespace dtpp
