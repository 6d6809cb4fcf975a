#include "dtpp/core/allocation/max_sum_solver.hpp"

#include <map>

#include "dtpp/core/allocation/max_sum_agent.hpp"

#include <stdexcept>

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

// Every agent's MaxSumAgent over an in-process exchange: each round, every agent receives every
// agent's batch (it reads only the messages addressed to its own nodes).
AllocationResult MaxSumSolver::solve(const FactorGraph& graph) const {
  if (graph.numAgents() == 0) {  // nothing to decide: converged at once
    AllocationResult result;
    result.status = AllocationStatus::Converged;
    result.iterations = 1;
    result.best_iteration = 1;
    result.objective = evaluateAssignment(graph.problem(), result.assignment);
    return result;
  }
  std::vector<MaxSumAgent> agents;
  agents.reserve(graph.numAgents());
  for (int a = 0; a < graph.numAgents(); ++a) agents.emplace_back(graph, graph.agentId(a), params_);
  std::map<AgentId, MaxSumRound> batches;
  while (!agents.front().done()) {
    for (int a = 0; a < graph.numAgents(); ++a) batches[graph.agentId(a)] = agents[a].outgoing();
    for (MaxSumAgent& agent : agents) agent.receive(batches);
  }
  return agents.front().result();
}

}  // namespace dtpp
