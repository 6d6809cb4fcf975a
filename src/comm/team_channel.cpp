#include "dtpp/comm/team_channel.hpp"

namespace dtpp {

const char* teamChannelSuffix(TeamChannel c) {
  switch (c) {
    case TeamChannel::kBarrier:
      return "BARRIER";
    case TeamChannel::kMaxSum:
      return "MAXSUM";
    case TeamChannel::kResolution:
      return "RESOLUTION";
    case TeamChannel::kTask:
      return "TASK";
    case TeamChannel::kHeartbeat:
      return "HEARTBEAT";
    case TeamChannel::kJoin:
      return "JOIN";
    case TeamChannel::kState:
      return "STATE";
    case TeamChannel::kAck:
      return "ACK";
    case TeamChannel::kValues:
      return "VALUES";
  }
  return "UNKNOWN";
}

std::string teamChannelName(TeamId team, TeamChannel c) {
  return "DTPP_" + std::to_string(team) + "_" + teamChannelSuffix(c);
}

}  // namespace dtpp
