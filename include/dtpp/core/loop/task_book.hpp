#pragma once
// The team's task set K over time (paper: Update_task): tasks appear at t0 (listed in the scenario
// or generated), record which candidates entered their goal set in [t0, tf], pay out at tf and
// disappear.

#include <map>
#include <optional>
#include <set>
#include <vector>

#include "dtpp/core/loop/policy_library.hpp"
#include "dtpp/core/loop/task_generator.hpp"
#include "dtpp/core/scenario.hpp"

namespace dtpp {

/// A task of the set with its policy and the candidates that have arrived.
struct ActiveTask {
  TaskSpec task;
  /// Null in a book with deferred policies until the step's policy is installed (setPolicy).
  TaskPolicyPtr policy;
  std::set<AgentId> arrived;
};

/// A task whose deadline came: the reward paid for its arrivals.
struct CollectedReward {
  TaskId task = 0;
  int arrivals = 0;
  double reward = 0.0;
};

/// The first id of generated tasks: above every scripted id of the scenario.
TaskId firstGeneratedId(const Scenario& scenario);

class TaskBook {
 public:
  TaskBook(const Scenario& scenario, PolicyLibrary& library);

  /// Adds the tasks that start at t (scenario list, then the generator) and records arrivals of
  /// robots already in their goal sets. Call once per t, before planning.
  void update(Time t, const std::map<AgentId, Cell>& cells);
  /// The same with a generator held by the caller (nullptr: scenario tasks only) instead of the
  /// book's own (RuntimeTeamState keeps it so that it can replay it after a state transfer).
  void update(Time t, const std::map<AgentId, Cell>& cells, TaskGenerator* generator);
  /// Records arrivals at time t (after the step that led to t) and pays out the tasks with
  /// tf == t, which leave the book.
  std::vector<CollectedReward> advance(Time t, const std::map<AgentId, Cell>& cells);
  /// Adds an externally announced task (ROS task topic); throws std::invalid_argument for a
  /// duplicate id.
  void add(const TaskSpec& task, Time now, const std::map<AgentId, Cell>& cells);

  /// Tasks alive at t, by id.
  const std::map<TaskId, ActiveTask>& tasks() const { return tasks_; }
  int tasksSeen() const { return static_cast<int>(seen_.size()); }

  /// defer = true: add() leaves the policy null (the decentralized runtime with value hosting
  /// installs a policy or a host's value table per step with setPolicy); false: add() takes the
  /// library's policy (closed loop, dtpp_run).
  void deferPolicies(bool defer) { defer_policies_ = defer; }
  bool policiesDeferred() const { return defer_policies_; }
  /// Installs the policy of task `id` (std::out_of_range for a task not in the book).
  void setPolicy(TaskId id, TaskPolicyPtr policy) { tasks_.at(id).policy = std::move(policy); }

 private:
  void recordArrivals(ActiveTask& task, const std::map<AgentId, Cell>& cells);

  const Scenario& scenario_;
  PolicyLibrary& library_;
  std::optional<TaskGenerator> generator_;
  std::map<TaskId, ActiveTask> tasks_;
  std::set<TaskId> seen_;
  bool defer_policies_ = false;
};

}  // namespace dtpp
