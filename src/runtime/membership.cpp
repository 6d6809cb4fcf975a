#include "dtpp/runtime/membership.hpp"

#include <algorithm>
#include <string>

namespace dtpp {

namespace {

template <typename Container>
bool contains(const Container& c, AgentId id) {
  return std::find(c.begin(), c.end(), id) != c.end();
}

bool sameSet(const std::vector<AgentId>& list, const std::set<AgentId>& set) {
  return list.size() == set.size() && std::equal(list.begin(), list.end(), set.begin());
}

}  // namespace

Membership::Membership(AgentId self, const std::vector<AgentId>& agents, MessageStore& store,
                       RuntimeClock::Duration member_timeout,
                       RuntimeClock::Duration startup_timeout)
    : self_(self),
      store_(store),
      member_timeout_(seconds(member_timeout)),
      startup_timeout_(seconds(startup_timeout)),
      view_(agents.begin(), agents.end()) {}

bool Membership::accept(const Peer& peer, bool joining) {
  auto inc = incarnation_.find(peer.id);
  if (inc == incarnation_.end()) {
    incarnation_[peer.id] = peer.incarnation;
  } else if (inc->second != peer.incarnation) {
    if (view_.count(peer.id) && !joining) return false;
    inc->second = peer.incarnation;
  }
  last_heard_[peer.id] = store_.waited();
  return true;
}

void Membership::noteStep(Time step) {
  max_heard_step_ = std::max(max_heard_step_, step);
}

bool Membership::gone(AgentId m) const {
  if (m == self_) return false;
  auto it = last_heard_.find(m);
  if (it == last_heard_.end()) return store_.waited() > startup_timeout_;
  return store_.waited() - it->second > member_timeout_;
}

void Membership::heardNow(AgentId m) {
  last_heard_[m] = store_.waited();
}

std::set<AgentId> Membership::initialProposal(const std::optional<AgentId>& admitted) {
  std::set<AgentId> proposal;
  for (AgentId m : view_)
    if (!gone(m)) proposal.insert(m);
  if (admitted) {
    proposal.insert(*admitted);
    heardNow(*admitted);
  }
  proposal.insert(self_);
  return proposal;
}

StepInterrupt Membership::dropped(AgentId by, Time t) const {
  return {StepInterrupt::Kind::kExcluded,
          {},
          "robot " + std::to_string(by) + " dropped robot " + std::to_string(self_) + " at step " +
              std::to_string(t)};
}

std::variant<std::set<AgentId>, StepInterrupt> Membership::barrier(Time t,
                                                                   std::set<AgentId> proposal,
                                                                   BarrierMessage mine) {
  auto publishProposal = [&] {
    mine.members.assign(proposal.begin(), proposal.end());
    store_.put(mine);
    store_.send(TeamChannel::kBarrier, t, kBarrierRound,
                [this, mine] { store_.wire().publish(mine); });
  };
  publishProposal();
  auto next_request = store_.clock().now() + store_.resendPeriod();
  while (true) {
    bool changed = false;
    for (AgentId m : std::set<AgentId>(proposal)) {
      if (m == self_ || !proposal.count(m)) continue;
      if (gone(m)) {
        proposal.erase(m);
        changed = true;
        continue;
      }
      const BarrierMessage* theirs = store_.barrier(t, m);
      if (!theirs) continue;
      if (!contains(theirs->members, self_)) return dropped(m, t);
      for (auto n = proposal.begin(); n != proposal.end();)
        if (contains(theirs->members, *n)) {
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
    if (auto moved_on = checkMovedOn(t, proposal)) return *moved_on;
    std::vector<AgentId> absent;
    for (AgentId m : proposal)
      if (m != self_ && !inView(t, m, proposal)) absent.push_back(m);
    if (absent.empty()) return proposal;
    if (store_.clock().now() >= next_request) {
      for (AgentId a : absent) store_.request(TeamChannel::kBarrier, a, t, kBarrierRound);
      next_request = store_.clock().now() + store_.resendPeriod();
    }
    store_.pollOnce(2);
  }
}

std::optional<StepInterrupt> Membership::checkRestart(Time t, const std::set<AgentId>& v,
                                                      bool silence) const {
  std::set<AgentId> next = v;
  for (AgentId m : v) {
    if (m == self_) continue;
    if (silence && gone(m)) next.erase(m);
    const BarrierMessage* theirs = store_.barrier(t, m);
    if (!theirs || sameSet(theirs->members, v)) continue;
    if (!contains(theirs->members, self_)) return dropped(m, t);
    for (auto n = next.begin(); n != next.end();)
      n = contains(theirs->members, *n) ? std::next(n) : next.erase(n);
  }
  if (next != v) return StepInterrupt{StepInterrupt::Kind::kRestart, next, ""};
  return std::nullopt;
}

std::optional<StepInterrupt> Membership::checkMovedOn(Time t, const std::set<AgentId>& v) const {
  for (AgentId m : v)
    if (m != self_ && store_.barrier(t + 1, m))
      return StepInterrupt{StepInterrupt::Kind::kExcluded,
                           {},
                           "robot " + std::to_string(m) + " committed step " + std::to_string(t) +
                               " without robot " + std::to_string(self_)};
  return std::nullopt;
}

bool Membership::inView(Time t, AgentId m, const std::set<AgentId>& v) const {
  const BarrierMessage* theirs = store_.barrier(t, m);
  return theirs && sameSet(theirs->members, v);
}

}  // namespace dtpp
