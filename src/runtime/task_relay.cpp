#include "dtpp/runtime/task_relay.hpp"

#include <utility>

#include "dtpp/runtime/task_wire.hpp"

namespace dtpp {

TaskRelay::TaskRelay(const Scenario& scenario, AgentId self, MessageStore& store,
                     const Membership& membership, Time delay, OnAnnounced on_announced)
    : scenario_(scenario),
      self_(self),
      store_(store),
      membership_(membership),
      delay_(delay),
      on_announced_(std::move(on_announced)) {}

void TaskRelay::offer(const TaskSpec& task) {
  std::lock_guard<std::mutex> lock(inbox_mutex_);
  inbox_.push_back(task);
}

void TaskRelay::onAnnouncement(const Peer& from, const TaskAnnouncement& m) {
  auto& tasks = announced_[{m.step, from.id}];
  for (const TaskSpec& task : m.tasks) {
    if (checkTask(task, scenario_) || m.step >= task.tf) continue;
    tasks[task.id] = task;
    store_.wire().publish(TaskAck{m.step, from.id, task.id});
    if (on_announced_) on_announced_(task, m.step);
  }
}

void TaskRelay::onAck(const Peer& from, const TaskAck& m) {
  auto it = mine_.find(m.step);
  if (it == mine_.end()) return;
  for (Announcement& a : it->second) {
    auto k = a.acks.find(m.task);
    if (k != a.acks.end()) k->second.insert(from.id);
  }
}

void TaskRelay::drainInbox() {
  std::vector<TaskSpec> got;
  {
    std::lock_guard<std::mutex> lock(inbox_mutex_);
    got.swap(inbox_);
  }
  for (const TaskSpec& k : got)
    if (!joined_.count(k.id)) offered_.emplace(k.id, k);
}

bool TaskRelay::pendingAnnouncement(TaskId id, Time t) const {
  for (const auto& [key, tasks] : announced_)
    if (key.first >= t && (key.second == self_ || membership_.view().count(key.second)) &&
        tasks.count(id))
      return true;
  return false;
}

void TaskRelay::announce(Time step, const std::vector<TaskSpec>& tasks) {
  Announcement a;
  a.msg.step = step;
  for (const TaskSpec& k : tasks) {
    a.msg.tasks.push_back(k);
    a.acks[k.id];
    announced_[{step, self_}][k.id] = k;
    if (on_announced_) on_announced_(k, step);
  }
  store_.wire().publish(a.msg);
  mine_[step].push_back(std::move(a));
}

void TaskRelay::awaitFirstOffer(RuntimeClock::Duration start_wait, RuntimeClock::Duration settle) {
  RuntimeClock& clock = store_.clock();
  const auto until = clock.now() + start_wait;
  bool any = false;
  while (clock.now() < until && !any) {
    store_.pollOnce(5);
    std::lock_guard<std::mutex> lock(inbox_mutex_);
    any = !inbox_.empty();
  }
  const auto settled = clock.now() + settle;
  while (any && clock.now() < settled) store_.pollOnce(5);
}

bool TaskRelay::announceOffered(Time t) {
  drainInbox();
  if (membership_.lowest() != self_) return false;
  std::map<Time, std::vector<TaskSpec>> by_step;
  for (const auto& [id, k] : offered_) {
    const Time s = std::max(k.t0, t + delay_);
    if (joined_.count(id) || s >= k.tf || pendingAnnouncement(id, t)) continue;
    by_step[s].push_back(k);
  }
  for (const auto& [s, list] : by_step) announce(s, list);
  return true;
}

void TaskRelay::awaitAcks(Time t, const std::set<AgentId>& proposal) {
  auto unacked = [&] {
    auto it = mine_.find(t);
    if (it == mine_.end()) return false;
    for (AgentId m : proposal) {
      if (m == self_ || membership_.gone(m)) continue;
      for (const Announcement& a : it->second)
        for (const auto& [id, ackers] : a.acks)
          if (!ackers.count(m)) return true;
    }
    return false;
  };
  while (unacked()) store_.pollOnce(2);
}

std::set<TaskId> TaskRelay::joinAnnounced(Time t, const std::set<AgentId>& v,
                                          RuntimeTeamState& state) const {
  std::map<TaskId, TaskSpec> add;
  for (const auto& [key, tasks] : announced_)
    if (key.first == t && v.count(key.second))
      for (const auto& [id, task] : tasks)
        if (!joined_.count(id)) add.emplace(id, task);
  std::set<TaskId> out;
  for (const auto& [id, task] : add) {
    state.addTask(task);
    out.insert(id);
  }
  return out;
}

void TaskRelay::commit(const std::set<TaskId>& added) {
  for (TaskId id : added) {
    joined_.insert(id);
    offered_.erase(id);
  }
}

void TaskRelay::resetJoined(const RuntimeTeamState& state) {
  joined_.clear();
  for (const auto& [id, active] : state.book().tasks()) joined_.insert(id);
}

void TaskRelay::republishPending(const std::set<AgentId>& want) {
  for (auto& [step, list] : mine_)
    for (Announcement& a : list) {
      bool complete = true;
      for (const auto& [id, ackers] : a.acks)
        for (AgentId m : want)
          complete = complete && (m == self_ || ackers.count(m) || membership_.gone(m));
      if (!complete) store_.wire().publish(a.msg);
    }
}

void TaskRelay::forget(Time before) {
  for (auto it = announced_.begin(); it != announced_.end();)
    it = it->first.first < before ? announced_.erase(it) : std::next(it);
  for (auto it = mine_.begin(); it != mine_.end();)
    it = it->first < before ? mine_.erase(it) : std::next(it);
}

}  // namespace dtpp
