// The step of PlannerRuntime, in the order of the numbered steps of planner_runtime.hpp.

#include <algorithm>

#include "dtpp/core/error.hpp"
#include "dtpp/core/expected_reward.hpp"
#include "dtpp/runtime/hold_back.hpp"
#include "planner_runtime_impl.hpp"

namespace dtpp {

namespace {
bool contains(const std::vector<AgentId>& c, AgentId id) {
  return std::find(c.begin(), c.end(), id) != c.end();
}
}  // namespace

BarrierMessage PlannerRuntime::Impl::barrierEvidence(Time t, const StepEvidence& last) const {
  const std::optional<Cell> join_cell =
      fresh_join && rt.current_cell ? rt.current_cell() : std::nullopt;
  const bool carried = t > 0 && !fresh_join;
  BarrierMessage b;
  b.step = t;
  b.sender = self;
  b.cell = join_cell ? *join_cell : carried ? last.cell : state.cells().at(self);
  b.action = carried ? last.action : -1;
  b.observation = carried ? last.observation : -1;
  b.task_digest = state.taskDigest();
  b.state_digest = state.stateDigest();
  return b;
}

bool PlannerRuntime::Impl::step(Time t, int steps, StepEvidence& last,
                                const std::function<void(const RuntimeStepRecord&)>& on_step,
                                std::string* excluded) {
  cur = t;
  fault(t, DeathPoint::kStepStart, "at the start of the step");
  const auto t0 = clock->now();
  store.forget(t - 1);
  relay.forget(t - 1);
  std::set<AgentId> proposal = membership.initialProposal(admit_next);
  // 1. External tasks: the relay announces and waits for the acknowledgements.
  if (rt.external_tasks) {
    if (membership.lowest() == self && t == 0 && rt.external_start_wait.count() > 0)
      relay.awaitFirstOffer(rt.external_start_wait, rt.task_settle);
    if (relay.announceOffered(t)) {
      setPhase(RobotPhase::kIdle);
      relay.awaitAcks(t, proposal);
    }
  }
  const RuntimeTeamState snapshot = state;
  const BarrierMessage evidence = barrierEvidence(t, last);
  RuntimeStepRecord rec;
  rec.t = t;
  rec.robot = self;
  rec.task_digest = evidence.task_digest;
  rec.state_digest = evidence.state_digest;
  rec.attempts = 0;
  // 2-5, again with a smaller proposal until committed.
  StepAgreement agreed;
  while (true) {
    ++rec.attempts;
    auto result = attempt(t, proposal, evidence, snapshot, rec);
    if (auto* done = std::get_if<StepAgreement>(&result)) {
      agreed = std::move(*done);
      break;
    }
    StepInterrupt& stop = std::get<StepInterrupt>(result);
    if (stop.kind == StepInterrupt::Kind::kExcluded) {
      *excluded = stop.reason;
      return false;
    }
    proposal = stop.proposal;
    store.dropOwnAttempt(t);
    std::lock_guard<std::mutex> lock(status_mutex);
    ++st.restarts;
  }
  commit(t, agreed, rec);
  // 6. Local resolution, then 7. the command.
  rec.action = act(t, agreed.allocation.assignment, &rec.held_back);
  rec.step_seconds = seconds(clock->now() - t0);
  if (on_step) on_step(rec);
  if (t == steps) {
    finish(t + 1, rec.cell);
    return true;
  }
  const RobotArrival arrival = execute(t, rec.action);
  last = {rec.action, arrival.observation, arrival.cell};
  return true;
}

// Steps 2-5 from the state of t - 1 (`snapshot`) with `proposal`.
std::variant<StepAgreement, StepInterrupt> PlannerRuntime::Impl::attempt(
    Time t, const std::set<AgentId>& proposal, const BarrierMessage& evidence,
    const RuntimeTeamState& snapshot, RuntimeStepRecord& rec) {
  StepAgreement out;
  // 2. Barrier.
  setPhase(RobotPhase::kBarrier);
  auto members = membership.barrier(t, proposal, evidence);
  if (auto* stop = std::get_if<StepInterrupt>(&members)) return *stop;
  out.members = std::get<std::set<AgentId>>(members);
  const std::set<AgentId>& v = out.members;
  // 3. The evidence of V_t applied to the state of t - 1.
  state = snapshot;
  if (t > 0)
    countViolations(joint.applyEvidence(store, t, v, snapshot, assignment, state));
  else
    joint.departAtStart(v, state);
  out.added = relay.joinAnnounced(t, v, state);
  rec.digests_agree = true;
  for (AgentId a : v) {
    const BarrierMessage& other = *store.barrier(t, a);
    rec.digests_agree = rec.digests_agree && other.task_digest == evidence.task_digest &&
                        other.state_digest == evidence.state_digest;
  }
  // Values round (value hosting): every live task's policy or its host's table.
  if (rt.value_hosting)
    if (auto stop = valuesRound(t, v)) return *stop;
  // 4. Allocation among V_t.
  out.problem = planner.allocationProblem(t, state.aliveCells(), state.belief(),
                                          JointActions::allocationTasks(state));
  auto allocation = allocate(t, v, out.problem);
  if (auto* stop = std::get_if<StepInterrupt>(&allocation)) return *stop;
  out.allocation = std::get<AllocationResult>(allocation);
  // 5. Ready round.
  auto admitted = ready(t, v);
  if (auto* stop = std::get_if<StepInterrupt>(&admitted)) return *stop;
  out.admitted = std::get<std::optional<AgentId>>(admitted);
  return out;
}

// Committed: from here on, nobody can restart step t.
void PlannerRuntime::Impl::commit(Time t, const StepAgreement& agreed, RuntimeStepRecord& rec) {
  const std::set<AgentId>& v = agreed.members;
  if (!rec.digests_agree) ++mismatches;
  membership.commit(v);
  assignment = agreed.allocation.assignment;
  relay.commit(agreed.added);
  admit_next = agreed.admitted;
  admission.commit(t, agreed.admitted, v, state, assignment);
  if (rt.on_commit) rt.on_commit(t, std::vector<AgentId>(v.begin(), v.end()));
  fault(t, DeathPoint::kCommitted, "after the commit");
  rec.cell = state.cells().at(self);
  rec.members.assign(v.begin(), v.end());
  for (const AllocationTask& task : agreed.problem.tasks)
    rec.expected_pure_reward += taskExpectedReward(task, agreed.allocation.assignment);
  rec.commitment = commitmentOf(agreed.allocation.assignment, self);
  rec.maxsum_iterations = agreed.allocation.iterations;
}

// 4. Distributed max-sum: our MaxSumAgent, one round per exchange; a smaller proposal of a
// member, a member gone or a member at the next barrier ends it.
std::variant<AllocationResult, StepInterrupt> PlannerRuntime::Impl::allocate(
    Time t, const std::set<AgentId>& v, const AllocationProblem& problem) {
  setPhase(RobotPhase::kMaxSum);
  if (options.planner.allocator != AllocatorKind::kMaxSum) return planner.allocate(problem);
  const FactorGraph graph(problem);
  MaxSumAgent agent(graph, self, options.planner.max_sum);
  bool first = true;
  while (!agent.done()) {
    const MaxSumRound& mine = agent.outgoing();
    const int round = maxSumRound(mine.iteration, mine.phase);
    store.put(MaxSumBatch{t, self, TeamWire::ownView(mine, graph, self)});
    store.send(TeamChannel::kMaxSum, t, round, wire.publisher(t, mine, graph));
    if (first) fault(t, DeathPoint::kMaxSum, "in max-sum");
    first = false;
    auto missing = [&] {
      std::vector<AgentId> out;
      for (AgentId a : v)
        if (a != self && !(store.batch(t, round, a) && membership.inView(t, a, v)))
          out.push_back(a);
      return out;
    };
    auto check = [&]() -> std::optional<StepInterrupt> {
      if (auto stop = membership.checkRestart(t, v, true)) return stop;
      return membership.checkMovedOn(t, v);
    };
    if (auto stop = store.await(TeamChannel::kMaxSum, t, round, missing, check)) return *stop;
    std::map<AgentId, MaxSumRound> all;
    for (AgentId a : v) all[a] = *store.batch(t, round, a);
    agent.receive(all);
  }
  countViolations(agent.violations());
  return agent.result();
}

// 5. Commits once the ready of every member not gone is in; the lowest member's ready names the
// robot admitted at t + 1.
std::variant<std::optional<AgentId>, StepInterrupt> PlannerRuntime::Impl::ready(
    Time t, const std::set<AgentId>& v) {
  setPhase(RobotPhase::kResolution);
  const ReadyMessage mine{t, self, admission.choose(v, state)};
  store.put(mine);
  store.send(TeamChannel::kAck, t, kReadyRound, [this, mine] { wire.publish(mine); });
  fault(t, DeathPoint::kReady, "after its ready");
  auto missing = [&] {
    std::vector<AgentId> out;
    for (AgentId a : v)
      if (a != self && !membership.gone(a) && !(store.ready(t, a) && membership.inView(t, a, v)))
        out.push_back(a);
    return out;
  };
  auto check = [&] { return membership.checkRestart(t, v, false); };
  if (auto stop = store.await(TeamChannel::kAck, t, kReadyRound, missing, check)) return *stop;
  return admission.admitted(store.ready(t, *v.begin()), v);
}

// 6. Our action: alone, or in a component resolved by its lowest live member (whose joint action
// we take when its inputs match ours; else we compute it ourselves: Loc_res is deterministic).
ActionId PlannerRuntime::Impl::act(Time t, const Assignment& a, int* held) {
  try {
    return resolveAction(t, a, held);
  } catch (const ProtocolViolation&) {
    // Loc_res rejected what the members reported (e.g. two robots in one cell): our own action,
    // held back from every occupied cell.
    countViolations(1);
    return ownActionHeldBack(a, held);
  }
}

// Our policy action, held back from every cell a robot stays in (no local resolution).
ActionId PlannerRuntime::Impl::ownActionHeldBack(const Assignment& a, int* held) {
  const PlanningCells pc = state.planningCells();
  std::map<AgentId, ActionId> mine_only{{self, joint.ownAction(state, a, self)}};
  *held = holdBackMoves(state.scenario().world, pc.cells, pc.frozen, mine_only);
  return mine_only.at(self);
}

ActionId PlannerRuntime::Impl::resolveAction(Time t, const Assignment& a, int* held) {
  *held = 0;
  if (!joint.localResolution()) return ownActionHeldBack(a, held);
  const ActionId own = joint.ownAction(state, a, self);
  const PlanningCells pc = state.planningCells();
  for (const auto& component : joint.components(state, pc)) {
    if (!contains(component, self)) continue;
    if (component.size() < 2) return own;
    std::vector<AgentId> live, wire_members;
    for (AgentId id : component) {
      if (!pc.frozen.count(id)) live.push_back(id);
      if (joint.isAgent(id)) wire_members.push_back(id);
    }
    const AgentId host = live.front();
    const std::int64_t digest = JointActions::resolutionDigest(state, t, a, wire_members);
    if (host == self) {
      const auto actions = joint.resolveJoint(state, pc, a, component, held);
      if (live.size() >= 2) {
        ResolutionMessage r{t, self, digest, wire_members, {}};
        for (AgentId id : wire_members) r.actions.push_back(actions.at(id));
        store.put(r);
        store.send(TeamChannel::kResolution, t, kResolutionRound, [this, r] { wire.publish(r); });
      }
      return actions.at(self);
    }
    auto missing = [&] {
      if (store.resolution(t, host) || membership.gone(host)) return std::vector<AgentId>{};
      return std::vector<AgentId>{host};
    };
    auto never = [] { return std::optional<StepInterrupt>(); };
    store.await(TeamChannel::kResolution, t, kResolutionRound, missing, never);
    const ResolutionMessage* r = store.resolution(t, host);
    if (r && r->input_digest == digest)
      for (size_t k = 0; k < r->members.size() && k < r->actions.size(); ++k)
        if (r->members[k] == self) return r->actions[k];
    if (r) countViolations(1);  // the host disagrees
    return joint.resolveJoint(state, pc, a, component, held).at(self);
  }
  return own;
}

// 7. Command the robot and wait until it has arrived and observed.
RobotArrival PlannerRuntime::Impl::execute(Time t, ActionId a) {
  setPhase(RobotPhase::kExecuting);
  const Cell from = state.cells().at(self);
  const Cell target = actionTarget(from, a);
  robot.command(t, from, a, state.scenario().world.inside(target) ? target : from);
  fault(t, DeathPoint::kCommanded, "after the command");
  while (true) {
    if (auto arrival = robot.arrival(t)) return *arrival;
    store.pollOnce(1);
  }
}

// A last barrier nobody applies: once every member has reached it, nobody still waits for a
// message of ours. Then linger briefly for peers that missed our barrier (best effort).
void PlannerRuntime::Impl::finish(Time done, const Cell& cell) {
  setPhase(RobotPhase::kIdle);
  const std::set<AgentId>& view = membership.view();
  BarrierMessage b;
  b.step = done;
  b.sender = self;
  b.cell = cell;
  b.members.assign(view.begin(), view.end());
  store.put(b);
  store.send(TeamChannel::kBarrier, done, kBarrierRound, [this, b] { wire.publish(b); });
  auto missing = [&] {
    std::vector<AgentId> out;
    for (AgentId a : view)
      if (a != self && !membership.gone(a) && !store.barrier(done, a)) out.push_back(a);
    return out;
  };
  store.await(TeamChannel::kBarrier, done, kBarrierRound, missing,
              [] { return std::optional<StepInterrupt>(); });
  const auto until = clock->now() + 25 * rt.resend_period;
  while (clock->now() < until) store.pollOnce(2);
}

}  // namespace dtpp
