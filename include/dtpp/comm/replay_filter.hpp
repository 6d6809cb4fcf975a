#pragma once
// Replay protection of authenticated team messages (issue 13). A message is accepted once, and
// only if
//   - its send time is within `freshness` of the receiver's clock (so old traffic of a dead
//     robot is refused even by a receiver that never saw it live),
//   - its incarnation is the highest seen from that sender (a higher one starts anew: the robot
//     restarted; a lower one is an old life),
//   - its sequence number is above the highest seen for (sender, channel), or within the window
//     below it and not seen before (reordering tolerated, duplicates refused).
// Memory: one entry per sender (at most max_senders; then new senders are refused).

#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <map>

#include "dtpp/comm/team_channel.hpp"
#include "dtpp/core/types.hpp"

namespace dtpp {

class ReplayFilter {
 public:
  enum class Verdict : std::uint8_t {
    kAccept,
    kStale,           ///< send time outside the freshness bound
    kOldIncarnation,  ///< sender has since used a higher incarnation
    kDuplicate,       ///< sequence number already accepted
    kBelowWindow,     ///< sequence number older than the window
    kTooManySenders,  ///< no room to track another sender
  };
  static const char* verdictName(Verdict v);

  /// `window` in [1, 64].
  ReplayFilter(std::chrono::milliseconds freshness, int window, std::size_t max_senders = 4096);

  /// Decides and, on kAccept, records the message.
  Verdict check(TeamChannel c, AgentId sender, std::int64_t incarnation, std::int64_t seq,
                std::int64_t send_time_us, std::int64_t now_us);

 private:
  struct Window {
    std::int64_t highest = -1;
    std::uint64_t seen = 0;  // bit k: highest - k accepted
  };
  struct Sender {
    std::int64_t incarnation = 0;
    std::array<Window, kNumTeamChannels> channels{};
  };
  std::int64_t freshness_us_;
  int window_;
  std::size_t max_senders_;
  std::map<AgentId, Sender> senders_;
};

}  // namespace dtpp
