#include "dtpp/runtime/planner_runtime.hpp"

#include <dtpp_lcm/ack_t.hpp>
#include <dtpp_lcm/barrier_t.hpp>
#include <dtpp_lcm/maxsum_batch_t.hpp>
#include <dtpp_lcm/resolution_t.hpp>

#include <climits>
#include <set>
#include <tuple>

namespace dtpp {

namespace {

using Clock = std::chrono::steady_clock;
constexpr std::int32_t kNoTask = INT32_MIN;

// Round ids within a step: 0 barrier, 1 + 3 (iteration - 1) + phase for max-sum, -1 resolution.
constexpr int kBarrierRound = 0;
constexpr int kResolutionRound = -1;  // ack_t.iteration: -1 = not a max-sum round
int maxSumRound(int iteration, MaxSumPhase phase) {
  return 1 + 3 * (iteration - 1) + static_cast<int>(phase);
}

dtpp_lcm::maxsum_batch_t toLcm(Time t, const MaxSumRound& r, const FactorGraph& graph) {
  dtpp_lcm::maxsum_batch_t b{};
  b.step = t;
  b.iteration = r.iteration;
  b.changed = r.changed ? 1 : 0;
  b.phase = static_cast<std::int8_t>(r.phase);
  b.decision = r.decision ? *r.decision : kNoTask;
  for (const QMessage& q : r.q) {
    dtpp_lcm::maxsum_entry_t e{};
    e.kind = dtpp_lcm::maxsum_entry_t::KIND_Q;
    e.receiver = *factorHost(graph, graph.taskIndex(q.task));
    e.task = q.task;
    e.values = {q.chose, q.not_chose};
    b.entries.push_back(e);
  }
  for (const RMessage& m : r.r) {
    dtpp_lcm::maxsum_entry_t e{};
    e.kind = dtpp_lcm::maxsum_entry_t::KIND_R;
    e.receiver = m.agent;
    e.task = m.task;
    e.values = {m.chose, m.not_chose};
    b.entries.push_back(e);
  }
  return b;
}

// Keeps only the entries addressed to `self`: a robot reads messages of its own nodes only.
MaxSumRound fromLcm(const dtpp_lcm::maxsum_batch_t& b, AgentId self) {
  MaxSumRound r;
  r.phase = static_cast<MaxSumPhase>(b.phase);
  r.iteration = b.iteration;
  r.changed = b.changed != 0;
  if (b.decision != kNoTask) r.decision = b.decision;
  for (const auto& e : b.entries) {
    if (e.receiver != self || e.values.size() != 2) continue;
    if (e.kind == dtpp_lcm::maxsum_entry_t::KIND_Q)
      r.q.push_back({b.header.sender, e.task, e.values[0], e.values[1]});
    else
      r.r.push_back({e.task, self, e.values[0], e.values[1]});
  }
  return r;
}

}  // namespace

struct PlannerRuntime::Impl {
  const Scenario& scenario;
  const Momdp& planning_model;
  AgentId self;
  TeamTransport& transport;
  RobotLink& robot;
  ClosedLoopOptions options;
  RuntimeOptions runtime;
  TeamState state;
  TeamPlanner planner;
  std::set<AgentId> members;
  int mismatches = 0;

  // Received, by (step, round, sender).
  std::map<std::tuple<Time, int, AgentId>, dtpp_lcm::barrier_t> barriers;
  std::map<std::tuple<Time, int, AgentId>, dtpp_lcm::maxsum_batch_t> batches;
  std::map<std::tuple<Time, int, AgentId>, dtpp_lcm::resolution_t> resolutions;
  // Sent, by (channel, step, round): re-published on request.
  std::map<std::tuple<int, Time, int>, std::function<void()>> history;
  std::function<void()> latest;  // re-published every resend period while waiting

  Impl(const Scenario& s, const Momdp& planning, const Momdp& execution, PolicyLibrary& library,
       AgentId id, TeamTransport& tr, RobotLink& link, ClosedLoopOptions opt, RuntimeOptions rt)
      : scenario(s),
        planning_model(planning),
        self(id),
        transport(tr),
        robot(link),
        options(opt),
        runtime(rt),
        state(s, execution, library, opt.seed),
        planner(planning, state.scenario().world, opt.planner) {
    for (const AgentSpec& a : s.agents) members.insert(a.id);
    subscribe();
  }

  void subscribe() {
    transport.subscribe<dtpp_lcm::barrier_t>([this](const dtpp_lcm::barrier_t& m) {
      barriers[{m.step, kBarrierRound, m.header.sender}] = m;
    });
    transport.subscribe<dtpp_lcm::maxsum_batch_t>([this](const dtpp_lcm::maxsum_batch_t& m) {
      batches[{m.step, maxSumRound(m.iteration, static_cast<MaxSumPhase>(m.phase)), m.header.sender}] = m;
    });
    transport.subscribe<dtpp_lcm::resolution_t>([this](const dtpp_lcm::resolution_t& m) {
      resolutions[{m.step, kResolutionRound, m.host}] = m;
    });
    transport.subscribe<dtpp_lcm::ack_t>([this](const dtpp_lcm::ack_t& m) {
      if (m.kind != dtpp_lcm::ack_t::KIND_RESEND || m.target != self) return;
      auto it = history.find({m.channel, m.step, m.iteration});
      if (it != history.end()) it->second();
    });
  }

  template <typename Msg>
  void send(TeamChannel channel, Time t, int round, Msg msg) {
    auto publish = [this, msg]() { transport.publish(msg); };
    publish();
    history[{static_cast<int>(channel), t, round}] = publish;
    latest = publish;
  }

  void forget(Time before) {
    for (auto it = history.begin(); it != history.end();)
      it = std::get<1>(it->first) < before ? history.erase(it) : std::next(it);
    auto prune = [before](auto& store) {
      for (auto it = store.begin(); it != store.end();)
        it = std::get<0>(it->first) < before ? store.erase(it) : std::next(it);
    };
    prune(barriers);
    prune(batches);
    prune(resolutions);
  }

  // Polls until `missing()` is empty; re-sends our latest message and requests the missing ones.
  template <typename Missing>
  void await(TeamChannel channel, Time t, int round, Missing missing, const char* what) {
    const auto start = Clock::now();
    auto next_resend = start + runtime.resend_period;
    while (true) {
      const std::vector<AgentId> absent = missing();
      if (absent.empty()) return;
      const auto now = Clock::now();
      if (now - start > runtime.member_timeout)
        throw TeamTimeout("robot " + std::to_string(absent.front()) + " silent for " +
                          std::to_string(runtime.member_timeout.count()) + " ms (" + what +
                          ", step " + std::to_string(t) + ")");
      if (now >= next_resend) {
        if (latest) latest();
        for (AgentId a : absent) {
          dtpp_lcm::ack_t req{};
          req.kind = dtpp_lcm::ack_t::KIND_RESEND;
          req.channel = static_cast<std::int8_t>(channel);
          req.target = a;
          req.step = t;
          req.iteration = round;
          transport.publish(req);
        }
        next_resend = now + runtime.resend_period;
      }
      transport.poll(std::chrono::milliseconds(2));
    }
  }

  template <typename Store>
  std::vector<AgentId> absentFrom(const Store& store, Time t, int round,
                                  const std::vector<AgentId>& who) const {
    std::vector<AgentId> out;
    for (AgentId a : who)
      if (a != self && !store.count({t, round, a})) out.push_back(a);
    return out;
  }

  std::vector<AgentId> memberList() const { return {members.begin(), members.end()}; }

  // 1-2: barrier of step t with the evidence of step t - 1, then the shared state update.
  bool barrier(Time t, ActionId last_action, ObsId last_obs, const Cell& cell) {
    dtpp_lcm::barrier_t b{};
    b.step = t;
    b.cell = {cell.x, cell.y};
    b.action = t > 0 ? last_action : -1;
    b.observation = t > 0 ? last_obs : -1;
    b.task_digest = static_cast<std::int64_t>(state.taskDigest());
    b.belief_digest = static_cast<std::int64_t>(state.beliefDigest());
    b.members = memberList();
    barriers[{t, kBarrierRound, self}] = b;
    send(TeamChannel::kBarrier, t, kBarrierRound, b);
    await(TeamChannel::kBarrier, t, kBarrierRound,
          [&] { return absentFrom(barriers, t, kBarrierRound, memberList()); }, "barrier");
    bool agree = true;
    for (AgentId a : members) {
      const auto& other = barriers.at({t, kBarrierRound, a});
      agree = agree && other.task_digest == b.task_digest && other.belief_digest == b.belief_digest;
    }
    if (!agree) ++mismatches;
    if (t > 0) {
      StepOutcome outcome;
      for (AgentId a : members) {
        const auto& m = barriers.at({t, kBarrierRound, a});
        outcome.actions[a] = m.action;
        outcome.cells[a] = {m.cell.x, m.cell.y};
        outcome.observations[a] = m.observation;
      }
      state.apply(outcome);
    }
    return agree;
  }

  // 3: allocation.
  AllocationResult allocate(Time t, const AllocationProblem& problem) {
    if (options.planner.allocator != AllocatorKind::kMaxSum) return planner.allocate(problem);
    const FactorGraph graph(problem);
    return runDistributedMaxSum(graph, self, options.planner.max_sum, [&](const MaxSumRound& mine) {
      const int round = maxSumRound(mine.iteration, mine.phase);
      auto lcm = toLcm(t, mine, graph);
      lcm.header.sender = self;
      batches[{t, round, self}] = lcm;
      send(TeamChannel::kMaxSum, t, round, lcm);
      await(TeamChannel::kMaxSum, t, round, [&] { return absentFrom(batches, t, round, memberList()); },
            "max-sum");
      std::map<AgentId, MaxSumRound> all;
      for (AgentId a : members) all[a] = fromLcm(batches.at({t, round, a}), self);
      return all;
    });
  }

  // 4: this robot's action (policy, or the component host's joint action).
  ActionId act(Time t, const Assignment& assignment) {
    const auto& cells = state.cells();
    auto commitment = [&](AgentId a) -> std::optional<TaskId> {
      auto it = assignment.find(a);
      return it == assignment.end() ? std::nullopt : it->second;
    };
    const ActionId own = planner.policyAction(t, cells.at(self), state.belief(),
                                              state.book().tasks(), commitment(self));
    if (!options.planner.local_resolution) return own;
    std::vector<AgentId> ids;
    std::vector<StateId> states;
    for (const auto& [id, cell] : cells) {
      ids.push_back(id);
      states.push_back(state.scenario().world.stateOf(cell));
    }
    for (const auto& group : planner.resolver().partition(states)) {
      std::vector<AgentId> component;
      for (int i : group) component.push_back(ids[i]);
      if (std::find(component.begin(), component.end(), self) == component.end()) continue;
      if (component.size() < 2) return own;
      const AgentId host = component.front();
      if (host == self) {
        dtpp_lcm::resolution_t r{};
        r.step = t;
        r.host = self;
        r.members = component;
        const auto joint = planner.resolveComponent(t, cells, state.belief(), state.book().tasks(),
                                                    assignment, component);
        r.actions.assign(joint.begin(), joint.end());
        resolutions[{t, kResolutionRound, self}] = r;
        send(TeamChannel::kResolution, t, kResolutionRound, r);
        return joint.front();
      }
      await(TeamChannel::kResolution, t, kResolutionRound,
            [&] { return absentFrom(resolutions, t, kResolutionRound, {host}); }, "local resolution");
      const auto& r = resolutions.at({t, kResolutionRound, host});
      for (size_t k = 0; k < r.members.size(); ++k)
        if (r.members[k] == self) return r.actions[k];
      throw TeamTimeout("local resolution of robot " + std::to_string(host) + " omits robot " +
                        std::to_string(self));
    }
    return own;
  }

  // 5: command and wait for the arrival, answering re-send requests meanwhile.
  RobotArrival execute(Time t, ActionId a) {
    const Cell from = state.cells().at(self);
    const Cell target = actionTarget(from, a);
    robot.command(t, from, a, state.scenario().world.inside(target) ? target : from);
    auto next_resend = Clock::now() + runtime.resend_period;
    while (true) {
      if (auto arrival = robot.arrival(t)) return *arrival;
      transport.poll(std::chrono::milliseconds(1));
      if (Clock::now() >= next_resend) {
        if (latest) latest();
        next_resend = Clock::now() + runtime.resend_period;
      }
    }
  }

  // A last barrier nobody applies: once every member has reached it, nobody still waits for a
  // message of ours. Then linger briefly for peers that missed our barrier (best effort).
  void finish(Time done, const Cell& cell) {
    dtpp_lcm::barrier_t b{};
    b.step = done;
    b.cell = {cell.x, cell.y};
    b.action = -1;
    b.observation = -1;
    b.members = memberList();
    barriers[{done, kBarrierRound, self}] = b;
    send(TeamChannel::kBarrier, done, kBarrierRound, b);
    try {
      await(TeamChannel::kBarrier, done, kBarrierRound,
            [&] { return absentFrom(barriers, done, kBarrierRound, memberList()); }, "final barrier");
    } catch (const TeamTimeout&) {
      // A peer that left already: nothing is owed to it.
    }
    const auto until = Clock::now() + 25 * runtime.resend_period;
    while (Clock::now() < until) transport.poll(std::chrono::milliseconds(2));
  }

  void run(int steps, const std::function<void(const RuntimeStepRecord&)>& on_step) {
    state.begin();
    ActionId last_action = -1;
    ObsId last_obs = -1;
    Cell cell = state.cells().at(self);
    for (Time t = 0; t <= steps; ++t) {
      const auto t0 = Clock::now();
      forget(t - 1);
      RuntimeStepRecord rec;
      rec.t = t;
      rec.robot = self;
      rec.digests_agree = barrier(t, last_action, last_obs, cell);
      rec.cell = state.cells().at(self);
      const AllocationProblem problem =
          planner.allocationProblem(t, state.cells(), state.belief(), state.book().tasks());
      const AllocationResult allocation = allocate(t, problem);
      for (const AllocationTask& task : problem.tasks)
        rec.expected_pure_reward += taskExpectedReward(task, allocation.assignment);
      auto it = allocation.assignment.find(self);
      rec.commitment = it == allocation.assignment.end() ? std::nullopt : it->second;
      rec.maxsum_iterations = allocation.iterations;
      rec.action = act(t, allocation.assignment);
      rec.step_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
      if (on_step) on_step(rec);
      if (t == steps) {
        finish(t + 1, cell);
        break;
      }
      const RobotArrival arrival = execute(t, rec.action);
      last_action = rec.action;
      last_obs = arrival.observation;
      cell = arrival.cell;
    }
  }
};

PlannerRuntime::PlannerRuntime(const Scenario& scenario, const Momdp& planning_model,
                               const Momdp& execution_model, PolicyLibrary& library, AgentId self,
                               TeamTransport& transport, RobotLink& robot,
                               ClosedLoopOptions options, RuntimeOptions runtime)
    : impl_(std::make_unique<Impl>(scenario, planning_model, execution_model, library, self,
                                   transport, robot, options, runtime)) {}

PlannerRuntime::~PlannerRuntime() = default;

void PlannerRuntime::run(int steps, const std::function<void(const RuntimeStepRecord&)>& on_step) {
  impl_->run(steps, on_step);
}

const TeamState& PlannerRuntime::state() const { return impl_->state; }
int PlannerRuntime::digestMismatches() const { return impl_->mismatches; }

}  // namespace dtpp
