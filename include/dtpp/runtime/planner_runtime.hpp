#pragma once
// One robot's planner in a decentralized team (issue 6 "Decentralized runtime"): the per-step
// protocol over a TeamTransport (LCM between processes, memory in tests). The full protocol, its
// guarantees and their assumptions are in docs/runtime.md; in short, step t:
//  1. (external tasks) the relay, the lowest-id member, announces new tasks for a join step and
//     holds its barrier of that step until every member has acknowledged them.
//  2. Barrier: publish (step, cell s_t, a_{t-1}, o_t, digests of the state held before this
//     evidence, the proposed member set); the step's member set V_t is the intersection of the
//     proposals: a member silent for member_timeout is dropped from one's proposal, and one
//     adopts every smaller proposal of a member. Done when every member of V_t proposed V_t.
//  3. The evidence of V_t is applied to the state of t-1 (RuntimeTeamState): belief update in
//     robot-id order, arrivals, payouts, new tasks. Robots that left keep their cells, blocked.
//  4. Allocation among V_t: distributed max-sum (DistributedMaxSum) or the reference solver.
//  5. Ready round: every member publishes "ready(t)" and commits once it holds the ready of
//     every member it does not consider gone. Until it commits, a member that sees a smaller
//     proposal for step t (someone found a member gone) re-runs 2-5 from the state of t-1 with
//     the smaller set. A member never commits while another can still restart, which makes the
//     member set, the allocation and the actions agreed.
//  6. Obtain_partition over every occupied cell (robots that left included, frozen); a component
//     with two or more live robots is resolved by its lowest live id, which publishes the joint
//     action (the others compute it themselves if the host is gone: Loc_res is deterministic);
//     frozen robots stay and nobody moves into the cell of a robot that stays (holdBackMoves).
//  7. Command the robot and wait until it has arrived and observed.
// Where each part lives (docs/runtime.md): message_store (receive, await, resend, purge),
// membership (incarnations, barrier, exclusion), task_relay (1), joint_actions (3, 6),
// admission (join and admission), team_wire (the LCM edge), team_step.cpp (the steps).
// Lost messages: a robot waiting for a message re-requests it (ack_t RESEND) every
// resend_period and re-publishes its own latest message; duplicates are ignored.
// Rejoin: a robot that (re)starts while the team runs sends JOIN; the lowest-id member admits it
// in its ready message for the next step and sends it the state (StateTransfer).

#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <vector>

#include "dtpp/comm/team_transport.hpp"
#include "dtpp/core/loop/closed_loop.hpp"
#include "dtpp/runtime/robot_link.hpp"
#include "dtpp/runtime/runtime_clock.hpp"
#include "dtpp/runtime/runtime_team_state.hpp"
#include "dtpp/runtime/team_messages.hpp"

namespace dtpp {

/// Debug fault injection: the planner stops dead (RuntimeDeath) or stalls at a chosen point of one
/// step (RuntimeOptions::die_at_step, die_point, debug_stall).
enum class DeathPoint {
  kNone,
  kStepStart,  ///< before publishing the barrier of the step
  kMaxSum,     ///< after publishing its first max-sum batch of the step
  kReady,      ///< after publishing its ready message
  kCommitted,  ///< after committing, before local resolution and the command
  kCommanded,  ///< after commanding the robot, before waiting for it
};
/// "start", "maxsum", "ready", "committed", "commanded"; nullopt for anything else.
std::optional<DeathPoint> parseDeathPoint(const std::string& name);

enum class StartMode {
  kFresh,  ///< start at step 0 with every scenario robot
  kJoin,   ///< join a running team (JOIN + state transfer)
  kAuto,   ///< join when a team is heard beyond step 0 within join_listen, else fresh
};

/// Bound of RuntimeOptions::task_admission_delay (steps): the longest task horizon accepted from
/// outside (kMaxTaskHorizon); a longer delay would drop every task.
constexpr int kMaxAdmissionDelay = 1000;

struct RuntimeOptions {
  std::chrono::milliseconds resend_period{20};
  /// A member silent this long (own waiting time; heartbeats count) is considered gone.
  std::chrono::milliseconds member_timeout{10000};
  /// Same for a member never heard from at all (start-up of the team).
  std::chrono::milliseconds startup_timeout{120000};
  /// 0: no heartbeats from the runtime (e.g. a separate heartbeat thread sends them).
  std::chrono::milliseconds heartbeat_period{100};
  StartMode start = StartMode::kAuto;
  std::chrono::milliseconds join_listen{1000};
  std::chrono::milliseconds join_period{200};  ///< JOIN re-sent this often until admitted
  /// 0: wait forever for admission; else throw TeamTimeout after this long.
  std::chrono::milliseconds join_timeout{0};
  /// On exclusion (the team considered this robot gone): rejoin instead of throwing TeamExcluded.
  bool rejoin_on_exclusion = true;
  /// Tasks come from offerTask() (ROS task topic) instead of the scenario's list and generator.
  bool external_tasks = false;
  /// External tasks: before step 0 the relay waits up to this long for a first offered task and
  /// then task_settle more, so that tasks starting at 0 join at 0.
  std::chrono::milliseconds external_start_wait{10000};
  std::chrono::milliseconds task_settle{500};
  /// External tasks: the relay announces an offered task for the join step max(t0, t + D), D =
  /// this many steps (t: the step it announces in), so that a task's host can synthesize its
  /// policy on its library's worker (PolicyLibrary::startWorker) before the task enters; 0: the
  /// task enters at once and its host synthesizes it in that step. In [0, kMaxAdmissionDelay].
  /// Only the relay's value counts: every member takes the join step from the announcement.
  int task_admission_delay = 0;
  /// Joining: the robot's current cell (odometry); nullopt while unknown. Required to join.
  std::function<std::optional<Cell>()> current_cell;
  /// Called once per step when the step is committed, with the agreed member set.
  std::function<void(Time, const std::vector<AgentId>&)> on_commit;
  int die_at_step = -1;  ///< with die_point: debug fault injection
  DeathPoint die_point = DeathPoint::kNone;
  /// > 0: at die_at_step / die_point stall this long (no polling, no heartbeats) instead of
  /// dying: a false suspicion for the others.
  std::chrono::milliseconds debug_stall{0};
  /// Source of every timeout and period; nullptr: the steady clock. A test clock
  /// (ManualRuntimeClock) lets a test drive time.
  std::shared_ptr<RuntimeClock> clock;
  /// Value hosting (docs/runtime.md "Values round"): each live task's policy is synthesized by
  /// its host only (taskHost over V_t), which sends the step's values to the others; false:
  /// every robot synthesizes every task (the earlier protocol). Decisions are the same.
  bool value_hosting = true;
  /// Asked before every wait of run() (about every millisecond while waiting); true ends run()
  /// with RuntimeStopped, e.g. on Ctrl-C or a lost ROS master in planner_node. Empty: never.
  std::function<bool()> stop_requested;
};

/// What one robot decided at one step (compared against dtpp_run by the tests).
struct RuntimeStepRecord {
  Time t = 0;
  AgentId robot = 0;
  Cell cell;
  std::optional<TaskId> commitment;
  ActionId action = 0;
  double expected_pure_reward = 0.0;
  int maxsum_iterations = 0;
  bool digests_agree = true;
  double step_seconds = 0.0;     ///< barrier to command, RuntimeOptions::clock
  std::vector<AgentId> members;  ///< agreed member set V_t
  int attempts = 1;              ///< times the step's agreement ran (restarts + 1)
  std::int64_t task_digest = 0;  ///< digests held at the barrier (before the evidence of t - 1)
  std::int64_t state_digest = 0;
  int held_back = 0;  ///< actions of the robot's component changed by holdBackMoves
};

/// Thread-safe summary for heartbeat threads and monitoring.
struct RuntimeStatus {
  Time step = 0;
  RobotPhase phase = RobotPhase::kIdle;
  Cell cell;
  bool member = false;  ///< false while joining (then no heartbeats may be sent)
  int restarts = 0;
  int rejected_tasks = 0;
  int protocol_violations = 0;
  int tasks_hosted = 0;    ///< value hosting: distinct tasks this robot has hosted
  int values_refused = 0;  ///< received tables not used (digest or points differ): synthesized
};

class TeamTimeout : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
/// The team has dropped this robot (it was considered gone) and rejoin_on_exclusion is off.
class TeamExcluded : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
/// RuntimeOptions::stop_requested returned true: run() was left at a wait, the team not told.
class RuntimeStopped : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
/// Debug fault injection fired (RuntimeOptions::die_at_step).
class RuntimeDeath : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class PlannerRuntime {
 public:
  /// The scenario, models and library must outlive the runtime; `options.seed` must be the team's
  /// common seed (generated tasks).
  PlannerRuntime(const Scenario& scenario, const Momdp& planning_model,
                 const Momdp& execution_model, PolicyLibrary& library, AgentId self,
                 TeamTransport& transport, RobotLink& robot, ClosedLoopOptions options,
                 RuntimeOptions runtime = {});
  ~PlannerRuntime();

  /// Runs until step `steps` (commands and waits for each arrival); calls `on_step` per step.
  /// Throws TeamExcluded, TeamTimeout (joining), RuntimeDeath (debug), TransportError.
  void run(int steps, const std::function<void(const RuntimeStepRecord&)>& on_step = {});
  /// External task source (any thread): the task is checked and, when this robot is the relay,
  /// announced to the team. Returns false for a task that fails checkTask().
  bool offerTask(const TaskSpec& task);

  const RuntimeTeamState& state() const;
  int digestMismatches() const;
  RuntimeStatus status() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dtpp
