#include "dtpp/core/allocation/exact_solver.hpp"

#include <algorithm>
#include <limits>

#include "dtpp/core/allocation/dual_bound.hpp"
#include "dtpp/core/allocation/greedy_solver.hpp"

namespace dtpp {

namespace {

class BranchAndBound {
 public:
  BranchAndBound(const FactorGraph& graph, std::vector<double> lambda, std::int64_t max_nodes,
                 double tolerance)
      : graph_(graph), lambda_(std::move(lambda)), max_nodes_(max_nodes), tolerance_(tolerance) {
    const int num_tasks = graph.numTasks();
    // best_[k][b][mask]: best of F_k(S) - sum_{i in S} lambda_i over the choices of candidates
    // b.. given the first b (mask). With lambda = 0 this is the plain "every free candidate is
    // available to every factor" relaxation; the dual multipliers make it much tighter.
    best_.resize(num_tasks);
    for (int k = 0; k < num_tasks; ++k) {
      const FactorTable& table = graph.table(k);
      const int n = table.size();
      best_[k].resize(n + 1);
      std::vector<double>& adjusted = best_[k][n];
      adjusted.assign(table.values().size(), 0.0);
      std::vector<double> paid(adjusted.size(), 0.0);
      for (std::uint32_t mask = 1; mask < adjusted.size(); ++mask)
        paid[mask] = paid[mask & (mask - 1)] + lambda_[graph.candidatesOf(k)[__builtin_ctz(mask)]];
      for (std::uint32_t mask = 0; mask < adjusted.size(); ++mask)
        adjusted[mask] = table.value(mask) - paid[mask];
      for (int b = n - 1; b >= 0; --b) {
        best_[k][b].resize(std::size_t{1} << b);
        for (std::uint32_t mask = 0; mask < (1u << b); ++mask)
          best_[k][b][mask] = std::max(best_[k][b + 1][mask], best_[k][b + 1][mask | (1u << b)]);
      }
    }
    // Tie-break preferences (scale free: only compared between equal objectives).
    preference_.resize(graph.numAgents());
    for (int a = 0; a < graph.numAgents(); ++a)
      for (const auto& m : graph.tasksOf(a))
        preference_[a].push_back(
            tieBreakPreference(a, graph.numAgents(), m.task, graph.numTasks(), 1.0));
    masks_.assign(num_tasks, 0);
    levels_.assign(num_tasks, 0);
    choice_.assign(graph.numAgents(), -1);
  }

  // Returns true if the search completed.
  bool run(const FactorGraph::Choice& incumbent, double incumbent_value) {
    best_choice_ = incumbent;
    // Just below the incumbent, so that every assignment tying with it is still searched.
    best_value_ = incumbent_value - 2.0 * tolerance_;
    best_preference_ = -std::numeric_limits<double>::infinity();
    // Every agent is free: each gets lambda_i back (see dual_bound.hpp).
    double bound = 0.0;
    for (double l : lambda_) bound += l;
    for (int k = 0; k < graph_.numTasks(); ++k) bound += best_[k][0][0];
    search(0, bound, 0.0);
    return !aborted_;
  }

  const FactorGraph::Choice& bestChoice() const { return best_choice_; }

 private:
  const FactorGraph& graph_;
  std::vector<double> lambda_;
  std::int64_t max_nodes_;
  double tolerance_;
  std::vector<std::vector<std::vector<double>>> best_;
  std::vector<std::vector<double>> preference_;  // per agent, per membership
  std::vector<std::uint32_t> masks_;
  std::vector<int> levels_;
  FactorGraph::Choice choice_, best_choice_;
  double best_value_ = 0.0;
  double best_preference_ = 0.0;
  std::int64_t nodes_ = 0;
  bool aborted_ = false;

  double contribution(int k) const { return best_[k][levels_[k]][masks_[k]]; }

  // A subtree can win if its bound beats the best value, or ties it (within the tolerance) with
  // a better tie-break preference (preferences only decrease as agents commit).
  bool promising(double bound, double preference) const {
    if (bound > best_value_ + tolerance_) return true;
    return bound >= best_value_ - tolerance_ && preference > best_preference_;
  }

  void search(int agent, double bound, double preference) {
    if (aborted_) return;
    if (++nodes_ > max_nodes_) {
      aborted_ = true;
      return;
    }
    if (agent == graph_.numAgents()) {
      double value = 0.0;  // exact, no drift from the incremental bound
      for (int k = 0; k < graph_.numTasks(); ++k) value += graph_.table(k).value(masks_[k]);
      if (promising(value, preference)) {
        best_value_ = std::max(best_value_, value);
        best_preference_ = preference;
        best_choice_ = choice_;
      }
      return;
    }
    const auto& memberships = graph_.tasksOf(agent);
    double before = 0.0;
    for (const auto& m : memberships) before += contribution(m.task);
    // Option -1 (none) first, then the tasks in ascending order.
    for (int option = -1; option < static_cast<int>(memberships.size()); ++option) {
      double after = 0.0;
      for (int j = 0; j < static_cast<int>(memberships.size()); ++j) {
        const auto& m = memberships[j];
        ++levels_[m.task];
        if (j == option) masks_[m.task] |= 1u << m.bit;
        after += contribution(m.task);
      }
      // A committed agent pays lambda in its factor and gets it back; an idle one loses it.
      const double child_bound = bound - before + after - (option < 0 ? lambda_[agent] : 0.0);
      const double child_preference = preference + (option < 0 ? 0.0 : preference_[agent][option]);
      if (promising(child_bound, child_preference)) {
        choice_[agent] = option < 0 ? -1 : memberships[option].task;
        search(agent + 1, child_bound, child_preference);
        choice_[agent] = -1;
      }
      for (int j = 0; j < static_cast<int>(memberships.size()); ++j) {
        const auto& m = memberships[j];
        --levels_[m.task];
        masks_[m.task] &= ~(1u << m.bit);
      }
      if (aborted_) return;
    }
  }
};

}  // namespace

AllocationResult ExactSolver::solve(const AllocationProblem& problem) const {
  return solve(FactorGraph(problem));
}

AllocationResult ExactSolver::solve(const FactorGraph& graph) const {
  // The greedy allocation seeds the incumbent so the bound prunes from the start.
  const AllocationResult greedy = GreedySolver().solve(graph);
  FactorGraph::Choice incumbent(graph.numAgents(), -1);
  for (int a = 0; a < graph.numAgents(); ++a) {
    const std::optional<TaskId>& task = greedy.assignment.at(graph.agentId(a));
    if (task) incumbent[a] = graph.taskIndex(*task);
  }
  const double tolerance = 1e-9 * problemScale(graph.problem());
  const double incumbent_value = graph.value(incumbent);
  std::vector<double> lambda(graph.numAgents(), 0.0);
  if (params_.dual_iterations > 0)
    lambda = lagrangianUpperBound(graph, incumbent_value, params_.dual_iterations).multipliers;
  BranchAndBound search(graph, std::move(lambda), params_.max_nodes, tolerance);
  const bool complete = search.run(incumbent, incumbent_value);

  AllocationResult result;
  result.assignment = graph.toAssignment(search.bestChoice());
  result.objective = evaluateAssignment(graph.problem(), result.assignment);
  result.status = complete ? AllocationStatus::Optimal : AllocationStatus::NodeLimit;
  if (complete) result.upper_bound = result.objective;
  return result;
}

}  // namespace dtpp
