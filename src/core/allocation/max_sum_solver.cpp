#include "dtpp/core/allocation/max_sum_solver.hpp"

#include <stdexcept>
#include <vector>

#include "dtpp/core/allocation/max_sum_agent.hpp"

namespace dtpp {

MaxSumSolver::MaxSumSolver(MaxSumParams params) : params_(params) {
  if (params_.max_iterations < 1)
    throw std::invalid_argument("MaxSumParams: max_iterations must be >= 1");
  if (!(params_.damping >= 0.0 && params_.damping < 1.0))
    throw std::invalid_argument("MaxSumParams: damping must be in [0, 1)");
  if (!(params_.tolerance >= 0.0))
    throw std::invalid_argument("MaxSumParams: tolerance must be >= 0");
  if (!(params_.tie_break >= 0.0))
    throw std::invalid_argument("MaxSumParams: tie_break must be >= 0");
}

AllocationResult MaxSumSolver::solve(const AllocationProblem& problem) const {
  return solve(FactorGraph(problem));
}

// Every agent's MaxSumAgent over an in-process exchange: each round's messages are routed to
// the agent hosting their receiver, and the first agent alone tracks the anytime choice (every
// agent would compute the same one). The receivers are known before the first round: agent a
// sends its q messages in the order of tasksOf(a), and its r messages factor by factor
// (ascending task) and candidate by candidate, so routing is an array look-up per message.
AllocationResult MaxSumSolver::solve(const FactorGraph& graph) const {
  const int n = graph.numAgents();
  if (n == 0) {  // nothing to decide: converged at once
    AllocationResult result;
    result.status = AllocationStatus::Converged;
    result.iterations = 1;
    result.best_iteration = 1;
    result.objective = evaluateAssignment(graph.problem(), result.assignment);
    return result;
  }
  std::vector<MaxSumAgent> agents;
  agents.reserve(n);
  for (int a = 0; a < n; ++a) agents.emplace_back(graph, graph.agentId(a), params_);
  std::vector<int> host(graph.numTasks(), -1);  // agent index hosting factor k
  for (int k = 0; k < graph.numTasks(); ++k)
    if (const auto h = factorHost(graph, k)) host[k] = graph.agentIndex(*h);
  std::vector<std::vector<int>> q_to(n), r_to(n);  // receiving agent of each outgoing message
  for (int a = 0; a < n; ++a)
    for (const FactorGraph::Membership& m : graph.tasksOf(a)) q_to[a].push_back(host[m.task]);
  for (int k = 0; k < graph.numTasks(); ++k)
    if (host[k] >= 0)
      for (int c : graph.candidatesOf(k)) r_to[host[k]].push_back(c);
  std::vector<std::optional<TaskId>> decisions(n);
  while (!agents.front().done()) {
    bool any_changed = false;
    for (int a = 0; a < n; ++a) {
      const MaxSumRound& out = agents[a].outgoing();
      any_changed = any_changed || out.changed;
      decisions[a] = out.decision;
      for (size_t j = 0; j < out.q.size(); ++j) agents[q_to[a][j]].deliver(out.q[j]);
      for (size_t j = 0; j < out.r.size(); ++j) agents[r_to[a][j]].deliver(out.r[j]);
    }
    for (int a = 0; a < n; ++a) agents[a].endRound(any_changed, a == 0 ? &decisions : nullptr);
  }
  return agents.front().result();
}

}  // namespace dtpp
