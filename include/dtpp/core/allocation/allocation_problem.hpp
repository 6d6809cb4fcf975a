#pragma once
// The task-allocation problem of paper Section III as plain numbers: per task its reward vector,
// the agents that already reached its goal (certain arrivals) and, per candidate agent, the two
// value functions V_G (reach probability) and V_J (expected negative cost-to-go). No policies:
// the closed loop evaluates V_G and V_J and fills this struct; every solver takes it as input.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "dtpp/core/types.hpp"

namespace dtpp {

/// One candidate agent j in J_k with its value functions at the current (t, s, b).
struct AllocationCandidate {
  AgentId agent = 0;
  double reach_probability = 0.0;  ///< V_G(t, s^j, b) in [0, 1].
  double value_cost = 0.0;         ///< V_J(t, s^j, b) <= 0 (reward units; expected cost = -V_J).
};

/// One task k: the factor F_k of the factor graph.
struct AllocationTask {
  TaskId id = 0;
  std::vector<double> reward;    ///< [r_0, r_1, ...]; counts past the end take the last.
  std::vector<AgentId> arrived;  ///< Agents already in G: certain arrivals, cost nothing.
  std::vector<AllocationCandidate> candidates;  ///< J_k (an arrived agent is not a candidate).
};

/// The whole problem, eq. (task_assignment): max over {m^i} of sum_k F_k.
/// Canonical form (sortProblem): agents ascending, tasks by id, candidates and arrived by agent id.
struct AllocationProblem {
  std::vector<AgentId> agents;
  std::vector<AllocationTask> tasks;
};

/// m^i for every agent: the task it commits to, or std::nullopt (the paper's empty set: stay
/// still, no cost). Agents missing from the map count as uncommitted.
using Assignment = std::map<AgentId, std::optional<TaskId>>;

/// Sorts into canonical form (see AllocationProblem). Does not validate.
void sortProblem(AllocationProblem& problem);

/// Checks ids, ranges and references. `source` names the input in messages (a file name, or
/// e.g. "allocation problem"); fields are named by their index in the given order, e.g.
/// "tasks[1].candidates[0].reach_probability".
/// Throws InputError on: duplicate agent or task ids, duplicate candidates or arrivals in a task,
/// a candidate or arrival that is not in `agents`, an agent both arrived and candidate for the
/// same task, an empty or non-finite reward vector, reach_probability outside [0, 1] or
/// non-finite, value_cost positive or non-finite.
void validateProblem(const AllocationProblem& problem, const std::string& source);

/// sum_k F_k for `assignment` (paper eq. for E[R] per task, via dtpp::expectedPureReward), in
/// reward units. Includes the constant part of each task (r at the number of certain arrivals).
/// Throws std::invalid_argument if an agent is unknown or commits to a task it is not a
/// candidate for (or to an unknown task).
double evaluateAssignment(const AllocationProblem& problem, const Assignment& assignment);

/// A magnitude for relative tolerances: max(1, max |r_i|, max |V_J|) over the problem.
double problemScale(const AllocationProblem& problem);

/// True if the bipartite agent-task factor graph (edges: candidate memberships) has no cycle.
bool isAcyclic(const AllocationProblem& problem);

}  // namespace dtpp
