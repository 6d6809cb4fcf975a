#pragma once
// The state transfer that lets a restarted robot rejoin (issue 6 item 5): the team state of step
// t (after the barrier of t) and the assignment decided at t, for a robot admitted at t + 1.
//
// Its wire message (state_transfer_t) has no field for arrivals or for robots that left, so a
// transfer is one main part plus supplements (StateTransferPart, team_messages.hpp), all with the
// same receiver and step:
//  - main part (index 0): task_digest = RuntimeTeamState::taskDigest(), state_digest =
//    stateDigest(), tasks = the task set, belief = b, robots = every agent with its cell and its
//    commitment at t;
//  - supplement j = 1, 2, ...: each listed robot carries its j-th extra fact: arrived at a task
//    (the task is also in the supplement's task list), or a cell it may occupy after leaving (its
//    main-part cell: "has left the team").
// The receiver cannot count the parts, so completeness is checked the only way that also checks
// correctness: the rebuilt state must reproduce both digests of the main part. How parts travel
// in state_transfer_t is team_wire.cpp's business.

#include <map>
#include <optional>
#include <vector>

#include "dtpp/core/allocation/allocation_result.hpp"
#include "dtpp/runtime/runtime_team_state.hpp"
#include "dtpp/runtime/team_messages.hpp"

namespace dtpp {

/// The parts describing `state` and `assignment` for `receiver`, to be used from step
/// state.time() + 1.
std::vector<StateTransferPart> encodeStateTransfer(const RuntimeTeamState& state,
                                                   const Assignment& assignment, AgentId receiver);

/// Collects the parts of one transfer (one sender, one step) and rebuilds the state from them.
class StateTransferAssembler {
 public:
  /// Stores a part (a repeated one replaces the previous copy). Parts of another sender or step
  /// than the first part seen start a new transfer. Returns true when the part was new.
  bool add(const StateTransferPart& part);
  AgentId sender() const { return sender_; }
  /// Step from which the transferred robot takes part (state time + 1); -1 before any part.
  Time step() const { return step_; }
  /// Rebuilds `state` and `assignment` when the main part and every supplement have arrived
  /// (both digests reproduced). `state` is left unchanged otherwise.
  bool tryRestore(RuntimeTeamState& state, Assignment& assignment) const;
  void clear();

 private:
  AgentId sender_ = -1;
  Time step_ = -1;
  std::optional<StateTransferPart> main_;
  std::map<std::int64_t, StateTransferPart> supplements_;
};

}  // namespace dtpp
