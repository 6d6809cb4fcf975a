#pragma once
// The runtime's message store: what it has received (latest per key), what it has sent (to
// re-publish on request), and the waiting loop around TeamTransport::poll with its periodic
// duties. Lost messages are recovered here: a robot waiting for a message re-requests it every
// resend period and re-publishes its own latest message meanwhile; duplicates replace.
//
// Liveness is measured in the store's own waiting time (waited()): time a robot spends computing
// does not make the others silent.

#include <functional>
#include <map>
#include <optional>
#include <tuple>
#include <vector>

#include "dtpp/runtime/runtime_clock.hpp"
#include "dtpp/runtime/team_wire.hpp"

namespace dtpp {

class MessageStore {
 public:
  MessageStore(TeamTransport& transport, TeamWire& wire, RuntimeClock& clock, AgentId self,
               RuntimeClock::Duration resend_period, RuntimeClock::Duration heartbeat_period);

  // ---- received, latest per key
  /// A barrier with a new proposal voids what the sender sent before for that step.
  void put(const BarrierMessage& m);
  void put(const MaxSumBatch& m);
  void put(const ResolutionMessage& m);
  void put(const ReadyMessage& m);
  void put(const TaskValuesMessage& m);
  const BarrierMessage* barrier(Time t, AgentId sender) const;
  const MaxSumRound* batch(Time t, int round, AgentId sender) const;
  const ResolutionMessage* resolution(Time t, AgentId host) const;
  const ReadyMessage* ready(Time t, AgentId sender) const;
  const TaskValuesMessage* values(Time t, TaskId task, AgentId host) const;

  // ---- sent
  /// Publishes now, remembers `publish` for re-sends of (channel, t, round) and, with
  /// `as_latest`, as the latest (re-published every resend period while we wait; large messages
  /// such as value tables go out on request only).
  void send(TeamChannel channel, Time t, int round, std::function<void()> publish,
            bool as_latest = true);
  /// A peer asked for one of our messages: re-publish it if we still have it, at most once per
  /// resend period (requests that queued up while we computed get one answer).
  void resend(const ResendRequest& r);
  void request(TeamChannel channel, AgentId target, Time t, int round);

  // ---- cleaning
  /// Drops every message of steps before `before`.
  void forget(Time before);
  /// A restart of step t: our batches, ready and re-sendable messages of t except the barrier.
  void dropOwnAttempt(Time t);
  /// Everything (joining starts from nothing).
  void clear();

  // ---- waiting
  /// Extra duties: `on_resend` every resend period, `on_heartbeat` every heartbeat period.
  void setDuties(std::function<void()> on_resend, std::function<void()> on_heartbeat);
  /// Called before every poll; it may throw to leave the wait (RuntimeStopped on Ctrl-C).
  void setBeforePoll(std::function<void()> before_poll) { before_poll_ = std::move(before_poll); }
  /// One poll of at most `ms` with the periodic duties.
  void pollOnce(int ms);
  /// Seconds this robot has spent waiting in pollOnce.
  double waited() const { return waited_; }
  RuntimeClock& clock() { return clock_; }
  TeamWire& wire() { return wire_; }
  RuntimeClock::Duration resendPeriod() const { return resend_period_; }

  /// Polls until `missing()` is empty (returns nullopt), requesting what is missing every resend
  /// period; `check()` runs before every poll and ends the wait with its interrupt.
  template <typename Missing, typename Check>
  std::optional<StepInterrupt> await(TeamChannel channel, Time t, int round, Missing missing,
                                     Check check) {
    auto next_request = clock_.now() + resend_period_;
    while (true) {
      if (std::optional<StepInterrupt> stop = check()) return stop;
      const std::vector<AgentId> absent = missing();
      if (absent.empty()) return std::nullopt;
      if (clock_.now() >= next_request) {
        for (AgentId a : absent) request(channel, a, t, round);
        next_request = clock_.now() + resend_period_;
      }
      pollOnce(2);
    }
  }

 private:
  void purge(Time t, AgentId sender);

  TeamTransport& transport_;
  TeamWire& wire_;
  RuntimeClock& clock_;
  AgentId self_;
  RuntimeClock::Duration resend_period_, heartbeat_period_;
  std::map<std::pair<Time, AgentId>, BarrierMessage> barriers_;
  std::map<std::tuple<Time, int, AgentId>, MaxSumRound> batches_;
  std::map<std::pair<Time, AgentId>, ResolutionMessage> resolutions_;
  std::map<std::pair<Time, AgentId>, ReadyMessage> readys_;
  std::map<std::tuple<Time, TaskId, AgentId>, TaskValuesMessage> values_;
  std::map<std::tuple<int, Time, int>, std::function<void()>> history_;
  std::map<std::tuple<int, Time, int>, RuntimeClock::TimePoint> answered_;
  std::function<void()> latest_;
  std::function<void()> on_resend_, on_heartbeat_, before_poll_;
  RuntimeClock::TimePoint next_resend_, next_heartbeat_;
  double waited_ = 0.0;
};

}  // namespace dtpp
