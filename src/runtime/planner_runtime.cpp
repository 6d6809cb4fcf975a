// PlannerRuntime: wiring of the protocol's parts (message store, membership, task relay, join
// and admission), the run loop and joining. The step itself is in team_step.cpp.

#include "dtpp/runtime/planner_runtime.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "dtpp/runtime/task_wire.hpp"
#include "dtpp/runtime/value_hosting.hpp"
#include "planner_runtime_impl.hpp"

namespace dtpp {

std::optional<DeathPoint> parseDeathPoint(const std::string& name) {
  if (name == "start") return DeathPoint::kStepStart;
  if (name == "maxsum") return DeathPoint::kMaxSum;
  if (name == "ready") return DeathPoint::kReady;
  if (name == "committed") return DeathPoint::kCommitted;
  if (name == "commanded") return DeathPoint::kCommanded;
  return std::nullopt;
}

namespace {
std::vector<AgentId> agentIds(const Scenario& s) {
  std::vector<AgentId> out;
  for (const AgentSpec& a : s.agents) out.push_back(a.id);
  return out;
}

// Checked before anything is built: the relay computes join steps with it.
int admissionDelay(const RuntimeOptions& r) {
  if (r.task_admission_delay < 0 || r.task_admission_delay > kMaxAdmissionDelay)
    throw std::invalid_argument("RuntimeOptions::task_admission_delay " +
                                std::to_string(r.task_admission_delay) + " is not in [0, " +
                                std::to_string(kMaxAdmissionDelay) + "]");
  return r.task_admission_delay;
}
}  // namespace

PlannerRuntime::Impl::Impl(const Scenario& s, const Momdp& planning, const Momdp& execution,
                           PolicyLibrary& library, AgentId id, TeamTransport& tr, RobotLink& link,
                           ClosedLoopOptions opt, RuntimeOptions r)
    : scenario(s),
      library(library),
      self(id),
      options(opt),
      rt(std::move(r)),
      clock(rt.clock ? rt.clock : steadyRuntimeClock()),
      robot(link),
      agents(agentIds(s)),
      wire(tr, id),
      store(tr, wire, *clock, id, rt.resend_period, rt.heartbeat_period),
      membership(id, agents, store, rt.member_timeout, rt.startup_timeout),
      relay(s, id, store, membership, admissionDelay(rt),
            [this](const TaskSpec& k, Time join_step) { prefetchAnnounced(k, join_step); }),
      admission(id, agents, store, rt.member_timeout),
      joiner(id, store, membership, {rt.join_period, rt.join_timeout, rt.current_cell}),
      state(s, execution, library, opt.seed, !rt.external_tasks),
      planner(planning, state.scenario().world, opt.planner),
      joint(planner, agents, opt.planner.local_resolution) {
  if (rt.value_hosting) {
    state.deferPolicies();
    // Prefetch only what we will host under the current view.
    state.setPrefetchFilter([this](const TaskSpec& k) { return wouldHost(k); });
  }
  subscribe();
  store.setDuties([this] { republishPending(); }, [this] { heartbeat(); });
  if (rt.stop_requested)
    store.setBeforePoll([this] {
      if (rt.stop_requested()) throw RuntimeStopped("stop requested");
    });
}

bool PlannerRuntime::Impl::wouldHost(const TaskSpec& k) const {
  return !rt.value_hosting || taskHost(k.id, membership.view()) == self;
}

// An announced task that joins after the step in progress: its policy is synthesized on the
// worker meanwhile, so that the step that admits it does not wait for it (a task joining now
// is synthesized in the step, as without a worker). Decisions do not depend on it.
void PlannerRuntime::Impl::prefetchAnnounced(const TaskSpec& k, Time join_step) {
  if (join_step > cur && library.lookaheadSteps() > 0 && wouldHost(k)) library.prefetch(k);
}

void PlannerRuntime::Impl::subscribe() {
  TeamHandlers h;
  h.accept = [this](const Peer& p) { return membership.accept(p, joiner.joining()); };
  h.barrier = [this](const Peer&, const BarrierMessage& m) {
    membership.noteStep(m.step);
    store.put(m);
  };
  h.max_sum = [this](const Peer&, const MaxSumBatch& m) { store.put(m); };
  h.resolution = [this](const Peer&, const ResolutionMessage& m) { store.put(m); };
  h.ready = [this](const Peer&, const ReadyMessage& m) { store.put(m); };
  h.values = [this](const Peer&, const TaskValuesMessage& m) { store.put(m); };
  h.resend = [this](const Peer&, const ResendRequest& m) { store.resend(m); };
  h.heartbeat = [this](const Peer&, const HeartbeatMessage& m) { membership.noteStep(m.step); };
  h.announcement = [this](const Peer& p, const TaskAnnouncement& m) { relay.onAnnouncement(p, m); };
  h.task_ack = [this](const Peer& p, const TaskAck& m) { relay.onAck(p, m); };
  h.transfer_ack = [this](const Peer& p, const TransferAck& m) { admission.onTransferAck(p, m); };
  h.join = [this](const Peer& p, const JoinRequestMessage& m) { admission.onJoinRequest(p, m); };
  h.transfer = [this](const Peer&, const StateTransferPart& m) { joiner.onTransfer(m); };
  wire.subscribe(std::move(h));
}

void PlannerRuntime::Impl::heartbeat() {
  if (joiner.joining()) return;  // a joiner must not look alive before it is admitted
  const RuntimeStatus s = status();
  wire.publish(HeartbeatMessage{std::max(0, s.step), s.phase, s.cell});
}

// Every resend period: our announcements and transfer that are not yet acknowledged.
void PlannerRuntime::Impl::republishPending() {
  std::set<AgentId> want = membership.view();
  if (admit_next) want.insert(*admit_next);
  relay.republishPending(want);
  admission.republish();
}

void PlannerRuntime::Impl::setPhase(RobotPhase phase) {
  std::lock_guard<std::mutex> lock(status_mutex);
  st.step = cur;
  st.phase = phase;
  st.cell = state.cells().count(self) ? state.cells().at(self) : Cell{};
  st.member = !joiner.joining();
}

void PlannerRuntime::Impl::countViolations(int n) {
  std::lock_guard<std::mutex> lock(status_mutex);
  st.protocol_violations += n;
}

// Debug fault injection: die (RuntimeDeath) or stall without polling at the chosen point.
void PlannerRuntime::Impl::fault(Time t, DeathPoint point, const char* where) {
  if (t != rt.die_at_step || point != rt.die_point || fault_done) return;
  fault_done = true;
  if (rt.debug_stall.count() > 0) {
    clock->sleepFor(rt.debug_stall);
    return;
  }
  throw RuntimeDeath(std::string("debug death ") + where + " of step " + std::to_string(t));
}

bool PlannerRuntime::Impl::teamRunning() {
  const auto until = clock->now() + rt.join_listen;
  while (clock->now() < until && membership.maxHeardStep() < 1) store.pollOnce(5);
  return membership.maxHeardStep() >= 1;
}

// JOIN until a complete state transfer for us has arrived; returns the step we join at (or
// total_steps + 1 when the team is heard finishing meanwhile).
Time PlannerRuntime::Impl::join() {
  joiner.begin();
  setPhase(RobotPhase::kIdle);
  store.clear();
  admission.reset();
  const Time t = joiner.join(total_steps, state, assignment);
  if (joiner.joining()) return t;  // the team has finished
  if (rt.value_hosting) installOwnPolicies();
  membership.commit(state.alive());
  relay.resetJoined(state);
  for (AgentId m : membership.view()) membership.heardNow(m);
  admit_next.reset();
  fresh_join = true;
  return t;
}

void PlannerRuntime::Impl::run(int steps,
                               const std::function<void(const RuntimeStepRecord&)>& on_step) {
  total_steps = steps;
  Time t = 0;
  const bool join_first =
      rt.start == StartMode::kJoin || (rt.start == StartMode::kAuto && teamRunning());
  if (join_first)
    t = join();
  else
    state.begin();
  StepEvidence evidence;
  while (t <= steps) {
    std::string excluded;
    if (step(t, steps, evidence, on_step, &excluded)) {
      fresh_join = false;
      ++t;
      continue;
    }
    // Dropped at our first step after joining: the admission did not reach every member.
    if (!rt.rejoin_on_exclusion && !fresh_join) throw TeamExcluded(excluded);
    t = join();
  }
}

RuntimeStatus PlannerRuntime::Impl::status() const {
  std::lock_guard<std::mutex> lock(status_mutex);
  return st;
}

PlannerRuntime::PlannerRuntime(const Scenario& scenario, const Momdp& planning_model,
                               const Momdp& execution_model, PolicyLibrary& library, AgentId self,
                               TeamTransport& transport, RobotLink& robot,
                               ClosedLoopOptions options, RuntimeOptions runtime)
    : impl_(std::make_unique<Impl>(scenario, planning_model, execution_model, library, self,
                                   transport, robot, options, std::move(runtime))) {}

PlannerRuntime::~PlannerRuntime() = default;

void PlannerRuntime::run(int steps, const std::function<void(const RuntimeStepRecord&)>& on_step) {
  impl_->run(steps, on_step);
}

bool PlannerRuntime::offerTask(const TaskSpec& task) {
  TaskSpec k = task;
  std::sort(k.candidates.begin(), k.candidates.end());
  if (checkTask(k, impl_->scenario)) {
    std::lock_guard<std::mutex> lock(impl_->status_mutex);
    ++impl_->st.rejected_tasks;
    return false;
  }
  impl_->relay.offer(k);
  return true;
}

const RuntimeTeamState& PlannerRuntime::state() const {
  return impl_->state;
}
int PlannerRuntime::digestMismatches() const {
  return impl_->mismatches;
}
RuntimeStatus PlannerRuntime::status() const {
  return impl_->status();
}

}  // namespace dtpp
