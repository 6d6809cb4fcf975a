#include "dtpp/runtime/team_wire.hpp"

#include <dtpp_lcm/ack_t.hpp>
#include <dtpp_lcm/barrier_t.hpp>
#include <dtpp_lcm/heartbeat_t.hpp>
#include <dtpp_lcm/join_request_t.hpp>
#include <dtpp_lcm/maxsum_batch_t.hpp>
#include <dtpp_lcm/resolution_t.hpp>
#include <dtpp_lcm/state_transfer_t.hpp>
#include <dtpp_lcm/task_announce_t.hpp>
#include <dtpp_lcm/task_values_t.hpp>

#include <climits>

#include "dtpp/runtime/task_wire.hpp"

namespace dtpp {

namespace {

constexpr std::int32_t kNoTask = INT32_MIN;

using Hb = dtpp_lcm::heartbeat_t;
static_assert(Hb::PHASE_IDLE == static_cast<std::int8_t>(RobotPhase::kIdle) &&
                  Hb::PHASE_BARRIER == static_cast<std::int8_t>(RobotPhase::kBarrier) &&
                  Hb::PHASE_MAXSUM == static_cast<std::int8_t>(RobotPhase::kMaxSum) &&
                  Hb::PHASE_RESOLUTION == static_cast<std::int8_t>(RobotPhase::kResolution) &&
                  Hb::PHASE_EXECUTING == static_cast<std::int8_t>(RobotPhase::kExecuting),
              "RobotPhase travels as heartbeat_t::PHASE_*");

Peer peerOf(const dtpp_lcm::header_t& h) {
  return {h.sender, h.incarnation};
}

dtpp_lcm::cell_t toWire(const Cell& c) {
  dtpp_lcm::cell_t out{};
  out.x = c.x;
  out.y = c.y;
  return out;
}

Cell fromWire(const dtpp_lcm::cell_t& c) {
  return {c.x, c.y};
}

dtpp_lcm::maxsum_batch_t toWire(Time t, const MaxSumRound& r, const FactorGraph& graph) {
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
MaxSumRound fromWire(const dtpp_lcm::maxsum_batch_t& b, AgentId sender, AgentId self) {
  MaxSumRound r;
  r.phase = static_cast<MaxSumPhase>(b.phase);
  r.iteration = b.iteration;
  r.changed = b.changed != 0;
  if (b.decision != kNoTask) r.decision = b.decision;
  for (const auto& e : b.entries) {
    if (e.receiver != self || e.values.size() != 2) continue;
    if (e.kind == dtpp_lcm::maxsum_entry_t::KIND_Q)
      r.q.push_back({sender, e.task, e.values[0], e.values[1]});
    else
      r.r.push_back({e.task, self, e.values[0], e.values[1]});
  }
  return r;
}

// An ack_t of `kind` about `step` with every kind-specific field NONE.
dtpp_lcm::ack_t ack(std::int8_t kind, Time step) {
  dtpp_lcm::ack_t a{};
  a.kind = kind;
  a.step = step;
  a.addressee = a.admitted = a.task = a.resend_round = dtpp_lcm::ack_t::NONE;
  a.resend_channel = dtpp_lcm::ack_t::NONE;
  return a;
}

// The transport has checked that each kind carries its own fields and NONE in the others.
void dispatchAck(const dtpp_lcm::ack_t& m, AgentId self, const TeamHandlers& h) {
  using A = dtpp_lcm::ack_t;
  const Peer from = peerOf(m.header);
  switch (m.kind) {
    case A::KIND_READY:
      if (h.ready) {
        ReadyMessage r{m.step, m.header.sender, std::nullopt};
        if (m.admitted != A::NONE) r.admitted = m.admitted;
        h.ready(from, r);
      }
      break;
    case A::KIND_RESEND:
      if (m.addressee == self && h.resend) {
        h.resend(from,
                 {static_cast<TeamChannel>(m.resend_channel), m.addressee, m.step, m.resend_round});
      }
      break;
    case A::KIND_TASK_ACK:
      if (m.addressee == self && h.task_ack) h.task_ack(from, {m.step, m.addressee, m.task});
      break;
    case A::KIND_TRANSFER_ACK:
      if (m.addressee == self && h.transfer_ack) h.transfer_ack(from, {m.step, m.addressee});
      break;
    default:
      break;
  }
}

template <typename Msg, typename Deliver>
void subscribeAccepted(TeamTransport& t, const TeamHandlers& h, Deliver deliver) {
  t.subscribe<Msg>([h, deliver](const Msg& m) {
    if (h.accept && !h.accept(peerOf(m.header))) return;
    deliver(m);
  });
}

}  // namespace

// Supplements are told apart by task_digest 0, belief_digest = index >= 1 and belief {1}.
dtpp_lcm::state_transfer_t toWire(const StateTransferPart& p) {
  using S = dtpp_lcm::state_transfer_t;
  S m{};
  m.receiver = p.receiver;
  m.step = p.step;
  for (const TaskSpec& t : p.tasks) m.tasks.push_back(toLcmTask(t));
  const auto add = [&m](AgentId id, const Cell& c, const std::optional<TaskId>& task) {
    m.robots.push_back(id);
    m.cells.push_back(toWire(c));
    m.commitments.push_back(task ? *task : S::NO_TASK);
  };
  if (p.index == 0) {
    m.task_digest = p.task_digest;
    m.belief_digest = p.state_digest;
    m.belief = p.belief;
    for (const TransferRobot& r : p.robots) add(r.id, r.cell, r.commitment);
  } else {
    m.task_digest = 0;
    m.belief_digest = p.index;
    m.belief = {1.0};
    for (const TransferFact& f : p.facts) add(f.robot, f.cell, f.arrived_at);
  }
  return m;
}

StateTransferPart fromWire(const dtpp_lcm::state_transfer_t& m) {
  using S = dtpp_lcm::state_transfer_t;
  StateTransferPart p;
  p.sender = m.header.sender;
  p.receiver = m.receiver;
  p.step = m.step;
  for (const auto& t : m.tasks) p.tasks.push_back(fromLcmTask(t));
  const bool supplement = m.task_digest == 0 && m.belief_digest >= 1 && m.belief.size() == 1;
  for (std::size_t i = 0; i < m.robots.size(); ++i) {
    const std::optional<TaskId> task =
        m.commitments[i] == S::NO_TASK ? std::nullopt : std::optional<TaskId>(m.commitments[i]);
    if (supplement)
      p.facts.push_back({m.robots[i], fromWire(m.cells[i]), task});
    else
      p.robots.push_back({m.robots[i], fromWire(m.cells[i]), task});
  }
  if (supplement) {
    p.index = m.belief_digest;
  } else {
    p.task_digest = m.task_digest;
    p.state_digest = m.belief_digest;
    p.belief = m.belief;
  }
  return p;
}

TeamWire::TeamWire(TeamTransport& transport, AgentId self) : transport_(transport), self_(self) {}

void TeamWire::subscribe(TeamHandlers h) {
  const AgentId self = self_;
  subscribeAccepted<dtpp_lcm::barrier_t>(transport_, h, [h](const dtpp_lcm::barrier_t& m) {
    if (!h.barrier) return;
    BarrierMessage b{
        m.step,        m.header.sender, fromWire(m.cell), m.action,
        m.observation, m.task_digest,   m.belief_digest,  {m.members.begin(), m.members.end()}};
    h.barrier(peerOf(m.header), b);
  });
  subscribeAccepted<
      dtpp_lcm::maxsum_batch_t>(transport_, h, [h, self](const dtpp_lcm::maxsum_batch_t& m) {
    if (h.max_sum)
      h.max_sum(peerOf(m.header), {m.step, m.header.sender, fromWire(m, m.header.sender, self)});
  });
  subscribeAccepted<dtpp_lcm::resolution_t>(transport_, h, [h](const dtpp_lcm::resolution_t& m) {
    if (h.resolution)
      h.resolution(peerOf(m.header), {m.step,
                                      m.host,
                                      m.input_digest,
                                      {m.members.begin(), m.members.end()},
                                      {m.actions.begin(), m.actions.end()}});
  });
  subscribeAccepted<dtpp_lcm::task_values_t>(transport_, h, [h](const dtpp_lcm::task_values_t& m) {
    if (!h.values) return;
    TaskValuesMessage v{m.step, m.header.sender, m.task, m.task_digest, m.state_digest, {}};
    v.entries.reserve(m.steps_to_go.size());
    for (std::size_t i = 0; i < m.steps_to_go.size(); ++i)
      v.entries.push_back({m.steps_to_go[i], m.states[i], {m.reach[i], m.value[i], m.actions[i]}});
    h.values(peerOf(m.header), v);
  });
  subscribeAccepted<dtpp_lcm::heartbeat_t>(transport_, h, [h](const dtpp_lcm::heartbeat_t& m) {
    if (h.heartbeat)
      h.heartbeat(peerOf(m.header), {m.step, static_cast<RobotPhase>(m.phase), fromWire(m.cell)});
  });
  transport_.subscribe<dtpp_lcm::join_request_t>([h](const dtpp_lcm::join_request_t& m) {
    if (!h.join) return;
    JoinRequestMessage j;
    if (m.cell_known == 1) j.cell = fromWire(m.cell);
    h.join(peerOf(m.header), j);
  });
  subscribeAccepted<dtpp_lcm::task_announce_t>(transport_, h,
                                               [h](const dtpp_lcm::task_announce_t& m) {
                                                 if (!h.announcement) return;
                                                 TaskAnnouncement a{m.step, {}};
                                                 for (const auto& wire : m.tasks)
                                                   a.tasks.push_back(fromLcmTask(wire));
                                                 h.announcement(peerOf(m.header), a);
                                               });
  transport_.subscribe<dtpp_lcm::state_transfer_t>([h, self](const dtpp_lcm::state_transfer_t& m) {
    if (m.receiver == self && h.transfer) h.transfer(peerOf(m.header), fromWire(m));
  });
  subscribeAccepted<dtpp_lcm::ack_t>(
      transport_, h, [h, self](const dtpp_lcm::ack_t& m) { dispatchAck(m, self, h); });
}

void TeamWire::publish(const BarrierMessage& m) {
  dtpp_lcm::barrier_t b{};
  b.step = m.step;
  b.cell = toWire(m.cell);
  b.action = m.action;
  b.observation = m.observation;
  b.task_digest = m.task_digest;
  b.belief_digest = m.state_digest;
  b.members.assign(m.members.begin(), m.members.end());
  transport_.publish(b);
}

void TeamWire::publish(Time step, const MaxSumRound& round, const FactorGraph& graph) {
  transport_.publish(toWire(step, round, graph));
}

std::function<void()> TeamWire::publisher(Time step, const MaxSumRound& round,
                                          const FactorGraph& graph) {
  return [this, b = toWire(step, round, graph)] { transport_.publish(b); };
}

MaxSumRound TeamWire::ownView(const MaxSumRound& round, const FactorGraph& graph, AgentId self) {
  return fromWire(toWire(0, round, graph), self, self);
}

void TeamWire::publish(const ResolutionMessage& m) {
  dtpp_lcm::resolution_t r{};
  r.step = m.step;
  r.host = m.host;
  r.input_digest = m.input_digest;
  r.members.assign(m.members.begin(), m.members.end());
  r.actions.assign(m.actions.begin(), m.actions.end());
  transport_.publish(r);
}

void TeamWire::publish(const TaskValuesMessage& m) {
  dtpp_lcm::task_values_t v{};
  v.step = m.step;
  v.task = m.task;
  v.task_digest = m.task_digest;
  v.state_digest = m.state_digest;
  for (const TaskValueEntry& e : m.entries) {
    v.steps_to_go.push_back(e.steps_to_go);
    v.states.push_back(e.state);
    v.reach.push_back(e.value.reach_probability);
    v.value.push_back(e.value.value_cost);
    v.actions.push_back(e.value.action);
  }
  transport_.publish(v);
}

void TeamWire::publish(const ReadyMessage& m) {
  dtpp_lcm::ack_t a = ack(dtpp_lcm::ack_t::KIND_READY, m.step);
  if (m.admitted) a.admitted = *m.admitted;
  transport_.publish(a);
}

void TeamWire::publish(const ResendRequest& m) {
  dtpp_lcm::ack_t a = ack(dtpp_lcm::ack_t::KIND_RESEND, m.step);
  a.addressee = m.target;
  a.resend_channel = static_cast<std::int8_t>(m.channel);
  a.resend_round = m.round;
  transport_.publish(a);
}

void TeamWire::publish(const HeartbeatMessage& m) {
  dtpp_lcm::heartbeat_t hb{};
  hb.step = m.step;
  hb.phase = static_cast<std::int8_t>(m.phase);
  hb.cell = toWire(m.cell);
  transport_.publish(hb);
}

void TeamWire::publish(const TaskAnnouncement& m) {
  dtpp_lcm::task_announce_t a{};
  a.step = m.step;
  for (const TaskSpec& k : m.tasks) a.tasks.push_back(toLcmTask(k));
  transport_.publish(a);
}

void TeamWire::publish(const TaskAck& m) {
  dtpp_lcm::ack_t a = ack(dtpp_lcm::ack_t::KIND_TASK_ACK, m.step);
  a.addressee = m.announcer;
  a.task = m.task;
  transport_.publish(a);
}

void TeamWire::publish(const TransferAck& m) {
  dtpp_lcm::ack_t a = ack(dtpp_lcm::ack_t::KIND_TRANSFER_ACK, m.step);
  a.addressee = m.transfer_sender;
  transport_.publish(a);
}

void TeamWire::publish(const JoinRequestMessage& m) {
  dtpp_lcm::join_request_t j{};
  j.last_step = -1;
  j.cell_known = m.cell ? 1 : 0;
  if (m.cell) j.cell = toWire(*m.cell);
  transport_.publish(j);
}

void TeamWire::publish(const StateTransferPart& part) {
  transport_.publish(toWire(part));
}

}  // namespace dtpp
