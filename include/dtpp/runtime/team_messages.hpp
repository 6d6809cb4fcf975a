#pragma once
// The protocol's messages as the runtime sees them (domain structs, one meaning per field). Only
// team_wire.hpp knows how they travel in the generated LCM structs of lcmtypes/dtpp.

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "dtpp/comm/team_channel.hpp"
#include "dtpp/core/grid_world.hpp"
#include "dtpp/core/loop/value_table_policy.hpp"
#include "dtpp/core/scenario.hpp"
#include "dtpp/runtime/distributed_max_sum.hpp"

namespace dtpp {

/// Who sent a message (the transport has checked team, version and sequence already).
struct Peer {
  AgentId id = 0;
  std::int64_t incarnation = 0;
};

// Round ids within a step (resend history keys, ResendRequest::round): 0 barrier,
// 1 + 3 (iteration - 1) + phase for max-sum, -1 for the ready message and local resolution.
constexpr int kBarrierRound = 0;
constexpr int kReadyRound = -1;
constexpr int kResolutionRound = -1;
inline int maxSumRound(int iteration, MaxSumPhase phase) {
  return 1 + 3 * (iteration - 1) + static_cast<int>(phase);
}

/// Step barrier: the sender is at step `step` in `cell` with this evidence and this proposal.
struct BarrierMessage {
  Time step = 0;
  AgentId sender = 0;
  Cell cell;
  ActionId action = -1;    ///< a_{t-1}; -1 at the first step or when unknown
  ObsId observation = -1;  ///< o_t; -1 when none
  std::int64_t task_digest = 0;
  std::int64_t state_digest = 0;
  std::vector<AgentId> members;  ///< the proposed member set, ascending
};

/// One max-sum round of one sender, reduced to the messages addressed to the receiver.
struct MaxSumBatch {
  Time step = 0;
  AgentId sender = 0;
  MaxSumRound round;
};

/// Joint action of one Loc_res component, published by its host.
struct ResolutionMessage {
  Time step = 0;
  AgentId host = 0;
  std::int64_t input_digest = 0;
  std::vector<AgentId> members;
  std::vector<ActionId> actions;  ///< per member
};

/// Value hosting: the values of task `task`'s policy at the points of step `step`, from the
/// task's host, with the digests of the host's state of the step (after the evidence).
struct TaskValuesMessage {
  Time step = 0;
  AgentId host = 0;  ///< filled on receipt
  TaskId task = 0;
  std::int64_t task_digest = 0;
  std::int64_t state_digest = 0;
  std::vector<TaskValueEntry> entries;  ///< sorted by (steps_to_go, state)
};

/// ready(t); the lowest member's names the robot admitted at t + 1.
struct ReadyMessage {
  Time step = 0;
  AgentId sender = 0;
  std::optional<AgentId> admitted;
};

/// "Please send your message of (channel, step, round) again", to `target`.
struct ResendRequest {
  TeamChannel channel = TeamChannel::kBarrier;
  AgentId target = 0;
  Time step = 0;
  int round = 0;
};

/// The relay's announcement of tasks that join at `step` (wire tasks, unchecked).
struct TaskAnnouncement {
  Time step = 0;
  std::vector<TaskSpec> tasks;
};

/// "I have task `task` of your announcement for `step`", to `announcer`.
struct TaskAck {
  Time step = 0;
  AgentId announcer = 0;
  TaskId task = 0;
};

/// "I have your whole state transfer for `step`", to `transfer_sender`.
struct TransferAck {
  Time step = 0;
  AgentId transfer_sender = 0;
};

/// A (re)started robot asks to be admitted; `cell` is its odometry cell when known.
struct JoinRequestMessage {
  std::optional<Cell> cell;
};

/// What a robot is doing, as its heartbeat and status report it.
enum class RobotPhase : std::int8_t {
  kIdle = 0,        ///< not yet part of a step (starting, joining)
  kBarrier = 1,     ///< waiting at the step barrier
  kMaxSum = 2,      ///< running max-sum
  kResolution = 3,  ///< running or waiting for local resolution
  kExecuting = 4,   ///< moving to its target cell
};

struct HeartbeatMessage {
  Time step = 0;
  RobotPhase phase = RobotPhase::kIdle;
  Cell cell;
};

/// A robot in a state transfer's main part.
struct TransferRobot {
  AgentId id = 0;
  Cell cell;
  std::optional<TaskId> commitment;  ///< its commitment decided at the transferred step
};

/// One extra fact about a robot in a state transfer's supplement: it has arrived at task
/// `arrived_at` (and stands in `cell`), or, without a task, it has left the team and may occupy
/// `cell` (its main-part cell among them: that fact says it has left).
struct TransferFact {
  AgentId robot = 0;
  Cell cell;
  std::optional<TaskId> arrived_at;
};

/// One part of a state transfer (state_transfer.hpp): the main part (index 0) carries the state
/// without arrivals and departures, supplement j >= 1 the j-th extra fact of each robot that has
/// one. Every part of a transfer has the same sender, receiver and step.
struct StateTransferPart {
  AgentId sender = 0;  ///< filled on receipt
  AgentId receiver = 0;
  Time step = 0;           ///< the step the receiver takes part from (transferred state's time + 1)
  std::int64_t index = 0;  ///< 0: main part; j >= 1: the j-th supplement
  /// The tasks the part names: the task set (main), the tasks of its arrivals (supplement).
  std::vector<TaskSpec> tasks;
  // Main part only.
  std::int64_t task_digest = 0;
  std::int64_t state_digest = 0;
  std::vector<double> belief;
  std::vector<TransferRobot> robots;
  // Supplement only, at most one per robot.
  std::vector<TransferFact> facts;
};

/// Why a wait inside a step ended early: the member set shrank before the commit (restart the
/// step with `proposal`), or the team has dropped this robot (excluded).
struct StepInterrupt {
  enum class Kind { kRestart, kExcluded };
  Kind kind = Kind::kRestart;
  std::set<AgentId> proposal;  ///< kRestart
  std::string reason;          ///< kExcluded
};

}  // namespace dtpp
