#pragma once
// External tasks (docs/runtime.md, step 1): tasks offered from outside (ROS task topic) reach the
// team through the relay, the lowest committed member. It announces them for the join step
// max(t0, t + D) (D: the admission delay) and holds its barrier of t until every member it waits
// for has acknowledged the tasks of t; every member adds the tasks announced for t, in id order,
// after the evidence of t. Every announcement it makes or accepts is passed to `on_announced`
// (with its join step), so that a robot can prefetch a task that joins later.

#include <functional>
#include <map>
#include <mutex>
#include <set>
#include <vector>

#include "dtpp/runtime/membership.hpp"
#include "dtpp/runtime/runtime_team_state.hpp"

namespace dtpp {

class TaskRelay {
 public:
  /// Called with every task this robot announces or accepts from an announcement, and the
  /// task's join step.
  using OnAnnounced = std::function<void(const TaskSpec&, Time join_step)>;

  /// `scenario` for checkTask; the store and membership must outlive the relay. `delay`: the
  /// admission delay D in steps (>= 0).
  TaskRelay(const Scenario& scenario, AgentId self, MessageStore& store,
            const Membership& membership, Time delay = 0, OnAnnounced on_announced = {});

  /// Any thread: a checked task from outside.
  void offer(const TaskSpec& task);
  /// A member's announcement: checked tasks are kept and acknowledged.
  void onAnnouncement(const Peer& from, const TaskAnnouncement& m);
  void onAck(const Peer& from, const TaskAck& m);

  /// Relay only: waits (before step 0) for a first offered task for up to `start_wait`, then
  /// `settle` more, so that tasks starting at 0 join at 0.
  void awaitFirstOffer(RuntimeClock::Duration start_wait, RuntimeClock::Duration settle);
  /// Takes the offered tasks; the relay announces the new ones. Returns whether it is the relay.
  bool announceOffered(Time t);
  /// Relay: polls until every member of `proposal` not gone has acknowledged the tasks of t.
  void awaitAcks(Time t, const std::set<AgentId>& proposal);

  /// Adds the tasks announced for t by a member of v to `state`; returns their ids.
  std::set<TaskId> joinAnnounced(Time t, const std::set<AgentId>& v, RuntimeTeamState& state) const;
  /// Step t committed with the tasks `added`.
  void commit(const std::set<TaskId>& added);
  /// After a state transfer: the tasks of `state` are in the task set.
  void resetJoined(const RuntimeTeamState& state);
  /// Re-publishes our announcements some member of `want` has not acknowledged.
  void republishPending(const std::set<AgentId>& want);
  void forget(Time before);

 private:
  struct Announcement {
    TaskAnnouncement msg;
    std::map<TaskId, std::set<AgentId>> acks;
  };
  void drainInbox();
  bool pendingAnnouncement(TaskId id, Time t) const;
  void announce(Time step, const std::vector<TaskSpec>& tasks);

  const Scenario& scenario_;
  AgentId self_;
  MessageStore& store_;
  const Membership& membership_;
  Time delay_;
  OnAnnounced on_announced_;
  std::mutex inbox_mutex_;
  std::vector<TaskSpec> inbox_;
  std::map<TaskId, TaskSpec> offered_;  // not yet in the task set
  std::set<TaskId> joined_;             // in the task set (or paid)
  std::map<std::pair<Time, AgentId>, std::map<TaskId, TaskSpec>> announced_;  // (step, by)
  std::map<Time, std::vector<Announcement>> mine_;                            // by join step
};

}  // namespace dtpp
