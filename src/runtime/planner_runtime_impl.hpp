#pragma once
// PlannerRuntime's composition (private): the parts of the protocol, each in its own file, and
// the step that drives them. Methods are defined in planner_runtime.cpp (wiring, run, joining)
// and team_step.cpp (the numbered steps of planner_runtime.hpp).

#include <functional>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <variant>

#include "dtpp/runtime/admission.hpp"
#include "dtpp/runtime/joint_actions.hpp"
#include "dtpp/runtime/membership.hpp"
#include "dtpp/runtime/message_store.hpp"
#include "dtpp/runtime/planner_runtime.hpp"
#include "dtpp/runtime/task_relay.hpp"
#include "dtpp/runtime/team_wire.hpp"

namespace dtpp {

/// The evidence a robot carries into the barrier of the next step.
struct StepEvidence {
  ActionId action = -1;
  ObsId observation = -1;
  Cell cell;
};

/// What one run of steps 2-5 agreed on (valid once committed).
struct StepAgreement {
  std::set<AgentId> members;
  std::set<TaskId> added;
  AllocationProblem problem;
  AllocationResult allocation;
  std::optional<AgentId> admitted;
};

struct PlannerRuntime::Impl {
  Impl(const Scenario& s, const Momdp& planning, const Momdp& execution, PolicyLibrary& library,
       AgentId id, TeamTransport& tr, RobotLink& link, ClosedLoopOptions opt, RuntimeOptions r);

  // planner_runtime.cpp
  /// Value hosting: whether we host `k` under the current view (always without hosting).
  bool wouldHost(const TaskSpec& k) const;
  void prefetchAnnounced(const TaskSpec& k, Time join_step);
  void subscribe();
  void heartbeat();
  void republishPending();
  void setPhase(RobotPhase phase);
  void countViolations(int n);
  void fault(Time t, DeathPoint point, const char* where);
  bool teamRunning();
  Time join();
  void run(int steps, const std::function<void(const RuntimeStepRecord&)>& on_step);
  RuntimeStatus status() const;

  // team_step.cpp
  /// Steps 1-7 of step t; false when the team has excluded us (reason in *excluded).
  bool step(Time t, int steps, StepEvidence& evidence,
            const std::function<void(const RuntimeStepRecord&)>& on_step, std::string* excluded);
  BarrierMessage barrierEvidence(Time t, const StepEvidence& last) const;
  std::variant<StepAgreement, StepInterrupt> attempt(Time t, const std::set<AgentId>& proposal,
                                                     const BarrierMessage& evidence,
                                                     const RuntimeTeamState& snapshot,
                                                     RuntimeStepRecord& rec);
  void commit(Time t, const StepAgreement& agreed, RuntimeStepRecord& rec);
  /// Value hosting, between steps 3 and 4: host our tasks' values, install everyone's.
  std::optional<StepInterrupt> valuesRound(Time t, const std::set<AgentId>& v);
  /// Joined: the transferred tasks get their policies (the evidence of the next step may ask).
  void installOwnPolicies();
  std::variant<AllocationResult, StepInterrupt> allocate(Time t, const std::set<AgentId>& v,
                                                         const AllocationProblem& problem);
  std::variant<std::optional<AgentId>, StepInterrupt> ready(Time t, const std::set<AgentId>& v);
  /// Step 6; a ProtocolViolation of Loc_res is counted and answered with our own action.
  ActionId act(Time t, const Assignment& a, int* held);
  ActionId resolveAction(Time t, const Assignment& a, int* held);
  ActionId ownActionHeldBack(const Assignment& a, int* held);
  RobotArrival execute(Time t, ActionId a);
  void finish(Time done, const Cell& cell);

  const Scenario& scenario;
  PolicyLibrary& library;
  AgentId self;
  ClosedLoopOptions options;
  RuntimeOptions rt;
  std::shared_ptr<RuntimeClock> clock;
  RobotLink& robot;
  std::vector<AgentId> agents;

  TeamWire wire;
  MessageStore store;
  Membership membership;
  TaskRelay relay;
  Admission admission;
  Joiner joiner;

  RuntimeTeamState state;
  TeamPlanner planner;
  JointActions joint;

  Assignment assignment;              // of the last committed step
  std::optional<AgentId> admit_next;  // joiner admitted for the next step
  Time cur = 0;
  Time total_steps = 0;
  bool fresh_join = false;  // the step in progress is our first since (re)joining
  int mismatches = 0;
  bool fault_done = false;
  std::set<TaskId> hosted;  // tasks this robot has hosted (value hosting)

  mutable std::mutex status_mutex;
  RuntimeStatus st;
};

}  // namespace dtpp
