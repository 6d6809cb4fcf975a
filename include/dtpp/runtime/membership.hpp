#pragma once
// Team membership (docs/runtime.md, steps 2 and 5): who is a member, who is gone, and the step
// barrier that agrees on the member set V_t. A member silent for member_timeout (startup_timeout
// before it was ever heard) is dropped from one's proposal; one adopts every smaller proposal of
// a member; V_t is reached when every member of it proposed it. A member that restarted keeps
// its old incarnation's place until it times out; its new incarnation must join.

#include <map>
#include <optional>
#include <set>
#include <variant>
#include <vector>

#include "dtpp/runtime/message_store.hpp"

namespace dtpp {

class Membership {
 public:
  /// `view` starts as every agent (the team before step 0).
  Membership(AgentId self, const std::vector<AgentId>& agents, MessageStore& store,
             RuntimeClock::Duration member_timeout, RuntimeClock::Duration startup_timeout);

  /// Liveness and incarnation filter of a protocol message (false: drop it). While `joining`
  /// every incarnation is accepted.
  bool accept(const Peer& peer, bool joining);
  void noteStep(Time step);
  /// The highest step heard in barriers and heartbeats (-1 before any).
  Time maxHeardStep() const { return max_heard_step_; }
  /// Silent for too long (never for self).
  bool gone(AgentId m) const;
  /// Counts `m` as heard now (a robot admitted or joined).
  void heardNow(AgentId m);

  /// The member set of the last committed step (every agent before step 0).
  const std::set<AgentId>& view() const { return view_; }
  void commit(const std::set<AgentId>& v) { view_ = v; }
  /// The lowest committed member: relay, admitter and sender of state transfers.
  AgentId lowest() const { return *view_.begin(); }
  /// Step start: the members not gone, the robot admitted for this step, and self.
  std::set<AgentId> initialProposal(const std::optional<AgentId>& admitted);

  /// The barrier of step t (our evidence in `mine`, members filled here): returns V_t, or the
  /// exclusion when a member's proposal lacks us or a member has moved on without us.
  std::variant<std::set<AgentId>, StepInterrupt> barrier(Time t, std::set<AgentId> proposal,
                                                         BarrierMessage mine);
  /// Finds a restart after the barrier: a member of v with a smaller proposal (or, with
  /// `silence`, a member gone) restarts the step; a proposal without us excludes us.
  std::optional<StepInterrupt> checkRestart(Time t, const std::set<AgentId>& v, bool silence) const;
  /// A member already at the barrier of t + 1 has committed t without us.
  std::optional<StepInterrupt> checkMovedOn(Time t, const std::set<AgentId>& v) const;
  /// Messages of step t from m count only while m's proposal for t is v.
  bool inView(Time t, AgentId m, const std::set<AgentId>& v) const;

 private:
  StepInterrupt dropped(AgentId by, Time t) const;

  AgentId self_;
  MessageStore& store_;
  double member_timeout_, startup_timeout_;  // seconds of waiting
  std::set<AgentId> view_;
  std::map<AgentId, double> last_heard_;
  std::map<AgentId, std::int64_t> incarnation_;
  Time max_heard_step_ = -1;
};

}  // namespace dtpp
