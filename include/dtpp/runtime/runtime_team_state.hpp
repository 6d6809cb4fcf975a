#pragma once
// The decentralized runtime's team state: the one SharedTeamState (core/loop) plus the digests
// the members compare at every barrier and a state transfer must reproduce.

#include "dtpp/core/loop/shared_team_state.hpp"

namespace dtpp {

class RuntimeTeamState : public SharedTeamState {
 public:
  using SharedTeamState::SharedTeamState;

  /// Digest64 of the task set (ids, t0, tf, goals, goal candidates, secondary objectives, rewards,
  /// candidates, arrivals).
  std::int64_t taskDigest() const;
  /// Digest64 of time, belief (bit patterns), cells, the alive set and the departed cells.
  std::int64_t stateDigest() const;
};

}  // namespace dtpp
