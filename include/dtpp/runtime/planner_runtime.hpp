#pragma once
// One robot's planner in a decentralized team (issue "Decentralized runtime"): the per-step
// protocol over a TeamTransport (LCM between processes, memory in tests).
//
// Step t, every robot in lockstep:
//  1. Barrier: publish (step, cell s_t, action a_{t-1}, observation o_t, digests of the task set
//     and belief held before this evidence); wait for every member's barrier of step t.
//  2. Apply the evidence of all robots through TeamState (belief update in robot-id order,
//     arrivals, payouts, new tasks): every robot now holds the same state.
//  3. Allocation: distributed max-sum (DistributedMaxSum), or the configured reference solver
//     computed locally.
//  4. Obtain_partition; a robot alone follows its policy; a component's lowest-id robot hosts
//     Loc_res and publishes the joint action, the others wait for it.
//  5. Command the robot and wait until it has arrived and observed.
// Lost messages: a robot waiting for a message re-requests it (ack_t RESEND) every
// resend_period and re-publishes its own latest message; every robot keeps the messages of the
// current and previous step to answer requests. Duplicates are ignored.

#include <chrono>
#include <functional>
#include <map>
#include <memory>

#include "dtpp/comm/team_transport.hpp"
#include "dtpp/core/loop/closed_loop.hpp"
#include "dtpp/runtime/distributed_max_sum.hpp"
#include "dtpp/runtime/robot_link.hpp"

namespace dtpp {

struct RuntimeOptions {
  std::chrono::milliseconds resend_period{20};
  /// A member silent this long while awaited aborts the step with TeamTimeout.
  std::chrono::milliseconds member_timeout{10000};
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
  double step_seconds = 0.0;  ///< barrier to command, wall clock
};

class TeamTimeout : public std::runtime_error {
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

  /// Runs steps 0 .. steps-1 (commands and waits for each arrival); calls `on_step` per step.
  void run(int steps, const std::function<void(const RuntimeStepRecord&)>& on_step = {});

  const TeamState& state() const;
  int digestMismatches() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dtpp
