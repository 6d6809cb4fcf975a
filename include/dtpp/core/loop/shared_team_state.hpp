#pragma once
// The team state every robot holds and updates identically: time, cells, the shared belief and
// the task set (paper Algorithm "multi-robot system planning", the Update_belief and Update_task
// lines), plus membership. The one implementation of the team's state: TeamState (ClosedLoop,
// dtpp_run) is this state with every robot alive, and RuntimeTeamState (the decentralized
// runtime) adds the agreement digests. Beyond the all-alive case:
//  - robots that left the team (planner gone, issue 6 item 5) keep a place on the grid: the cells
//    they may occupy (one, or two when they may or may not have executed their last move); they
//    act no more, are no allocation agents, record no arrivals and their observations are missing
//    from the belief update (marginalised out);
//  - it is copyable, so that a step can be re-run from its start with a smaller team;
//  - it can be rebuilt from a state transfer (restore()), task generator included.
// Both run the same apply(), which is what keeps the decentralized team bit-identical to dtpp_run.

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <vector>

#include "dtpp/core/loop/task_book.hpp"
#include "dtpp/core/loop/task_generator.hpp"
#include "dtpp/core/loop/team_belief.hpp"

namespace dtpp {

/// What the team learned about one robot at the barrier of step t + 1 (evidence of step t).
struct RobotStepInput {
  enum class Kind {
    kAlive,   ///< member at t and t + 1: a_t, s_{t+1}, o_{t+1} below
    kJoined,  ///< member from t + 1 on (was gone at t): `cell` = s_{t+1}, no evidence
    kLeft,    ///< member at t, gone from t + 1: `possible` = the cells it may occupy now
    kAbsent,  ///< gone at t and at t + 1: unchanged
  };
  Kind kind = Kind::kAbsent;
  ActionId action = grid_action::kIdle;
  Cell cell;
  ObsId observation = 0;
  std::vector<Cell> possible;  ///< kLeft: first = its cell at t
};

/// A task with the candidates that have already arrived (state transfer).
struct TaskWithArrivals {
  TaskSpec task;
  std::set<AgentId> arrived;
};

/// Cells the planner reasons about at one step: every live robot and every cell a departed robot
/// may occupy. A departed robot's first cell carries its id, further cells carry "phantom" ids
/// above every agent id; departed robots and phantoms are `frozen` (they always stay).
struct PlanningCells {
  std::map<AgentId, Cell> cells;
  std::set<AgentId> frozen;
};

class SharedTeamState {
 public:
  /// `scenario` is copied with its generator seed mixed with `seed` (withGeneratorSeed).
  /// internal_tasks = false: the scenario's task list and generator are ignored and tasks come only
  /// from addTask() (external task source). The model and library must outlive the state and its
  /// copies.
  SharedTeamState(const Scenario& scenario, const Momdp& execution_model, PolicyLibrary& library,
                  std::uint64_t seed, bool internal_tasks);
  SharedTeamState(const SharedTeamState& other);
  SharedTeamState& operator=(const SharedTeamState& other);

  /// t = 0: every robot alive at its start cell, the internal tasks starting at 0.
  void begin();
  /// The step from t to t + 1. `inputs` must name every agent (std::out_of_range otherwise).
  /// Returns false when some evidence had probability zero under the model (then skipped).
  /// The tasks whose deadline came are appended to *paid if given.
  bool apply(const std::map<AgentId, RobotStepInput>& inputs,
             std::vector<CollectedReward>* paid = nullptr);
  /// Adds an announced task at the current time (arrivals of live robots recorded, as
  /// TaskBook::update does for internal tasks). False when the id is known already.
  bool addTask(const TaskSpec& task);

  /// The state at time `t` from transferred contents; the internal task generator is replayed up
  /// to t. Throws std::invalid_argument for inconsistent contents (unknown robots, bad cells,
  /// arrivals of non-candidates, a departed robot without cells).
  void restore(Time t, const std::map<AgentId, Cell>& cells, const std::set<AgentId>& alive,
               const std::map<AgentId, std::vector<Cell>>& departed, const Belief& belief,
               const std::vector<TaskWithArrivals>& tasks);

  const Scenario& scenario() const { return *scenario_; }
  Time time() const { return t_; }
  /// Every agent: a live robot's cell, a departed robot's first possible cell.
  const std::map<AgentId, Cell>& cells() const { return cells_; }
  const std::set<AgentId>& alive() const { return alive_; }
  std::map<AgentId, Cell> aliveCells() const;
  /// Departed robots and the cells each may occupy (first = cells().at(id)).
  const std::map<AgentId, std::vector<Cell>>& departed() const { return departed_; }
  /// Every cell robot `id` may occupy (one for a live robot).
  std::vector<Cell> possibleCells(AgentId id) const;
  PlanningCells planningCells() const;
  const Belief& belief() const { return belief_; }
  const TaskBook& book() const { return *book_; }
  bool internalTasks() const { return internal_tasks_; }

  /// Value hosting (docs/runtime.md "Values round"): tasks enter without a policy, which the
  /// runtime installs per step (setPolicy); kept by copies and restore().
  void deferPolicies();
  void setPolicy(TaskId id, TaskPolicyPtr policy) { book_->setPolicy(id, std::move(policy)); }
  /// Only tasks for which `filter` is true are prefetched (empty: all), e.g. those this robot
  /// will host.
  void setPrefetchFilter(std::function<bool(const TaskSpec&)> filter) {
    prefetch_filter_ = std::move(filter);
  }

 private:
  void updateTasks(Time t);
  /// Announces to the library the scenario and generated tasks of steps t + 1 .. t + L (L = its
  /// lookahead; nothing without a worker), replaying the generator on the task timeline as
  /// restore() does: the worker synthesizes them while the team steps.
  void prefetchAhead() const;

  std::shared_ptr<const Scenario> scenario_;       // generator seed mixed
  std::shared_ptr<const Scenario> book_scenario_;  // the same without generator (book's own)
  const Momdp* execution_model_;
  PolicyLibrary* library_;
  bool internal_tasks_;
  TaskId first_generated_id_ = 1;
  std::optional<TaskBook> book_;
  std::optional<TaskGenerator> generator_;
  Time t_ = 0;
  std::map<AgentId, Cell> cells_;
  std::set<AgentId> alive_;
  std::map<AgentId, std::vector<Cell>> departed_;
  Belief belief_;
  bool defer_policies_ = false;
  std::function<bool(const TaskSpec&)> prefetch_filter_;
};

}  // namespace dtpp
