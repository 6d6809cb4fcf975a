#include "dtpp/runtime/planner_runtime.hpp"

#include <dtpp_lcm/ack_t.hpp>
#include <dtpp_lcm/barrier_t.hpp>
#include <dtpp_lcm/heartbeat_t.hpp>
#include <dtpp_lcm/join_request_t.hpp>
#include <dtpp_lcm/maxsum_batch_t.hpp>
#include <dtpp_lcm/resolution_t.hpp>
#include <dtpp_lcm/state_transfer_t.hpp>
#include <dtpp_lcm/task_announce_t.hpp>

#include <algorithm>
#include <climits>
#include <mutex>
#include <set>
#include <thread>
#include <tuple>

#include "dtpp/comm/digest.hpp"
#include "dtpp/core/expected_reward.hpp"
#include "dtpp/runtime/hold_back.hpp"
#include "dtpp/runtime/state_transfer.hpp"
#include "dtpp/runtime/task_wire.hpp"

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

using Clock = std::chrono::steady_clock;
using Hb = dtpp_lcm::heartbeat_t;
constexpr std::int32_t kNoTask = INT32_MIN;

// Round ids within a step (history keys and ack_t.iteration): 0 barrier, 1 + 3 (iteration - 1) +
// phase for max-sum, -1 for the ready message and for local resolution (other channels).
constexpr int kBarrierRound = 0;
constexpr int kReadyRound = -1;
constexpr int kResolutionRound = -1;
int maxSumRound(int iteration, MaxSumPhase phase) {
  return 1 + 3 * (iteration - 1) + static_cast<int>(phase);
}

double seconds(Clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

// Thrown inside a step when the member set shrinks before the step is committed: the step is run
// again from its start with `proposal`.
struct Restart {
  std::set<AgentId> proposal;
};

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

template <typename Container>
bool contains(const Container& c, AgentId id) {
  return std::find(c.begin(), c.end(), id) != c.end();
}

bool sameSet(const std::vector<std::int32_t>& list, const std::set<AgentId>& set) {
  return list.size() == set.size() && std::equal(list.begin(), list.end(), set.begin());
}

}  // namespace

struct PlannerRuntime::Impl {
  const Scenario& scenario;
  AgentId self;
  TeamTransport& transport;
  RobotLink& robot;
  ClosedLoopOptions options;
  RuntimeOptions rt;
  RuntimeTeamState state;
  TeamPlanner planner;
  std::vector<AgentId> agents;
  int mismatches = 0;

  // The last committed step: its member set (every agent before step 0) and assignment.
  std::set<AgentId> view;
  Assignment assignment;
  std::optional<AgentId> admit_next;  // joiner admitted for the next step
  Time cur = 0;

  // Received, latest per key. Barriers: by (step, sender); batches: (step, round, sender).
  std::map<std::pair<Time, AgentId>, dtpp_lcm::barrier_t> barriers;
  std::map<std::tuple<Time, int, AgentId>, dtpp_lcm::maxsum_batch_t> batches;
  std::map<std::pair<Time, AgentId>, dtpp_lcm::resolution_t> resolutions;
  std::map<std::pair<Time, AgentId>, dtpp_lcm::ack_t> readys;
  // Sent, by (channel, step, round): re-published on request.
  std::map<std::tuple<int, Time, int>, std::function<void()>> history;
  std::function<void()> latest;  // re-published every resend period while waiting
  Clock::time_point next_resend = Clock::now(), next_heartbeat = Clock::now();

  // Liveness, in seconds of our own waiting (time spent computing does not make others silent).
  double clock = 0.0;
  std::map<AgentId, double> last_heard;
  std::map<AgentId, std::int64_t> incarnation;
  Time max_heard_step = -1;

  // Rejoin, member side.
  struct JoinRequest {
    std::int64_t incarnation = 0;
    bool cell_known = false;
    Cell cell;
    double heard = 0.0;
  };
  std::map<AgentId, JoinRequest> joins;
  struct Outgoing {
    AgentId receiver = 0;
    Time step = 0;
    std::vector<dtpp_lcm::state_transfer_t> parts;
    bool acked = false;
  };
  std::optional<Outgoing> outgoing;
  // Rejoin, joiner side.
  bool joining = false;
  bool fresh_join = false;  // the step in progress is our first since (re)joining
  Time total_steps = 0;
  StateTransferAssembler assembler;
  bool assembler_changed = false;
  Time joined_step = -1;
  AgentId transfer_sender = -1;

  // External tasks.
  std::mutex inbox_mutex;
  std::vector<TaskSpec> inbox;
  std::map<TaskId, TaskSpec> topic_tasks;  // offered, not yet in the task set
  std::set<TaskId> joined;                 // in the task set (or paid)
  std::map<std::pair<Time, AgentId>, std::map<TaskId, TaskSpec>> announced;  // (step, announcer)
  struct MyAnnouncement {
    dtpp_lcm::task_announce_t msg;
    std::map<TaskId, std::set<AgentId>> acks;
  };
  std::map<Time, std::vector<MyAnnouncement>> mine;  // by join step
  int rejected_tasks = 0;

  mutable std::mutex status_mutex;
  RuntimeStatus st;
  bool fault_done = false;

  Impl(const Scenario& s, const Momdp& planning, const Momdp& execution, PolicyLibrary& library,
       AgentId id, TeamTransport& tr, RobotLink& link, ClosedLoopOptions opt, RuntimeOptions r)
      : scenario(s),
        self(id),
        transport(tr),
        robot(link),
        options(opt),
        rt(r),
        state(s, execution, library, opt.seed, !r.external_tasks),
        planner(planning, state.scenario().world, opt.planner) {
    for (const AgentSpec& a : s.agents) {
      agents.push_back(a.id);
      view.insert(a.id);
    }
    subscribe();
  }

  // ------------------------------------------------------------------------------- status

  // Debug fault injection: die (RuntimeDeath) or stall without polling at the chosen point.
  void fault(Time t, DeathPoint point, const char* where) {
    if (t != rt.die_at_step || point != rt.die_point || fault_done) return;
    fault_done = true;
    if (rt.debug_stall.count() > 0) {
      std::this_thread::sleep_for(rt.debug_stall);
      return;
    }
    throw RuntimeDeath(std::string("debug death ") + where + " of step " + std::to_string(t));
  }

  void setPhase(std::int8_t phase) {
    std::lock_guard<std::mutex> lock(status_mutex);
    st.step = cur;
    st.phase = phase;
    st.cell = state.cells().count(self) ? state.cells().at(self) : Cell{};
    st.member = !joining;
  }
  void countViolation() {
    std::lock_guard<std::mutex> lock(status_mutex);
    ++st.protocol_violations;
  }

  // ------------------------------------------------------------------------- receiving

  // Liveness and incarnation filter of protocol messages. A member that restarted keeps its old
  // incarnation's place until it times out; its new incarnation must join.
  bool accept(const dtpp_lcm::header_t& h) {
    auto inc = incarnation.find(h.sender);
    if (inc == incarnation.end()) {
      incarnation[h.sender] = h.incarnation;
    } else if (inc->second != h.incarnation) {
      if (view.count(h.sender) && !joining) return false;
      inc->second = h.incarnation;
    }
    last_heard[h.sender] = clock;
    return true;
  }

  void purge(Time t, AgentId sender) {
    for (auto it = batches.begin(); it != batches.end();)
      it = std::get<0>(it->first) == t && std::get<2>(it->first) == sender ? batches.erase(it)
                                                                           : std::next(it);
    readys.erase({t, sender});
  }

  void subscribe() {
    transport.subscribe<dtpp_lcm::barrier_t>([this](const dtpp_lcm::barrier_t& m) {
      if (!accept(m.header)) return;
      max_heard_step = std::max(max_heard_step, m.step);
      const std::pair<Time, AgentId> key{m.step, m.header.sender};
      auto it = barriers.find(key);
      // A new proposal: the sender restarted the step; what it sent before is void.
      if (it != barriers.end() && it->second.members != m.members) purge(m.step, m.header.sender);
      barriers[key] = m;
    });
    transport.subscribe<dtpp_lcm::maxsum_batch_t>([this](const dtpp_lcm::maxsum_batch_t& m) {
      if (!accept(m.header)) return;
      batches[{m.step, maxSumRound(m.iteration, static_cast<MaxSumPhase>(m.phase)),
               m.header.sender}] = m;
    });
    transport.subscribe<dtpp_lcm::resolution_t>([this](const dtpp_lcm::resolution_t& m) {
      if (!accept(m.header)) return;
      resolutions[{m.step, m.host}] = m;
    });
    transport.subscribe<dtpp_lcm::heartbeat_t>([this](const dtpp_lcm::heartbeat_t& m) {
      if (!accept(m.header)) return;
      max_heard_step = std::max(max_heard_step, m.step);
    });
    transport.subscribe<dtpp_lcm::join_request_t>([this](const dtpp_lcm::join_request_t& m) {
      // Not a sign of life of a member: a restarted robot's old place must time out.
      JoinRequest& j = joins[m.header.sender];
      j.incarnation = m.header.incarnation;
      j.cell_known = m.cell_known == 1;
      j.cell = {m.cell.x, m.cell.y};
      j.heard = clock;
    });
    transport.subscribe<dtpp_lcm::task_announce_t>([this](const dtpp_lcm::task_announce_t& m) {
      if (!accept(m.header)) return;
      auto& tasks = announced[{m.step, m.header.sender}];
      for (const auto& wire : m.tasks) {
        const TaskSpec task = fromLcmTask(wire);
        if (checkTask(task, scenario) || m.step >= task.tf) continue;
        tasks[task.id] = task;
        dtpp_lcm::ack_t ack{};
        ack.kind = dtpp_lcm::ack_t::KIND_ACK;
        ack.channel = static_cast<std::int8_t>(TeamChannel::kTask);
        ack.target = m.header.sender;
        ack.step = m.step;
        ack.iteration = task.id;
        transport.publish(ack);
      }
    });
    transport.subscribe<dtpp_lcm::state_transfer_t>([this](const dtpp_lcm::state_transfer_t& m) {
      if (m.receiver != self) return;
      if (joining) {
        assembler_changed = assembler.add(m) || assembler_changed;
      } else if (m.step == joined_step && m.header.sender == transfer_sender) {
        sendTransferAck(m.header.sender, m.step);  // our ack was lost
      }
    });
    transport.subscribe<dtpp_lcm::ack_t>([this](const dtpp_lcm::ack_t& m) {
      if (!accept(m.header)) return;
      if (m.kind == dtpp_lcm::ack_t::KIND_RESEND) {
        if (m.target != self) return;
        auto it = history.find({m.channel, m.step, m.iteration});
        if (it != history.end()) it->second();
        return;
      }
      switch (static_cast<TeamChannel>(m.channel)) {
        case TeamChannel::kAck:  // ready(t)
          if (m.iteration == kReadyRound) readys[{m.step, m.header.sender}] = m;
          break;
        case TeamChannel::kTask: {
          if (m.target != self) break;
          auto it = mine.find(m.step);
          if (it == mine.end()) break;
          for (MyAnnouncement& a : it->second) {
            auto k = a.acks.find(m.iteration);
            if (k != a.acks.end()) k->second.insert(m.header.sender);
          }
          break;
        }
        case TeamChannel::kState:
          if (outgoing && m.target == self && m.header.sender == outgoing->receiver &&
              m.step == outgoing->step)
            outgoing->acked = true;
          break;
        default:
          break;
      }
    });
  }

  // -------------------------------------------------------------------------- sending

  template <typename Msg>
  void send(TeamChannel channel, Time t, int round, Msg msg) {
    auto publish = [this, msg]() { transport.publish(msg); };
    publish();
    history[{static_cast<int>(channel), t, round}] = publish;
    latest = publish;
  }

  void sendTransferAck(AgentId sender, Time step) {
    dtpp_lcm::ack_t ack{};
    ack.kind = dtpp_lcm::ack_t::KIND_ACK;
    ack.channel = static_cast<std::int8_t>(TeamChannel::kState);
    ack.target = sender;
    ack.step = step;
    ack.iteration = -1;
    transport.publish(ack);
  }

  void heartbeat() {
    if (joining) return;  // a joiner must not look alive before it is admitted
    dtpp_lcm::heartbeat_t hb{};
    RuntimeStatus s = status();
    hb.step = std::max(0, s.step);
    hb.phase = s.phase;
    hb.cell = {s.cell.x, s.cell.y};
    transport.publish(hb);
  }

  void republishPending() {
    std::set<AgentId> want = view;
    if (admit_next) want.insert(*admit_next);
    for (auto& [step, list] : mine)
      for (MyAnnouncement& a : list) {
        bool complete = true;
        for (const auto& [id, ackers] : a.acks)
          for (AgentId m : want) complete = complete && (m == self || ackers.count(m) || gone(m));
        if (!complete) transport.publish(a.msg);
      }
    if (outgoing && !outgoing->acked)
      for (const auto& p : outgoing->parts) transport.publish(p);
  }

  // One poll with the periodic duties: re-publish our latest message, pending announcements and
  // transfers every resend period, heartbeats every heartbeat period.
  void pollOnce(int ms) {
    if (rt.stop_requested && rt.stop_requested()) throw RuntimeStopped("stop requested");
    const auto start = Clock::now();
    transport.poll(std::chrono::milliseconds(ms));
    const auto now = Clock::now();
    clock += seconds(now - start);
    if (now >= next_resend) {
      if (latest) latest();
      republishPending();
      next_resend = now + rt.resend_period;
    }
    if (rt.heartbeat_period.count() > 0 && now >= next_heartbeat) {
      heartbeat();
      next_heartbeat = now + rt.heartbeat_period;
    }
  }

  bool gone(AgentId m) const {
    if (m == self) return false;
    auto it = last_heard.find(m);
    if (it == last_heard.end()) return clock > seconds(rt.startup_timeout);
    return clock - it->second > seconds(rt.member_timeout);
  }

  void request(TeamChannel channel, AgentId target, Time t, int round) {
    dtpp_lcm::ack_t req{};
    req.kind = dtpp_lcm::ack_t::KIND_RESEND;
    req.channel = static_cast<std::int8_t>(channel);
    req.target = target;
    req.step = t;
    req.iteration = round;
    transport.publish(req);
  }

  // Polls until `missing()` is empty, requesting what is missing every resend period; `check()`
  // runs before every poll and may throw (Restart, TeamExcluded).
  template <typename Missing, typename Check>
  void await(TeamChannel channel, Time t, int round, Missing missing, Check check) {
    auto next_request = Clock::now() + rt.resend_period;
    while (true) {
      check();
      const std::vector<AgentId> absent = missing();
      if (absent.empty()) return;
      if (Clock::now() >= next_request) {
        for (AgentId a : absent) request(channel, a, t, round);
        next_request = Clock::now() + rt.resend_period;
      }
      pollOnce(2);
    }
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
    prune(readys);
    prune(announced);
    for (auto it = mine.begin(); it != mine.end();)
      it = it->first < before ? mine.erase(it) : std::next(it);
  }

  // --------------------------------------------------------------------- membership checks

  // A member's barrier for step t with a smaller proposal than ours restarts the step; one
  // without us means the team has dropped us. With `silence`, a member gone restarts it too.
  void checkRestart(Time t, const std::set<AgentId>& v, bool silence) {
    std::set<AgentId> next = v;
    for (AgentId m : v) {
      if (m == self) continue;
      if (silence && gone(m)) next.erase(m);
      auto it = barriers.find({t, m});
      if (it == barriers.end() || sameSet(it->second.members, v)) continue;
      if (!contains(it->second.members, self))
        throw TeamExcluded("robot " + std::to_string(m) + " dropped robot " + std::to_string(self) +
                           " at step " + std::to_string(t));
      for (auto n = next.begin(); n != next.end();)
        n = contains(it->second.members, *n) ? std::next(n) : next.erase(n);
    }
    if (next != v) throw Restart{next};
  }

  // A member already at the barrier of t + 1 has committed t without us: the team went on
  // without this robot (it was thought gone). Only rejoining can bring it back in step.
  void checkMovedOn(Time t, const std::set<AgentId>& v) const {
    for (AgentId m : v)
      if (m != self && barriers.count({t + 1, m}))
        throw TeamExcluded("robot " + std::to_string(m) + " committed step " + std::to_string(t) +
                           " without robot " + std::to_string(self));
  }

  // Messages of step t from m count only while m's proposal for t is our member set.
  bool inView(Time t, AgentId m, const std::set<AgentId>& v) const {
    auto it = barriers.find({t, m});
    return it != barriers.end() && sameSet(it->second.members, v);
  }

  // ------------------------------------------------------------------------ barrier

  std::set<AgentId> barrierPhase(Time t, std::set<AgentId> proposal, dtpp_lcm::barrier_t b) {
    setPhase(Hb::PHASE_BARRIER);
    auto publishProposal = [&] {
      b.members.assign(proposal.begin(), proposal.end());
      barriers[{t, self}] = b;
      send(TeamChannel::kBarrier, t, kBarrierRound, b);
    };
    publishProposal();
    auto next_request = Clock::now() + rt.resend_period;
    while (true) {
      bool changed = false;
      for (AgentId m : std::set<AgentId>(proposal)) {
        if (m == self || !proposal.count(m)) continue;
        if (gone(m)) {
          proposal.erase(m);
          changed = true;
          continue;
        }
        auto it = barriers.find({t, m});
        if (it == barriers.end()) continue;
        const auto& theirs = it->second.members;
        if (!contains(theirs, self))
          throw TeamExcluded("robot " + std::to_string(m) + " dropped robot " +
                             std::to_string(self) + " at step " + std::to_string(t));
        for (auto n = proposal.begin(); n != proposal.end();)
          if (contains(theirs, *n)) {
            ++n;
          } else {
            n = proposal.erase(n);
            changed = true;
          }
      }
      if (changed) {
        publishProposal();
        continue;
      }
      checkMovedOn(t, proposal);
      std::vector<AgentId> absent;
      for (AgentId m : proposal)
        if (m != self && !inView(t, m, proposal)) absent.push_back(m);
      if (absent.empty()) return proposal;
      if (Clock::now() >= next_request) {
        for (AgentId a : absent) request(TeamChannel::kBarrier, a, t, kBarrierRound);
        next_request = Clock::now() + rt.resend_period;
      }
      pollOnce(2);
    }
  }

  // ------------------------------------------------------------------- state update

  // The cells a robot that left at this barrier may occupy: where it was at t - 1, plus the
  // target of the action it was to take if that move is possible and nobody is there now.
  std::vector<Cell> departedCells(const RuntimeTeamState& prev, AgentId d,
                                  const std::set<Cell>& occupied) const {
    const Cell from = prev.cells().at(d);
    const ActionId a = intendedAction(prev, assignment, d);
    const Cell to = actionTarget(from, a);
    const GridWorld& w = state.scenario().world;
    const bool may_move =
        a != grid_action::kIdle && w.inside(to) && w.kind(to) != CellKind::kObstacle;
    if (!may_move || occupied.count(to)) return {from};
    if (occupied.count(from)) return {to};  // a robot followed: it did move
    return {from, to};
  }

  void applyEvidence(Time t, const std::set<AgentId>& v, const RuntimeTeamState& prev) {
    std::map<AgentId, RobotStepInput> in;
    std::set<Cell> occupied;
    for (AgentId a : agents) {
      RobotStepInput& r = in[a];
      const bool was = prev.alive().count(a) > 0, is = v.count(a) > 0;
      if (!is) {
        r.kind = was ? RobotStepInput::Kind::kLeft : RobotStepInput::Kind::kAbsent;
        continue;
      }
      const dtpp_lcm::barrier_t& m = barriers.at({t, a});
      r.cell = {m.cell.x, m.cell.y};
      occupied.insert(r.cell);
      if (was && m.action >= 0 && m.observation >= 0) {
        r.kind = RobotStepInput::Kind::kAlive;
        r.action = m.action;
        r.observation = m.observation;
      } else {
        if (was) countViolation();  // a member without evidence: keep its cell only
        r.kind = RobotStepInput::Kind::kJoined;
      }
    }
    for (auto& [a, r] : in)
      if (r.kind == RobotStepInput::Kind::kLeft) r.possible = departedCells(prev, a, occupied);
    state.apply(in);
  }

  // Step 0 with robots that never started: they stay where they are, blocked.
  void departAtStart(const std::set<AgentId>& v) {
    std::map<AgentId, std::vector<Cell>> departed;
    for (AgentId a : agents)
      if (!v.count(a)) departed[a] = {state.cells().at(a)};
    if (departed.empty()) return;
    std::set<AgentId> alive(v.begin(), v.end());
    std::vector<TaskWithArrivals> tasks;
    for (const auto& [id, active] : state.book().tasks())
      tasks.push_back({active.task, active.arrived});
    state.restore(0, state.cells(), alive, departed, state.belief(), tasks);
  }

  // Tasks announced for step t by a member of the step: they join now, in id order.
  std::set<TaskId> joinAnnounced(Time t, const std::set<AgentId>& v) {
    std::map<TaskId, TaskSpec> add;
    for (const auto& [key, tasks] : announced)
      if (key.first == t && v.count(key.second))
        for (const auto& [id, task] : tasks)
          if (!joined.count(id)) add.emplace(id, task);
    std::set<TaskId> out;
    for (const auto& [id, task] : add) {
      state.addTask(task);
      out.insert(id);
    }
    return out;
  }

  // ------------------------------------------------------------------- external tasks

  void drainInbox() {
    std::vector<TaskSpec> got;
    {
      std::lock_guard<std::mutex> lock(inbox_mutex);
      got.swap(inbox);
    }
    for (const TaskSpec& k : got)
      if (!joined.count(k.id)) topic_tasks.emplace(k.id, k);
  }

  bool pendingAnnouncement(TaskId id, Time t) const {
    for (const auto& [key, tasks] : announced)
      if (key.first >= t && (key.second == self || view.count(key.second)) && tasks.count(id))
        return true;
    return false;
  }

  void announce(Time step, const std::vector<TaskSpec>& tasks) {
    MyAnnouncement a;
    a.msg = dtpp_lcm::task_announce_t{};
    a.msg.step = step;
    for (const TaskSpec& k : tasks) {
      a.msg.tasks.push_back(toLcmTask(k));
      a.acks[k.id];
      announced[{step, self}][k.id] = k;
    }
    transport.publish(a.msg);
    mine[step].push_back(std::move(a));
  }

  // The relay (lowest committed member) announces offered tasks with join step max(t0, t) and
  // holds its barrier of t until every member it waits for has acknowledged the tasks of t.
  void relayTasks(Time t, const std::set<AgentId>& proposal) {
    if (!rt.external_tasks) return;
    if (*view.begin() != self) {
      drainInbox();
      return;
    }
    if (t == 0 && rt.external_start_wait.count() > 0) {
      const auto until = Clock::now() + rt.external_start_wait;
      bool any = false;
      while (Clock::now() < until && !any) {
        pollOnce(5);
        std::lock_guard<std::mutex> lock(inbox_mutex);
        any = !inbox.empty();
      }
      const auto settle = Clock::now() + rt.task_settle;
      while (any && Clock::now() < settle) pollOnce(5);
    }
    drainInbox();
    std::map<Time, std::vector<TaskSpec>> batches_by_step;
    for (const auto& [id, k] : topic_tasks) {
      const Time s = std::max(k.t0, t);
      if (joined.count(id) || s >= k.tf || pendingAnnouncement(id, t)) continue;
      batches_by_step[s].push_back(k);
    }
    for (const auto& [s, list] : batches_by_step) announce(s, list);
    setPhase(Hb::PHASE_IDLE);
    auto unacked = [&] {
      std::vector<AgentId> out;
      auto it = mine.find(t);
      if (it == mine.end()) return out;
      for (AgentId m : proposal) {
        if (m == self || gone(m)) continue;
        bool all = true;
        for (const MyAnnouncement& a : it->second)
          for (const auto& [id, ackers] : a.acks) all = all && ackers.count(m);
        if (!all) out.push_back(m);
      }
      return out;
    };
    while (!unacked().empty()) pollOnce(2);
  }

  // ------------------------------------------------------------------------ allocation

  // The task set as the allocation sees it. Arrivals of robots that left still count, but they
  // are no agents of the problem: they are folded into the reward vector (R'(n) = R(n + k) for k
  // such arrivals), which leaves every F_k unchanged.
  std::map<TaskId, ActiveTask> allocationTasks() const {
    std::map<TaskId, ActiveTask> tasks = state.book().tasks();
    if (state.departed().empty()) return tasks;
    for (auto& [id, active] : tasks) {
      int k = 0;
      for (auto it = active.arrived.begin(); it != active.arrived.end();)
        if (state.alive().count(*it)) {
          ++it;
        } else {
          it = active.arrived.erase(it);
          ++k;
        }
      if (k == 0) continue;
      const std::vector<double> r = active.task.reward;
      active.task.reward.clear();
      const int n = std::max(1, static_cast<int>(r.size()) - k);
      for (int i = 0; i < n; ++i) active.task.reward.push_back(rewardForArrivals(r, i + k));
    }
    return tasks;
  }

  AllocationResult allocate(Time t, const std::set<AgentId>& v, const AllocationProblem& problem) {
    setPhase(Hb::PHASE_MAXSUM);
    if (options.planner.allocator != AllocatorKind::kMaxSum) return planner.allocate(problem);
    const FactorGraph graph(problem);
    bool first = true;
    return runDistributedMaxSum(
        graph, self, options.planner.max_sum, [&](const MaxSumRound& round_msg) {
          const int round = maxSumRound(round_msg.iteration, round_msg.phase);
          auto lcm = toLcm(t, round_msg, graph);
          lcm.header.sender = self;
          batches[{t, round, self}] = lcm;
          send(TeamChannel::kMaxSum, t, round, lcm);
          if (first) fault(t, DeathPoint::kMaxSum, "in max-sum");
          first = false;
          await(
              TeamChannel::kMaxSum, t, round,
              [&] {
                std::vector<AgentId> out;
                for (AgentId a : v)
                  if (a != self && !(batches.count({t, round, a}) && inView(t, a, v)))
                    out.push_back(a);
                return out;
              },
              [&] {
                checkRestart(t, v, true);
                checkMovedOn(t, v);
              });
          std::map<AgentId, MaxSumRound> all;
          for (AgentId a : v) all[a] = fromLcm(batches.at({t, round, a}), self);
          return all;
        });
  }

  // ------------------------------------------------------------------------ ready

  std::optional<AgentId> chooseAdmission(const std::set<AgentId>& v) const {
    if (*v.begin() != self) return std::nullopt;
    const std::map<AgentId, Cell> live = state.aliveCells();
    for (const auto& [r, j] : joins) {
      if (v.count(r) || state.alive().count(r) || !j.cell_known) continue;
      if (clock - j.heard > seconds(rt.member_timeout)) continue;
      if (!state.cells().count(r)) continue;
      const std::vector<Cell> possible = state.possibleCells(r);
      if (std::find(possible.begin(), possible.end(), j.cell) == possible.end()) continue;
      bool free = true;
      for (const auto& [id, c] : live) free = free && c != j.cell;
      if (free) return r;
    }
    return std::nullopt;
  }

  // Commits once the ready of every member not gone is in; the lowest member's ready names the
  // robot admitted at t + 1 (its own id when none).
  std::optional<AgentId> readyPhase(Time t, const std::set<AgentId>& v) {
    setPhase(Hb::PHASE_RESOLUTION);
    dtpp_lcm::ack_t r{};
    r.kind = dtpp_lcm::ack_t::KIND_ACK;
    r.channel = static_cast<std::int8_t>(TeamChannel::kAck);
    r.target = chooseAdmission(v).value_or(self);
    r.step = t;
    r.iteration = kReadyRound;
    readys[{t, self}] = r;
    send(TeamChannel::kAck, t, kReadyRound, r);
    fault(t, DeathPoint::kReady, "after its ready");
    await(
        TeamChannel::kAck, t, kReadyRound,
        [&] {
          std::vector<AgentId> out;
          for (AgentId a : v)
            if (a != self && !gone(a) && !(readys.count({t, a}) && inView(t, a, v)))
              out.push_back(a);
          return out;
        },
        [&] { checkRestart(t, v, false); });
    const AgentId lowest = *v.begin();
    auto it = readys.find({t, lowest});
    if (it == readys.end() || it->second.target == lowest) return std::nullopt;
    const AgentId joiner = it->second.target;
    if (v.count(joiner) || !contains(agents, joiner)) return std::nullopt;
    return joiner;
  }

  // ------------------------------------------------------------------------ actions

  std::optional<TaskId> commitmentOf(const Assignment& a, AgentId id) const {
    auto it = a.find(id);
    return it == a.end() ? std::nullopt : it->second;
  }

  // Loc_res of one component followed by holdBackMoves; the same on every robot.
  std::map<AgentId, ActionId> resolveJoint(const RuntimeTeamState& s, const PlanningCells& pc,
                                           const Assignment& a,
                                           const std::vector<AgentId>& component, int* held) const {
    const auto joint =
        planner.resolveComponent(s.time(), pc.cells, s.belief(), s.book().tasks(), a, component);
    std::map<AgentId, ActionId> actions;
    for (size_t k = 0; k < component.size(); ++k) actions[component[k]] = joint[k];
    const int n = holdBackMoves(s.scenario().world, pc.cells, pc.frozen, actions);
    if (held) *held = n;
    return actions;
  }

  std::vector<std::vector<AgentId>> components(const PlanningCells& pc) const {
    std::vector<AgentId> ids;
    std::vector<StateId> states;
    for (const auto& [id, cell] : pc.cells) {
      ids.push_back(id);
      states.push_back(state.scenario().world.stateOf(cell));
    }
    std::vector<std::vector<AgentId>> out;
    for (const auto& group : planner.resolver().partition(states)) {
      std::vector<AgentId> c;
      for (int i : group) c.push_back(ids[i]);
      out.push_back(c);
    }
    return out;
  }

  // The action robot `d` (alive in `s`) was to take at s.time(): what act() computed there.
  ActionId intendedAction(const RuntimeTeamState& s, const Assignment& a, AgentId d) const {
    const ActionId own = planner.policyAction(s.time(), s.cells().at(d), s.belief(),
                                              s.book().tasks(), commitmentOf(a, d));
    if (!options.planner.local_resolution) return own;
    const PlanningCells pc = s.planningCells();
    for (const auto& component : components(pc)) {
      if (!contains(component, d)) continue;
      if (component.size() < 2) return own;
      return resolveJoint(s, pc, a, component, nullptr).at(d);
    }
    return own;
  }

  std::int64_t resolutionDigest(Time t, const Assignment& a,
                                const std::vector<AgentId>& component) const {
    Digest64 d;
    d.addInt(t).addInt(state.stateDigest()).addInt(state.taskDigest());
    for (AgentId id : component) {
      d.addInt(id);
      const auto k = commitmentOf(a, id);
      d.addInt(k ? *k : kNoTask);
    }
    return d.value();
  }

  ActionId act(Time t, const Assignment& a, int* held) {
    *held = 0;
    const ActionId own = planner.policyAction(t, state.cells().at(self), state.belief(),
                                              state.book().tasks(), commitmentOf(a, self));
    const PlanningCells pc = state.planningCells();
    if (!options.planner.local_resolution) {
      std::map<AgentId, ActionId> mine_only{{self, own}};
      *held = holdBackMoves(state.scenario().world, pc.cells, pc.frozen, mine_only);
      return mine_only.at(self);
    }
    for (const auto& component : components(pc)) {
      if (!contains(component, self)) continue;
      if (component.size() < 2) return own;
      std::vector<AgentId> live, wire;
      for (AgentId id : component) {
        if (!pc.frozen.count(id)) live.push_back(id);
        if (contains(agents, id)) wire.push_back(id);
      }
      const AgentId host = live.front();
      const std::int64_t digest = resolutionDigest(t, a, wire);
      if (host == self) {
        const auto joint = resolveJoint(state, pc, a, component, held);
        if (live.size() >= 2) {
          dtpp_lcm::resolution_t r{};
          r.step = t;
          r.host = self;
          r.input_digest = digest;
          for (AgentId id : wire) {
            r.members.push_back(id);
            r.actions.push_back(joint.at(id));
          }
          resolutions[{t, self}] = r;
          send(TeamChannel::kResolution, t, kResolutionRound, r);
        }
        return joint.at(self);
      }
      await(
          TeamChannel::kResolution, t, kResolutionRound,
          [&] {
            if (resolutions.count({t, host}) || gone(host)) return std::vector<AgentId>{};
            return std::vector<AgentId>{host};
          },
          [] {});
      auto it = resolutions.find({t, host});
      if (it != resolutions.end() && it->second.input_digest == digest)
        for (size_t k = 0; k < it->second.members.size(); ++k)
          if (it->second.members[k] == self) return it->second.actions[k];
      // The host is gone or disagrees: Loc_res is deterministic, compute it here.
      if (it != resolutions.end()) countViolation();
      return resolveJoint(state, pc, a, component, held).at(self);
    }
    return own;
  }

  // ------------------------------------------------------------------------ execution

  RobotArrival execute(Time t, ActionId a) {
    setPhase(Hb::PHASE_EXECUTING);
    const Cell from = state.cells().at(self);
    const Cell target = actionTarget(from, a);
    robot.command(t, from, a, state.scenario().world.inside(target) ? target : from);
    fault(t, DeathPoint::kCommanded, "after the command");
    while (true) {
      if (auto arrival = robot.arrival(t)) return *arrival;
      pollOnce(1);
    }
  }

  // A last barrier nobody applies: once every member has reached it, nobody still waits for a
  // message of ours. Then linger briefly for peers that missed our barrier (best effort).
  void finish(Time done, const Cell& cell) {
    setPhase(Hb::PHASE_IDLE);
    dtpp_lcm::barrier_t b{};
    b.step = done;
    b.cell = {cell.x, cell.y};
    b.action = -1;
    b.observation = -1;
    b.members.assign(view.begin(), view.end());
    barriers[{done, self}] = b;
    send(TeamChannel::kBarrier, done, kBarrierRound, b);
    await(
        TeamChannel::kBarrier, done, kBarrierRound,
        [&] {
          std::vector<AgentId> out;
          for (AgentId a : view)
            if (a != self && !gone(a) && !barriers.count({done, a})) out.push_back(a);
          return out;
        },
        [] {});
    const auto until = Clock::now() + 25 * rt.resend_period;
    while (Clock::now() < until) pollOnce(2);
  }

  // ------------------------------------------------------------------------ joining

  bool teamRunning() {
    const auto until = Clock::now() + rt.join_listen;
    while (Clock::now() < until && max_heard_step < 1) pollOnce(5);
    return max_heard_step >= 1;
  }

  // JOIN until a complete state transfer for us has arrived; returns the step we join at (or
  // total_steps + 1 when the team is heard finishing meanwhile).
  Time join() {
    joining = true;
    setPhase(Hb::PHASE_IDLE);
    barriers.clear();
    batches.clear();
    resolutions.clear();
    readys.clear();
    history.clear();
    latest = nullptr;
    outgoing.reset();
    assembler.clear();
    const auto start = Clock::now();
    auto next_join = Clock::now();
    while (true) {
      if (rt.join_timeout.count() > 0 && Clock::now() - start > rt.join_timeout)
        throw TeamTimeout("robot " + std::to_string(self) + " was not admitted within " +
                          std::to_string(rt.join_timeout.count()) + " ms");
      if (Clock::now() >= next_join) {
        const std::optional<Cell> cell = rt.current_cell ? rt.current_cell() : std::nullopt;
        if (cell) {
          dtpp_lcm::join_request_t j{};
          j.last_step = -1;
          j.cell_known = 1;
          j.cell = {cell->x, cell->y};
          transport.publish(j);
        }
        next_join = Clock::now() + rt.join_period;
      }
      pollOnce(2);
      if (max_heard_step > total_steps) return total_steps + 1;  // the team has finished
      if (!assembler_changed) continue;
      assembler_changed = false;
      if (!assembler.tryRestore(state, assignment)) continue;
      break;
    }
    joined_step = assembler.step();
    transfer_sender = assembler.sender();
    sendTransferAck(transfer_sender, joined_step);
    view = state.alive();
    joined.clear();
    for (const auto& [id, active] : state.book().tasks()) joined.insert(id);
    for (AgentId m : view) last_heard[m] = clock;
    admit_next.reset();
    fresh_join = true;
    joining = false;
    return joined_step;
  }

  // ------------------------------------------------------------------------ the step

  void step(Time t, int steps, ActionId& last_action, ObsId& last_obs, Cell& last_cell,
            const std::function<void(const RuntimeStepRecord&)>& on_step) {
    cur = t;
    fault(t, DeathPoint::kStepStart, "at the start of the step");
    const auto t0 = Clock::now();
    forget(t - 1);
    std::set<AgentId> proposal;
    for (AgentId m : view)
      if (!gone(m)) proposal.insert(m);
    if (admit_next) {
      proposal.insert(*admit_next);
      last_heard[*admit_next] = clock;
    }
    proposal.insert(self);
    relayTasks(t, proposal);
    const RuntimeTeamState snapshot = state;
    const std::optional<Cell> join_cell =
        fresh_join && rt.current_cell ? rt.current_cell() : std::nullopt;
    const Cell cell = join_cell              ? *join_cell
                      : t > 0 && !fresh_join ? last_cell
                                             : snapshot.cells().at(self);
    dtpp_lcm::barrier_t evidence{};
    evidence.step = t;
    evidence.cell = {cell.x, cell.y};
    evidence.action = t > 0 && !fresh_join ? last_action : -1;
    evidence.observation = t > 0 && !fresh_join ? last_obs : -1;
    evidence.task_digest = snapshot.taskDigest();
    evidence.belief_digest = snapshot.stateDigest();

    RuntimeStepRecord rec;
    rec.t = t;
    rec.robot = self;
    rec.task_digest = evidence.task_digest;
    rec.state_digest = evidence.belief_digest;
    rec.attempts = 0;
    std::set<AgentId> v;
    std::set<TaskId> added;
    AllocationProblem problem;
    AllocationResult allocation;
    std::optional<AgentId> admitted;
    while (true) {
      ++rec.attempts;
      try {
        v = barrierPhase(t, proposal, evidence);
        state = snapshot;
        if (t > 0)
          applyEvidence(t, v, snapshot);
        else
          departAtStart(v);
        added = joinAnnounced(t, v);
        rec.digests_agree = true;
        for (AgentId a : v) {
          const auto& other = barriers.at({t, a});
          rec.digests_agree = rec.digests_agree && other.task_digest == evidence.task_digest &&
                              other.belief_digest == evidence.belief_digest;
        }
        problem =
            planner.allocationProblem(t, state.aliveCells(), state.belief(), allocationTasks());
        allocation = allocate(t, v, problem);
        admitted = readyPhase(t, v);
        break;
      } catch (const Restart& r) {
        proposal = r.proposal;
        for (auto it = batches.begin(); it != batches.end();)
          it = std::get<0>(it->first) == t && std::get<2>(it->first) == self ? batches.erase(it)
                                                                             : std::next(it);
        readys.erase({t, self});
        for (auto it = history.begin(); it != history.end();)
          it = std::get<1>(it->first) == t && std::get<0>(it->first) != 0 ? history.erase(it)
                                                                          : std::next(it);
        std::lock_guard<std::mutex> lock(status_mutex);
        ++st.restarts;
      }
    }
    // Committed: from here on, nobody can restart step t.
    if (!rec.digests_agree) ++mismatches;
    view = v;
    assignment = allocation.assignment;
    for (TaskId id : added) {
      joined.insert(id);
      topic_tasks.erase(id);
    }
    admit_next = admitted;
    if (outgoing && outgoing->step <= t) outgoing.reset();
    if (admitted && *v.begin() == self)
      outgoing =
          Outgoing{*admitted, t + 1, encodeStateTransfer(state, assignment, *admitted), false};
    if (rt.on_commit) rt.on_commit(t, std::vector<AgentId>(v.begin(), v.end()));
    fault(t, DeathPoint::kCommitted, "after the commit");

    rec.cell = state.cells().at(self);
    rec.members.assign(v.begin(), v.end());
    for (const AllocationTask& task : problem.tasks)
      rec.expected_pure_reward += taskExpectedReward(task, allocation.assignment);
    rec.commitment = commitmentOf(allocation.assignment, self);
    rec.maxsum_iterations = allocation.iterations;
    rec.action = act(t, allocation.assignment, &rec.held_back);
    rec.step_seconds = seconds(Clock::now() - t0);
    if (on_step) on_step(rec);
    if (t == steps) {
      finish(t + 1, rec.cell);
      return;
    }
    const RobotArrival arrival = execute(t, rec.action);
    last_action = rec.action;
    last_obs = arrival.observation;
    last_cell = arrival.cell;
  }

  void run(int steps, const std::function<void(const RuntimeStepRecord&)>& on_step) {
    total_steps = steps;
    Time t = 0;
    const bool join_first =
        rt.start == StartMode::kJoin || (rt.start == StartMode::kAuto && teamRunning());
    if (join_first) {
      t = join();
    } else {
      state.begin();
    }
    ActionId last_action = -1;
    ObsId last_obs = -1;
    Cell last_cell;
    while (t <= steps) {
      try {
        step(t, steps, last_action, last_obs, last_cell, on_step);
        fresh_join = false;
        ++t;
      } catch (const TeamExcluded&) {
        // Dropped at our first step after joining: the admission did not reach every member.
        if (!rt.rejoin_on_exclusion && !fresh_join) throw;
        t = join();
      }
    }
  }

  RuntimeStatus status() const {
    std::lock_guard<std::mutex> lock(status_mutex);
    RuntimeStatus s = st;
    s.rejected_tasks = rejected_tasks;
    return s;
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

bool PlannerRuntime::offerTask(const TaskSpec& task) {
  TaskSpec k = task;
  std::sort(k.candidates.begin(), k.candidates.end());
  if (checkTask(k, impl_->scenario)) {
    std::lock_guard<std::mutex> lock(impl_->status_mutex);
    ++impl_->rejected_tasks;
    return false;
  }
  std::lock_guard<std::mutex> lock(impl_->inbox_mutex);
  impl_->inbox.push_back(k);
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
