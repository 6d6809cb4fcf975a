#include "dtpp/core/allocation/greedy_solver.hpp"

namespace dtpp {

AllocationResult GreedySolver::solve(const AllocationProblem& problem) const {
  return solve(FactorGraph(problem));
}

AllocationResult GreedySolver::solve(const FactorGraph& graph) const {
  std::vector<std::uint32_t> masks(graph.numTasks(), 0);
  FactorGraph::Choice choice(graph.numAgents(), -1);
  for (int a = 0; a < graph.numAgents(); ++a) {
    double best_gain = 0.0;
    int best = -1;
    for (const FactorGraph::Membership& m : graph.tasksOf(a)) {
      const FactorTable& table = graph.table(m.task);
      const double gain = table.value(masks[m.task] | (1u << m.bit)) - table.value(masks[m.task]);
      if (gain > best_gain) {  // strict: ties keep the lower task id, zero gain stays idle
        best_gain = gain;
        best = m.task;
      }
    }
    if (best < 0) continue;
    choice[a] = best;
    for (const FactorGraph::Membership& m : graph.tasksOf(a))
      if (m.task == best) masks[best] |= 1u << m.bit;
  }
  AllocationResult result;
  result.status = AllocationStatus::Heuristic;
  result.assignment = graph.toAssignment(choice);
  result.objective = evaluateAssignment(graph.problem(), result.assignment);
  return result;
}

}  // namespace dtpp
