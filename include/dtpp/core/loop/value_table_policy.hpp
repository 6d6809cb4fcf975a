#pragma once
// A task's policy values tabulated at the points one step of the team planner asks for (value
// hosting, issue 16 item 4, docs/runtime.md "Values round"): the host of a task synthesizes its
// policy and sends the values of the step; every other robot wraps the received table as a
// TaskPolicy and runs TeamPlanner, JointActions and LocalResolver unchanged, so its decisions are
// bit-identical to those of a robot holding the policy itself.
//
// Which points one step needs (taskValuePoints): with s_i the state of candidate i of task k,
// t the step and tf the deadline,
//  1. (tf - t, s_i) for every candidate i: the allocation's V_G and V_J, the policy action of a
//     robot alone in its component, and dR of the robots committed to k in a component;
//  2. for every candidate i in an Obtain_partition component of two or more robots, every state
//     reachable from s_i within D = min(L, tf - t) steps (L = the Loc_res lookahead; reachable:
//     T_s > 0 under some action and some environment, a superset of what Loc_res expands under
//     the belief) at tf - t - D steps to go: Loc_res's terminal values (LocalResolver::resolve,
//     terminal_steps), also those of the first-step recourse.
// The table holds the policy's own doubles, so every lookup is exact.

#include <cstdint>
#include <map>
#include <set>
#include <utility>
#include <vector>

#include "dtpp/core/belief.hpp"
#include "dtpp/core/grid_world.hpp"
#include "dtpp/core/momdp.hpp"
#include "dtpp/core/task.hpp"
#include "dtpp/core/task_policy.hpp"

namespace dtpp {

class StateAdjacency;

/// One tabulated point: the policy's values at (steps_to_go, state) under the step's belief.
struct TaskValueEntry {
  int steps_to_go = 0;
  StateId state = 0;
  PolicyValue value;
};

/// (steps_to_go, state) points, sorted and unique.
using TaskValuePoints = std::vector<std::pair<int, StateId>>;

/// The points of task `task` at step t (see the file comment). `cells` are the planning cells of
/// the step (every robot, departed ones and their second cells included: Obtain_partition runs
/// over them), `lookahead` the Loc_res horizon. Requires t0 <= t < tf.
TaskValuePoints taskValuePoints(const Momdp& planning_model, const GridWorld& world,
                                const StateAdjacency& adjacency, const TaskSpec& task, Time t,
                                const std::map<AgentId, Cell>& cells, int lookahead);

/// The table of `points` evaluated with `policy` under belief `b` (what a host sends).
std::vector<TaskValueEntry> tabulate(const TaskPolicy& policy, const TaskValuePoints& points,
                                     const Belief& b);

/// A TaskPolicy answering from a table: evaluate() looks (steps_to_go, s) up and ignores the
/// belief (the table is of one step's belief, which the state digest guards); a point outside
/// the table throws std::out_of_range.
class ValueTablePolicy : public TaskPolicy {
 public:
  /// `horizon`: the task's (tf - t0); `goal_states`: the states of its certain goal cells.
  ValueTablePolicy(int horizon, std::set<StateId> goal_states, std::vector<TaskValueEntry> table);
  /// The table of `task`'s goal cells and horizon.
  static TaskPolicyPtr forTask(const GridWorld& world, const TaskSpec& task,
                               std::vector<TaskValueEntry> table);

  int horizon() const override { return horizon_; }
  PolicyValue evaluate(int steps_to_go, StateId s, const Belief& b) const override;
  bool isGoal(StateId s) const override { return goal_states_.count(s) > 0; }
  std::size_t size() const { return table_.size(); }

 private:
  int horizon_;
  std::set<StateId> goal_states_;
  std::vector<TaskValueEntry> table_;  // sorted by (steps_to_go, state)
};

}  // namespace dtpp
