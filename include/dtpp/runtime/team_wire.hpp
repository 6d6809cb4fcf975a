#pragma once
// The edge between the runtime's domain messages (team_messages.hpp) and the generated LCM
// structs: with task_wire.hpp, the only file of the runtime that reads or fills dtpp_lcm fields.
// ack_t carries four kinds of small messages (ready, re-send request, task ack, transfer ack),
// each in its own fields; here each becomes its own struct. A state transfer part travels in
// state_transfer_t, whose fields a supplement overloads (task_digest 0, belief_digest = its index,
// belief {1}, commitment NO_TASK for a departure cell); here that becomes StateTransferPart.

#include <functional>

#include <dtpp_lcm/state_transfer_t.hpp>

#include "dtpp/comm/team_transport.hpp"
#include "dtpp/core/allocation/factor_graph.hpp"
#include "dtpp/runtime/team_messages.hpp"

namespace dtpp {

/// Receivers of every protocol message. `accept` runs first for the messages that count as a
/// sign of life of a member (all but JOIN and state transfers); false drops the message.
struct TeamHandlers {
  std::function<bool(const Peer&)> accept;
  std::function<void(const Peer&, const BarrierMessage&)> barrier;
  std::function<void(const Peer&, const MaxSumBatch&)> max_sum;
  std::function<void(const Peer&, const ResolutionMessage&)> resolution;
  std::function<void(const Peer&, const ReadyMessage&)> ready;
  std::function<void(const Peer&, const TaskValuesMessage&)> values;
  std::function<void(const Peer&, const ResendRequest&)> resend;
  std::function<void(const Peer&, const HeartbeatMessage&)> heartbeat;
  std::function<void(const Peer&, const TaskAnnouncement&)> announcement;
  std::function<void(const Peer&, const TaskAck&)> task_ack;
  std::function<void(const Peer&, const TransferAck&)> transfer_ack;
  std::function<void(const Peer&, const JoinRequestMessage&)> join;
  /// Only parts addressed to this robot.
  std::function<void(const Peer&, const StateTransferPart&)> transfer;
};

/// A state transfer part as it travels (counts left to the transport) and back; fromWire fills
/// the sender from the header and sorts task candidates (fromLcmTask).
dtpp_lcm::state_transfer_t toWire(const StateTransferPart& part);
StateTransferPart fromWire(const dtpp_lcm::state_transfer_t& part);

class TeamWire {
 public:
  /// `self` filters the max-sum entries and state transfers addressed to this robot.
  TeamWire(TeamTransport& transport, AgentId self);

  /// Subscribes every channel once; handlers may be empty (message ignored).
  void subscribe(TeamHandlers handlers);

  void publish(const BarrierMessage& m);
  /// The entries' receivers come from the graph (q: the factor's host; r: the agent).
  void publish(Time step, const MaxSumRound& round, const FactorGraph& graph);
  /// The same as a re-usable closure that no longer needs the graph.
  std::function<void()> publisher(Time step, const MaxSumRound& round, const FactorGraph& graph);
  void publish(const ResolutionMessage& m);
  void publish(const ReadyMessage& m);
  void publish(const TaskValuesMessage& m);
  void publish(const ResendRequest& m);
  void publish(const HeartbeatMessage& m);
  void publish(const TaskAnnouncement& m);
  void publish(const TaskAck& m);
  void publish(const TransferAck& m);
  void publish(const JoinRequestMessage& m);
  void publish(const StateTransferPart& part);

  /// What a receiver of `self`'s own batch reads of it (the entries addressed to `self`).
  static MaxSumRound ownView(const MaxSumRound& round, const FactorGraph& graph, AgentId self);

 private:
  TeamTransport& transport_;
  AgentId self_;
};

}  // namespace dtpp
