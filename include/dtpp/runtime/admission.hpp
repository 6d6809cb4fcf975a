#pragma once
// Join and admission (docs/runtime.md, "Rejoin"): a robot that (re)starts while the team runs
// sends JOIN until admitted; the lowest member admits one joiner in its ready message for the
// next step (Admission::choose) and then sends it the state of the committed step
// (StateTransfer) until the joiner acknowledges it (Joiner).

#include <functional>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include "dtpp/runtime/membership.hpp"
#include "dtpp/runtime/state_transfer.hpp"

namespace dtpp {

/// Member side: JOIN requests heard, the choice of the joiner, the outgoing state transfer.
class Admission {
 public:
  Admission(AgentId self, const std::vector<AgentId>& agents, MessageStore& store,
            RuntimeClock::Duration member_timeout);

  void onJoinRequest(const Peer& from, const JoinRequestMessage& m);
  void onTransferAck(const Peer& from, const TransferAck& m);

  /// The lowest member of v admits a robot that is no member, asked recently, and stands free
  /// in one of the cells the team thinks it may occupy.
  std::optional<AgentId> choose(const std::set<AgentId>& v, const RuntimeTeamState& state) const;
  /// The robot the lowest member's ready admits (nullopt: none, or not a valid joiner).
  std::optional<AgentId> admitted(const ReadyMessage* lowest_ready,
                                  const std::set<AgentId>& v) const;
  /// Step t committed: the lowest member starts the transfer of the admitted robot.
  void commit(Time t, const std::optional<AgentId>& admitted, const std::set<AgentId>& v,
              const RuntimeTeamState& state, const Assignment& assignment);
  /// Re-publishes an unacknowledged transfer.
  void republish();
  void reset() { outgoing_.reset(); }

 private:
  struct Request {
    bool cell_known = false;
    Cell cell;
    double heard = 0.0;
  };
  struct Outgoing {
    AgentId receiver = 0;
    Time step = 0;
    std::vector<StateTransferPart> parts;
    bool acked = false;
  };
  AgentId self_;
  std::vector<AgentId> agents_;
  MessageStore& store_;
  double member_timeout_;
  std::map<AgentId, Request> requests_;
  std::optional<Outgoing> outgoing_;
};

/// Joiner side: JOIN until a complete state transfer has arrived.
class Joiner {
 public:
  struct Options {
    RuntimeClock::Duration join_period;
    RuntimeClock::Duration join_timeout;  ///< 0: forever
    std::function<std::optional<Cell>()> current_cell;
  };
  Joiner(AgentId self, MessageStore& store, const Membership& membership, Options options);

  bool joining() const { return joining_; }
  /// Called with every transfer part addressed to us.
  void onTransfer(const StateTransferPart& part);
  /// Sets joining and forgets any transfer in progress.
  void begin();
  /// Polls, sending JOIN every join period, until a transfer restores `state` and `assignment`
  /// (returns the step we join at) or the team is heard beyond `total_steps` (returns
  /// total_steps + 1). Throws TeamTimeout after join_timeout.
  Time join(Time total_steps, RuntimeTeamState& state, Assignment& assignment);

 private:
  AgentId self_;
  MessageStore& store_;
  const Membership& membership_;
  Options options_;
  bool joining_ = false;
  StateTransferAssembler assembler_;
  bool changed_ = false;
  Time joined_step_ = -1;
  AgentId transfer_sender_ = -1;
};

}  // namespace dtpp
