#pragma once
// The team's message transport (issue 6, items 1 and 5): typed publish/subscribe of the
// dtpp_lcm messages on the team's channels, with every received buffer decoded defensively,
// checked and counted before a handler sees it. Backends (LcmTransport, MemoryTransport) only move
// bytes; the pipeline below is shared, so unit tests over MemoryTransport exercise the same
// checks the planner nodes run over LCM.
//
// Receive pipeline, per buffer (first failing step decides the counter, see TransportStats):
//   injected loss -> [team key: trailer present, MAC verifies] -> size and LCM type hash ->
//   decode (exact length) -> header.team -> protocol version and fingerprint -> own message? ->
//   sender id, seq >= 0 -> [team key: ReplayFilter (freshness, incarnation, sequence window)]
//   -> checkMessage(), user checks -> sequence-gap accounting -> handlers.
// With a team key every published message carries the MessageAuthenticator trailer.
//
// Threading: one thread owns a transport; handlers run inside poll() on that thread, after the
// backend call has returned (never inside LCM's C callback), so they may publish, subscribe and
// throw. An exception from a handler propagates out of poll(); undelivered buffers stay queued
// for the next poll(). poll() must not be called from a handler (std::logic_error).

#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "dtpp/comm/message_checks.hpp"
#include "dtpp/comm/message_codec.hpp"
#include "dtpp/comm/replay_filter.hpp"
#include "dtpp/comm/team_channel.hpp"
#include "dtpp/comm/transport_config.hpp"
#include "dtpp/comm/transport_stats.hpp"

namespace dtpp {

enum class PublishStatus : std::uint8_t {
  kSent,             ///< handed to the backend
  kDroppedInjected,  ///< not sent: LossInjection::send_drop_rate (counts as a network loss)
  kRejected,         ///< not sent: the message fails checkMessage() or our own id is not allowed
  kTooLarge,         ///< not sent: encoded size exceeds TransportConfig::max_message_bytes
  kBackendError,     ///< the backend failed to send
};
const char* publishStatusName(PublishStatus s);

enum class PollStatus : std::uint8_t {
  kMessages,      ///< at least one buffer was processed (delivered or dropped)
  kTimeout,       ///< nothing arrived within the timeout
  kBackendError,  ///< the backend failed; the transport is unusable
};

struct PollResult {
  PollStatus status = PollStatus::kTimeout;
  int processed = 0;  ///< buffers taken from the backend (delivered + ignored + dropped)
  int delivered = 0;  ///< messages passed to handlers
};

class TeamTransport {
 public:
  template <class Msg>
  using Handler = std::function<void(const Msg&)>;
  /// Extra receive check: nullptr to accept, else a static reason (counted as out of range).
  template <class Msg>
  using Check = std::function<const char*(const Msg&)>;
  /// Called for every dropped buffer (e.g. to log at a throttled rate).
  using DropObserver = std::function<void(TeamChannel, DropReason, const char* detail)>;

  virtual ~TeamTransport();
  TeamTransport(const TeamTransport&) = delete;
  TeamTransport& operator=(const TeamTransport&) = delete;

  /// Publishes `msg` on its channel (ChannelOf<Msg>). Fills the count fields from the vectors
  /// (normalizeCounts) and the whole header (version, fingerprint, team, sender = self_id,
  /// incarnation, per-channel sequence number), checks the message against the same limits the
  /// receivers apply and encodes it. Never throws for a bad message: returns kRejected.
  template <class Msg>
  PublishStatus publish(Msg msg);

  /// Delivers every accepted message of type Msg to `handler` (several handlers per channel are
  /// called in subscription order). `check`, if given, can reject more (counted out of range).
  /// Throws TransportError if the backend cannot subscribe.
  template <class Msg>
  void subscribe(Handler<Msg> handler, Check<Msg> check = nullptr);

  /// Waits at most `timeout` (>= 0) for the first buffer, then processes everything that has
  /// arrived without waiting more. Never blocks longer than `timeout` plus processing time.
  PollResult poll(std::chrono::milliseconds timeout);

  /// Polls until done() is true (returns true) or `timeout` has elapsed (returns false). done()
  /// is evaluated before the first poll and after every poll; at least one poll happens unless
  /// done() is true at once, even with a zero timeout. Throws TransportError on a backend
  /// failure.
  bool spinUntil(const std::function<bool()>& done, std::chrono::milliseconds timeout);

  /// Sends `size` bytes unchanged on channel `c`: no header, no checks, no loss injection. For
  /// fault-injection tools and tests.
  PublishStatus publishRaw(TeamChannel c, const void* data, std::size_t size);

  void setDropObserver(DropObserver observer) { drop_observer_ = std::move(observer); }
  const TransportStats& stats() const { return stats_; }
  const TransportConfig& config() const { return config_; }
  /// "DTPP_<team>_<KIND>".
  const std::string& channelName(TeamChannel c) const { return names_[channelIndex(c)]; }
  /// True when a team key is configured (messages signed and checked).
  bool authenticated() const { return authenticator_ != nullptr; }
  /// Reason of the last kRejected / kTooLarge / kBackendError publish ("" if none).
  const char* lastPublishError() const { return last_publish_error_; }

 protected:
  /// Throws InputError when the configuration is invalid (team id, rates, capacities).
  explicit TeamTransport(TransportConfig config);

  /// Sends one buffer; false on failure.
  virtual bool backendPublish(TeamChannel c, const std::string& channel, const std::uint8_t* data,
                              std::size_t size) = 0;
  /// Starts receiving `channel` with a queue of config().queue_capacity messages. Called once
  /// per channel. Throws TransportError on failure.
  virtual void backendSubscribe(TeamChannel c, const std::string& channel) = 0;
  /// Waits at most `timeout` for incoming buffers and hands every available one to
  /// enqueueReceived(). Returns false on a backend failure.
  virtual bool backendWait(std::chrono::milliseconds timeout) = 0;

  /// For backends: a buffer arrived on channel `c` (copied; callable from a C callback).
  void enqueueReceived(TeamChannel c, const void* data, std::size_t size) noexcept;
  void enqueueReceived(TeamChannel c, std::vector<std::uint8_t>&& bytes) noexcept;
  /// Same, with the time the buffer arrived (auth clock, µs): freshness is judged by arrival,
  /// not by when poll() gets to it (a planner busy for seconds must not find its input stale).
  void enqueueReceived(TeamChannel c, std::vector<std::uint8_t>&& bytes,
                       std::int64_t arrival_us) noexcept;
  /// The auth clock (µs) for backends stamping arrivals; 0 without a team key.
  std::int64_t arrivalClock() const { return authenticator_ ? config_.auth.nowMicros() : 0; }
  /// For backends that can see their queue overflow.
  void countQueueOverflow(TeamChannel c, std::uint64_t n);

 private:
  struct SlotBase {
    virtual ~SlotBase() = default;
    /// Decodes, checks and delivers one buffer; true when delivered.
    virtual bool process(TeamTransport& t, TeamChannel c, const std::uint8_t* data,
                         std::size_t size) = 0;
  };
  template <class Msg>
  struct Slot;
  struct Pending {
    TeamChannel channel;
    std::vector<std::uint8_t> bytes;
    std::int64_t arrival_us;  // auth clock when the backend got it (0 without a key)
  };
  struct SeqState {
    std::int64_t incarnation = 0;
    std::int64_t last_seq = -1;
  };

  bool processBuffer(TeamChannel c, const std::uint8_t* data, std::size_t size,
                     std::int64_t arrival_us);
  /// Team, version/fingerprint, own-message and sender checks; counts and returns false on drop.
  bool acceptHeader(TeamChannel c, const dtpp_lcm::header_t& h);
  void drop(TeamChannel c, DropReason r, const char* detail);
  /// Rate-limited config_.warn for authentication drops; claimed_sender -1 when unknown.
  void warnDrop(TeamChannel c, DropReason r, const char* detail, std::int64_t claimed_sender);
  void noteDelivered(TeamChannel c, const dtpp_lcm::header_t& h);
  void stampHeader(TeamChannel c, dtpp_lcm::header_t& h) const;
  PublishStatus rejectPublish(TeamChannel c, PublishStatus s, const char* why);
  /// Sends scratch_ as a stamped message of channel c (consumes a sequence number).
  PublishStatus sendStamped(TeamChannel c);
  bool injectLoss(TeamChannel c, double rate);
  void ensureSubscribed(TeamChannel c);

  TransportConfig config_;
  std::array<std::string, kNumTeamChannels> names_;
  std::array<std::unique_ptr<SlotBase>, kNumTeamChannels> slots_;
  std::array<std::int64_t, kNumTeamChannels> next_seq_{};
  std::deque<Pending> pending_;
  std::map<std::pair<int, AgentId>, SeqState> seq_state_;
  TransportStats stats_;
  std::mt19937_64 loss_rng_;       // receive side
  std::mt19937_64 send_loss_rng_;  // send side
  std::vector<std::uint8_t> scratch_;
  DropObserver drop_observer_;
  const char* last_publish_error_ = "";
  bool polling_ = false;
  std::unique_ptr<MessageAuthenticator> authenticator_;  // null without a team key
  ReplayFilter replay_;
  std::int64_t current_send_time_us_ = 0;  // trailer time of the buffer being processed
  std::int64_t current_arrival_us_ = 0;    // and when it arrived
  struct WarnState {
    std::chrono::steady_clock::time_point last{};
    std::uint64_t suppressed = 0;
    bool any = false;
  };
  std::array<WarnState, 16> warn_state_{};
};

// ---------------------------------------------------------------------------------------------

template <class Msg>
struct TeamTransport::Slot final : TeamTransport::SlotBase {
  std::deque<Handler<Msg>> handlers;  // deque: push_back keeps references to the others valid
  std::vector<Check<Msg>> checks;

  bool process(TeamTransport& t, TeamChannel c, const std::uint8_t* data,
               std::size_t size) override {
    Msg msg;
    const DecodeStatus s = decodeMessage(data, size, t.config_.max_message_bytes, &msg);
    switch (s) {
      case DecodeStatus::kOk:
        break;
      case DecodeStatus::kWrongType:
        t.drop(c, DropReason::kBadFingerprint, "LCM type hash differs");
        return false;
      case DecodeStatus::kTooShort:
        t.drop(c, DropReason::kMalformed, "shorter than the LCM type hash");
        return false;
      case DecodeStatus::kTooLarge:
        t.drop(c, DropReason::kMalformed, "larger than max_message_bytes");
        return false;
      case DecodeStatus::kTrailingBytes:
        t.drop(c, DropReason::kMalformed, "trailing bytes after the message");
        return false;
      default:
        t.drop(c, DropReason::kMalformed, "undecodable");
        return false;
    }
    if (!t.acceptHeader(c, msg.header)) return false;
    if (const char* why = checkMessage(msg, t.config_.limits)) {
      t.drop(c, DropReason::kOutOfRange, why);
      return false;
    }
    for (const auto& check : checks) {
      if (const char* why = check(msg)) {
        t.drop(c, DropReason::kOutOfRange, why);
        return false;
      }
    }
    t.noteDelivered(c, msg.header);
    // Index loop by reference, no copy per message: a handler may subscribe while it runs,
    // which appends to the deque without moving the handler being called.
    for (std::size_t i = 0; i < handlers.size(); ++i) handlers[i](msg);
    return true;
  }
};

template <class Msg>
PublishStatus TeamTransport::publish(Msg msg) {
  constexpr TeamChannel c = ChannelOf<Msg>::value;
  normalizeCounts(msg);
  stampHeader(c, msg.header);
  if (!agentAllowed(config_.self_id, config_.limits)) {
    return rejectPublish(c, PublishStatus::kRejected, "self_id is not an allowed robot id");
  }
  if (const char* why = checkMessage(msg, config_.limits)) {
    return rejectPublish(c, PublishStatus::kRejected, why);
  }
  if (!encodeMessage(msg, &scratch_)) {
    return rejectPublish(c, PublishStatus::kRejected, "LCM encoder failed");
  }
  return sendStamped(c);
}

template <class Msg>
void TeamTransport::subscribe(Handler<Msg> handler, Check<Msg> check) {
  constexpr TeamChannel c = ChannelOf<Msg>::value;
  auto& slot = slots_[channelIndex(c)];
  if (!slot) {
    ensureSubscribed(c);  // may throw; the slot exists only once the backend receives
    slot = std::make_unique<Slot<Msg>>();
  }
  auto& typed = static_cast<Slot<Msg>&>(*slot);
  if (handler) typed.handlers.push_back(std::move(handler));
  if (check) typed.checks.push_back(std::move(check));
}

}  // namespace dtpp
