#include "dtpp/runtime/message_store.hpp"

namespace dtpp {

namespace {

template <typename Store, typename Drop>
void eraseIf(Store& store, Drop drop) {
  for (auto it = store.begin(); it != store.end();)
    it = drop(it->first) ? store.erase(it) : std::next(it);
}

}  // namespace

MessageStore::MessageStore(TeamTransport& transport, TeamWire& wire, RuntimeClock& clock,
                           AgentId self, RuntimeClock::Duration resend_period,
                           RuntimeClock::Duration heartbeat_period)
    : transport_(transport),
      wire_(wire),
      clock_(clock),
      self_(self),
      resend_period_(resend_period),
      heartbeat_period_(heartbeat_period),
      next_resend_(clock.now()),
      next_heartbeat_(clock.now()) {}

void MessageStore::put(const BarrierMessage& m) {
  const std::pair<Time, AgentId> key{m.step, m.sender};
  auto it = barriers_.find(key);
  // A new proposal: the sender restarted the step; what it sent before is void.
  if (it != barriers_.end() && it->second.members != m.members) purge(m.step, m.sender);
  barriers_[key] = m;
}

void MessageStore::put(const MaxSumBatch& m) {
  batches_[{m.step, maxSumRound(m.round.iteration, m.round.phase), m.sender}] = m.round;
}

void MessageStore::put(const ResolutionMessage& m) {
  resolutions_[{m.step, m.host}] = m;
}

void MessageStore::put(const ReadyMessage& m) {
  readys_[{m.step, m.sender}] = m;
}

void MessageStore::put(const TaskValuesMessage& m) {
  values_[{m.step, m.task, m.host}] = m;
}

const TaskValuesMessage* MessageStore::values(Time t, TaskId task, AgentId host) const {
  auto it = values_.find({t, task, host});
  return it == values_.end() ? nullptr : &it->second;
}

const BarrierMessage* MessageStore::barrier(Time t, AgentId sender) const {
  auto it = barriers_.find({t, sender});
  return it == barriers_.end() ? nullptr : &it->second;
}

const MaxSumRound* MessageStore::batch(Time t, int round, AgentId sender) const {
  auto it = batches_.find({t, round, sender});
  return it == batches_.end() ? nullptr : &it->second;
}

const ResolutionMessage* MessageStore::resolution(Time t, AgentId host) const {
  auto it = resolutions_.find({t, host});
  return it == resolutions_.end() ? nullptr : &it->second;
}

const ReadyMessage* MessageStore::ready(Time t, AgentId sender) const {
  auto it = readys_.find({t, sender});
  return it == readys_.end() ? nullptr : &it->second;
}

void MessageStore::send(TeamChannel channel, Time t, int round, std::function<void()> publish,
                        bool as_latest) {
  publish();
  const std::tuple<int, Time, int> key{static_cast<int>(channel), t, round};
  history_[key] = publish;
  answered_.erase(key);
  if (as_latest) latest_ = std::move(publish);
}

void MessageStore::resend(const ResendRequest& r) {
  if (r.target != self_) return;
  const std::tuple<int, Time, int> key{static_cast<int>(r.channel), r.step, r.round};
  auto it = history_.find(key);
  if (it == history_.end()) return;
  const auto now = clock_.now();
  auto last = answered_.find(key);
  if (last != answered_.end() && now - last->second < resend_period_) return;
  answered_[key] = now;
  it->second();
}

void MessageStore::request(TeamChannel channel, AgentId target, Time t, int round) {
  wire_.publish(ResendRequest{channel, target, t, round});
}

void MessageStore::purge(Time t, AgentId sender) {
  eraseIf(batches_, [&](const auto& k) { return std::get<0>(k) == t && std::get<2>(k) == sender; });
  readys_.erase({t, sender});
  eraseIf(values_, [&](const auto& k) { return std::get<0>(k) == t && std::get<2>(k) == sender; });
}

void MessageStore::forget(Time before) {
  eraseIf(history_, [&](const auto& k) { return std::get<1>(k) < before; });
  eraseIf(answered_, [&](const auto& k) { return std::get<1>(k) < before; });
  auto old = [before](const auto& k) { return std::get<0>(k) < before; };
  eraseIf(barriers_, old);
  eraseIf(batches_, old);
  eraseIf(resolutions_, old);
  eraseIf(readys_, old);
  eraseIf(values_, old);
}

void MessageStore::dropOwnAttempt(Time t) {
  eraseIf(batches_, [&](const auto& k) { return std::get<0>(k) == t && std::get<2>(k) == self_; });
  readys_.erase({t, self_});
  eraseIf(values_, [&](const auto& k) { return std::get<0>(k) == t && std::get<2>(k) == self_; });
  eraseIf(history_, [&](const auto& k) {
    return std::get<1>(k) == t && std::get<0>(k) != static_cast<int>(TeamChannel::kBarrier);
  });
}

void MessageStore::clear() {
  barriers_.clear();
  batches_.clear();
  resolutions_.clear();
  readys_.clear();
  values_.clear();
  history_.clear();
  answered_.clear();
  latest_ = nullptr;
}

void MessageStore::setDuties(std::function<void()> on_resend, std::function<void()> on_heartbeat) {
  on_resend_ = std::move(on_resend);
  on_heartbeat_ = std::move(on_heartbeat);
}

void MessageStore::pollOnce(int ms) {
  if (before_poll_) before_poll_();
  const auto start = clock_.now();
  transport_.poll(std::chrono::milliseconds(ms));
  const auto now = clock_.now();
  waited_ += seconds(now - start);
  if (now >= next_resend_) {
    if (latest_) latest_();
    if (on_resend_) on_resend_();
    next_resend_ = now + resend_period_;
  }
  if (heartbeat_period_.count() > 0 && now >= next_heartbeat_) {
    if (on_heartbeat_) on_heartbeat_();
    next_heartbeat_ = now + heartbeat_period_;
  }
}

}  // namespace dtpp
