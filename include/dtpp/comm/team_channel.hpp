#pragma once
// Logical team channels, their LCM channel names and the message type each one carries (issue 6,
// item 1). Every channel name is prefixed by the team id: DTPP_<team>_<KIND>.

#include <cstdint>
#include <string>

#include <dtpp_lcm/ack_t.hpp>
#include <dtpp_lcm/barrier_t.hpp>
#include <dtpp_lcm/heartbeat_t.hpp>
#include <dtpp_lcm/join_request_t.hpp>
#include <dtpp_lcm/maxsum_batch_t.hpp>
#include <dtpp_lcm/resolution_t.hpp>
#include <dtpp_lcm/state_transfer_t.hpp>
#include <dtpp_lcm/task_announce_t.hpp>
#include <dtpp_lcm/task_values_t.hpp>

namespace dtpp {

using TeamId = std::int32_t;  ///< Team id, 0 <= team <= kMaxTeamId; part of every channel name.
constexpr TeamId kMaxTeamId = 999999;

/// Version of the dtpp team protocol carried in every header; bump on any semantic change that
/// the LCM type hashes do not already capture.
constexpr std::int32_t kTeamProtocolVersion = 1;

/// One logical channel per message type.
enum class TeamChannel : std::uint8_t {
  kBarrier = 0,     ///< dtpp_lcm::barrier_t        DTPP_<team>_BARRIER
  kMaxSum = 1,      ///< dtpp_lcm::maxsum_batch_t   DTPP_<team>_MAXSUM
  kResolution = 2,  ///< dtpp_lcm::resolution_t     DTPP_<team>_RESOLUTION
  kTask = 3,        ///< dtpp_lcm::task_announce_t  DTPP_<team>_TASK
  kHeartbeat = 4,   ///< dtpp_lcm::heartbeat_t      DTPP_<team>_HEARTBEAT
  kJoin = 5,        ///< dtpp_lcm::join_request_t   DTPP_<team>_JOIN
  kState = 6,       ///< dtpp_lcm::state_transfer_t DTPP_<team>_STATE
  kAck = 7,         ///< dtpp_lcm::ack_t            DTPP_<team>_ACK
  kValues = 8,      ///< dtpp_lcm::task_values_t    DTPP_<team>_VALUES (value hosting)
};
constexpr int kNumTeamChannels = 9;

constexpr int channelIndex(TeamChannel c) {
  return static_cast<int>(c);
}
/// All channels in index order, for loops.
constexpr TeamChannel kAllTeamChannels[kNumTeamChannels] = {
    TeamChannel::kBarrier, TeamChannel::kMaxSum,    TeamChannel::kResolution,
    TeamChannel::kTask,    TeamChannel::kHeartbeat, TeamChannel::kJoin,
    TeamChannel::kState,   TeamChannel::kAck,       TeamChannel::kValues};

/// "BARRIER", "MAXSUM", ...
const char* teamChannelSuffix(TeamChannel c);
/// "DTPP_<team>_<SUFFIX>", e.g. teamChannelName(3, TeamChannel::kBarrier) == "DTPP_3_BARRIER".
std::string teamChannelName(TeamId team, TeamChannel c);

/// Maps a message type to its channel: ChannelOf<dtpp_lcm::barrier_t>::value == kBarrier.
template <class Msg>
struct ChannelOf;
template <>
struct ChannelOf<dtpp_lcm::barrier_t> {
  static constexpr TeamChannel value = TeamChannel::kBarrier;
};
template <>
struct ChannelOf<dtpp_lcm::maxsum_batch_t> {
  static constexpr TeamChannel value = TeamChannel::kMaxSum;
};
template <>
struct ChannelOf<dtpp_lcm::resolution_t> {
  static constexpr TeamChannel value = TeamChannel::kResolution;
};
template <>
struct ChannelOf<dtpp_lcm::task_announce_t> {
  static constexpr TeamChannel value = TeamChannel::kTask;
};
template <>
struct ChannelOf<dtpp_lcm::heartbeat_t> {
  static constexpr TeamChannel value = TeamChannel::kHeartbeat;
};
template <>
struct ChannelOf<dtpp_lcm::join_request_t> {
  static constexpr TeamChannel value = TeamChannel::kJoin;
};
template <>
struct ChannelOf<dtpp_lcm::state_transfer_t> {
  static constexpr TeamChannel value = TeamChannel::kState;
};
template <>
struct ChannelOf<dtpp_lcm::ack_t> {
  static constexpr TeamChannel value = TeamChannel::kAck;
};
template <>
struct ChannelOf<dtpp_lcm::task_values_t> {
  static constexpr TeamChannel value = TeamChannel::kValues;
};

/// Calls f(Msg{}) with a default-constructed value of channel c's message type, e.g. to run
/// the same generic code over every channel. All branches must return the same type.
template <class F>
decltype(auto) visitChannelType(TeamChannel c, F&& f) {
  switch (c) {
    case TeamChannel::kBarrier:
      return f(dtpp_lcm::barrier_t{});
    case TeamChannel::kMaxSum:
      return f(dtpp_lcm::maxsum_batch_t{});
    case TeamChannel::kResolution:
      return f(dtpp_lcm::resolution_t{});
    case TeamChannel::kTask:
      return f(dtpp_lcm::task_announce_t{});
    case TeamChannel::kHeartbeat:
      return f(dtpp_lcm::heartbeat_t{});
    case TeamChannel::kJoin:
      return f(dtpp_lcm::join_request_t{});
    case TeamChannel::kState:
      return f(dtpp_lcm::state_transfer_t{});
    case TeamChannel::kValues:
      return f(dtpp_lcm::task_values_t{});
    case TeamChannel::kAck:
      break;
  }
  return f(dtpp_lcm::ack_t{});
}

}  // namespace dtpp
