#include "dtpp/core/loop/value_table_policy.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "dtpp/core/local/adjacency.hpp"

namespace dtpp {

namespace {

// States reachable from `start` within `depth` steps: T_s > 0 under some action and some
// environment (a superset of Loc_res's local space under any belief).
std::vector<StateId> reachable(const Momdp& m, StateId start, int depth) {
  std::vector<char> seen(m.numStates(), 0);
  std::vector<StateId> frontier{start}, all{start};
  seen[start] = 1;
  for (int d = 0; d < depth && !frontier.empty(); ++d) {
    std::vector<StateId> next;
    for (StateId x : frontier)
      for (ActionId a = 0; a < m.numActions(); ++a)
        for (EnvId e = 0; e < m.numEnvs(); ++e)
          for (const Outcome& o : m.stateTransition(x, a, e))
            if (o.probability > 0.0 && !seen[o.index]) {
              seen[o.index] = 1;
              next.push_back(o.index);
              all.push_back(o.index);
            }
    frontier = std::move(next);
  }
  return all;
}

}  // namespace

TaskValuePoints taskValuePoints(const Momdp& planning_model, const GridWorld& world,
                                const StateAdjacency& adjacency, const TaskSpec& task, Time t,
                                const std::map<AgentId, Cell>& cells, int lookahead) {
  if (!(task.t0 <= t && t < task.tf))
    throw std::invalid_argument("taskValuePoints: task " + std::to_string(task.id) +
                                " is not alive at step " + std::to_string(t));
  std::vector<AgentId> ids;
  std::vector<StateId> states;
  for (const auto& [id, cell] : cells) {
    ids.push_back(id);
    states.push_back(world.stateOf(cell));
  }
  const int steps = task.tf - t;
  const int depth = std::min(lookahead, steps);
  TaskValuePoints points;
  for (const auto& group : obtainPartition(adjacency, states))
    for (int i : group) {
      if (!task.isCandidate(ids[i])) continue;
      points.emplace_back(steps, states[i]);
      if (group.size() < 2) continue;
      for (StateId x : reachable(planning_model, states[i], depth))
        points.emplace_back(steps - depth, x);
    }
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  return points;
}

std::vector<TaskValueEntry> tabulate(const TaskPolicy& policy, const TaskValuePoints& points,
                                     const Belief& b) {
  std::vector<TaskValueEntry> table;
  table.reserve(points.size());
  for (const auto& [steps, s] : points) table.push_back({steps, s, policy.evaluate(steps, s, b)});
  return table;
}

ValueTablePolicy::ValueTablePolicy(int horizon, std::set<StateId> goal_states,
                                   std::vector<TaskValueEntry> table)
    : horizon_(horizon), goal_states_(std::move(goal_states)), table_(std::move(table)) {
  auto less = [](const TaskValueEntry& l, const TaskValueEntry& r) {
    return std::make_pair(l.steps_to_go, l.state) < std::make_pair(r.steps_to_go, r.state);
  };
  std::stable_sort(table_.begin(), table_.end(), less);
}

TaskPolicyPtr ValueTablePolicy::forTask(const GridWorld& world, const TaskSpec& task,
                                        std::vector<TaskValueEntry> table) {
  std::set<StateId> goals;
  for (const Cell& c : task.goal)
    if (world.stateOf(c) >= 0) goals.insert(world.stateOf(c));
  return std::make_shared<ValueTablePolicy>(task.horizon(), std::move(goals), std::move(table));
}

PolicyValue ValueTablePolicy::evaluate(int steps_to_go, StateId s, const Belief&) const {
  auto it = std::lower_bound(table_.begin(), table_.end(), std::make_pair(steps_to_go, s),
                             [](const TaskValueEntry& e, const std::pair<int, StateId>& key) {
                               return std::make_pair(e.steps_to_go, e.state) < key;
                             });
  if (it == table_.end() || it->steps_to_go != steps_to_go || it->state != s)
    throw std::out_of_range("ValueTablePolicy: no value at " + std::to_string(steps_to_go) +
                            " steps to go in state " + std::to_string(s) + " (" +
                            std::to_string(table_.size()) + " tabulated points)");
  return it->value;
}

}  // namespace dtpp
