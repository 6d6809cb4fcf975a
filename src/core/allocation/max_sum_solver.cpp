#include "dtpp/core/allocation/max_sum_solver.hpp"

#include <algorithm>
#include <limits>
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

AllocationResult MaxSumSolver::solve(const FactorGraph& graph) const {
  const int num_agents = graph.numAgents();
  const int num_tasks = graph.numTasks();
  std::vector<VariableNode> variables;
  variables.reserve(num_agents);
  for (int a = 0; a < num_agents; ++a)
    variables.push_back(graph.makeVariableNode(a, params_.damping, params_.tie_break));
  std::vector<FactorNode> factors;
  factors.reserve(num_tasks);
  for (int k = 0; k < num_tasks; ++k) factors.push_back(graph.makeFactorNode(k, params_.damping));

  FactorGraph::Choice choice(num_agents, -1), best_choice(num_agents, -1);
  double best_value = -std::numeric_limits<double>::infinity();
  AllocationResult result;
  result.status = AllocationStatus::IterationLimit;
  int iteration = 0;
  while (iteration < params_.max_iterations) {
    ++iteration;
    double change = 0.0;
    // Phase 1: all q messages (from the r messages of the previous iteration).
    for (int a = 0; a < num_agents; ++a) {
      const std::vector<QMessage> q = variables[a].computeMessages();
      change = std::max(change, variables[a].lastChange());
      // Messages come ascending by task id, the order of tasksOf(a).
      const auto& memberships = graph.tasksOf(a);
      for (size_t j = 0; j < q.size(); ++j) factors[memberships[j].task].receive(q[j]);
    }
    // Phase 2: all r messages.
    for (int k = 0; k < num_tasks; ++k) {
      const std::vector<RMessage> r = factors[k].computeMessages();
      change = std::max(change, factors[k].lastChange());
      const auto& candidates = graph.candidatesOf(k);
      for (size_t j = 0; j < r.size(); ++j) variables[candidates[j]].receive(r[j]);
    }
    // Decisions (eq. for m^i*), scored on the factor tables for the anytime choice.
    for (int a = 0; a < num_agents; ++a) {
      const std::optional<TaskId> task = variables[a].decide();
      choice[a] = task ? graph.taskIndex(*task) : -1;
    }
    const double value = graph.value(choice);
    if (!params_.anytime || value > best_value) {
      best_value = value;
      best_choice = choice;
      result.best_iteration = iteration;
    }
    if (change <= params_.tolerance) {
      result.status = AllocationStatus::Converged;
      break;
    }
  }
  result.iterations = iteration;
  result.assignment = graph.toAssignment(best_choice);
  result.objective = evaluateAssignment(graph.problem(), result.assignment);
  return result;
}

}  // namespace dtpp
