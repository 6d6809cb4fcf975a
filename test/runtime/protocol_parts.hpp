#pragma once
// Two or three robots' protocol parts (wire, store, membership) over one MemoryBus, driven by a
// ManualRuntimeClock: for the tests of the parts without a whole PlannerRuntime.

#include <memory>
#include <vector>

#include "dtpp/comm/memory_transport.hpp"
#include "dtpp/runtime/membership.hpp"

namespace dtpp::test {

struct RobotParts {
  RobotParts(std::shared_ptr<MemoryBus> bus, AgentId id, const std::vector<AgentId>& agents,
             std::shared_ptr<ManualRuntimeClock> c)
      : clock(std::move(c)),
        transport(bus, config(id, agents)),
        wire(transport, id),
        store(transport, wire, *clock, id, std::chrono::milliseconds(10),
              std::chrono::milliseconds(0)),
        membership(id, agents, store, std::chrono::seconds(10), std::chrono::seconds(30)) {}

  static TransportConfig config(AgentId id, const std::vector<AgentId>& agents) {
    TransportConfig cfg;
    cfg.team = 3;
    cfg.self_id = id;
    cfg.fingerprint = 77;
    cfg.limits.agents = agents;
    return cfg;
  }
  /// Store and membership fed by the wire, as PlannerRuntime wires them.
  void subscribeStore() {
    TeamHandlers h;
    h.accept = [this](const Peer& p) { return membership.accept(p, false); };
    h.barrier = [this](const Peer&, const BarrierMessage& m) {
      membership.noteStep(m.step);
      store.put(m);
    };
    h.ready = [this](const Peer&, const ReadyMessage& m) { store.put(m); };
    h.resend = [this](const Peer&, const ResendRequest& m) { store.resend(m); };
    wire.subscribe(h);
  }

  std::shared_ptr<ManualRuntimeClock> clock;
  MemoryTransport transport;
  TeamWire wire;
  MessageStore store;
  Membership membership;
};

inline BarrierMessage barrierOf(AgentId sender, Time t, std::vector<AgentId> members) {
  BarrierMessage b;
  b.step = t;
  b.sender = sender;
  b.cell = {sender, 0};
  b.members = std::move(members);
  return b;
}

}  // namespace dtpp::test
