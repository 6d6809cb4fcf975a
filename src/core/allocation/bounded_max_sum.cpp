#include "dtpp/core/allocation/bounded_max_sum.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace dtpp {

namespace {

struct Edge {
  double weight;
  int task;   // index
  int bit;    // candidate bit in the task's table
  int agent;  // index
};

int findRoot(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

// w_ik = max over the other candidates' subsets S of |F_k(S + i) - F_k(S)|.
double edgeWeight(const FactorTable& table, int bit) {
  double w = 0.0;
  const std::uint32_t subsets = 1u << table.size();
  for (std::uint32_t mask = 0; mask < subsets; ++mask)
    if (!(mask & (1u << bit)))
      w = std::max(w, std::abs(table.value(mask | (1u << bit)) - table.value(mask)));
  return w;
}

// F_k over the kept candidates, minimized (Rogers) or maximized (Rollon and Larrosa) over every
// choice of the cut ones.
FactorTable cutTable(const FactorTable& table, const std::vector<bool>& cut, bool maximize) {
  std::vector<int> kept_bits;
  std::uint32_t cut_mask = 0;
  std::vector<AgentId> kept_agents;
  for (int b = 0; b < table.size(); ++b) {
    if (cut[b]) {
      cut_mask |= 1u << b;
    } else {
      kept_bits.push_back(b);
      kept_agents.push_back(table.candidates()[b]);
    }
  }
  std::vector<double> values(std::size_t{1} << kept_bits.size());
  for (std::uint32_t s = 0; s < values.size(); ++s) {
    std::uint32_t base = 0;
    for (size_t j = 0; j < kept_bits.size(); ++j)
      if (s & (1u << j)) base |= 1u << kept_bits[j];
    double extreme = table.value(base);
    // All submasks of cut_mask (0 already counted).
    for (std::uint32_t r = cut_mask; r != 0; r = (r - 1) & cut_mask)
      extreme = maximize ? std::max(extreme, table.value(base | r))
                         : std::min(extreme, table.value(base | r));
    values[s] = extreme;
  }
  return FactorTable(std::move(kept_agents), std::move(values));
}

// 1-2. Weights and a maximum spanning forest (Kruskal on agent nodes 0..N-1, task nodes N..):
// returns, per task and candidate bit, whether that edge is cut; records the cut edges in result.
std::vector<std::vector<bool>> cutToForest(const FactorGraph& graph, BoundedMaxSumResult& result) {
  const int num_agents = graph.numAgents();
  const int num_tasks = graph.numTasks();
  std::vector<Edge> edges;
  for (int k = 0; k < num_tasks; ++k)
    for (int b = 0; b < graph.table(k).size(); ++b)
      edges.push_back(Edge{edgeWeight(graph.table(k), b), k, b, graph.candidatesOf(k)[b]});
  std::stable_sort(edges.begin(), edges.end(), [](const Edge& x, const Edge& y) {
    if (x.weight != y.weight) return x.weight > y.weight;
    if (x.task != y.task) return x.task < y.task;
    return x.agent < y.agent;
  });
  std::vector<int> parent(num_agents + num_tasks);
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<std::vector<bool>> cut(num_tasks);
  for (int k = 0; k < num_tasks; ++k) cut[k].assign(graph.table(k).size(), false);
  for (const Edge& e : edges) {
    const int a = findRoot(parent, e.agent);
    const int t = findRoot(parent, num_agents + e.task);
    if (a != t) {
      parent[a] = t;
    } else {
      cut[e.task][e.bit] = true;
      result.removed_weight += e.weight;
      result.removed_edges.emplace_back(graph.taskId(e.task), graph.agentId(e.agent));
    }
  }
  std::sort(result.removed_edges.begin(), result.removed_edges.end());
  return cut;
}

}  // namespace

double BoundedMaxSumResult::approximationRatio() const {
  if (!(allocation.objective > 0.0) || !allocation.upper_bound)
    return std::numeric_limits<double>::infinity();
  return std::max(1.0, *allocation.upper_bound / allocation.objective);
}

BoundedMaxSumSolver::BoundedMaxSumSolver(BoundedMaxSumParams params) : params_(params) {
  if (!(params_.tie_break > 0.0))
    throw std::invalid_argument(
        "BoundedMaxSumParams: tie_break must be > 0 (the bound needs a unique tree optimum)");
}

BoundedMaxSumResult BoundedMaxSumSolver::solve(const AllocationProblem& problem) const {
  const FactorGraph graph(problem);
  const int num_agents = graph.numAgents();
  const int num_tasks = graph.numTasks();

  BoundedMaxSumResult result;
  const std::vector<std::vector<bool>> cut = cutToForest(graph, result);

  // 3. The forest problem: cut candidates removed, cut factors minimized (and, for the relaxed
  // bound, maximized) over them.
  AllocationProblem tree_problem = graph.problem();
  std::vector<FactorTable> min_tables, max_tables;
  for (int k = 0; k < num_tasks; ++k) {
    auto& candidates = tree_problem.tasks[k].candidates;
    std::vector<AllocationCandidate> kept;
    for (size_t b = 0; b < candidates.size(); ++b)
      if (!cut[k][b]) kept.push_back(candidates[b]);
    candidates = std::move(kept);
    min_tables.push_back(cutTable(graph.table(k), cut[k], false));
    max_tables.push_back(cutTable(graph.table(k), cut[k], true));
  }
  const FactorGraph min_tree(tree_problem, std::move(min_tables));
  const FactorGraph max_tree(tree_problem, std::move(max_tables));

  // 4. Max-sum on a forest: messages are exactly stationary after at most diameter iterations.
  MaxSumParams exact_params;
  exact_params.max_iterations = 2 * (num_agents + num_tasks) + 2;
  exact_params.tolerance = 0.0;
  exact_params.damping = 0.0;
  exact_params.anytime = false;
  exact_params.tie_break = params_.tie_break;
  const MaxSumSolver tree_solver(exact_params);
  const AllocationResult min_result = tree_solver.solve(min_tree);
  const AllocationResult max_result = tree_solver.solve(max_tree);
  auto toChoice = [&](const Assignment& assignment) {
    FactorGraph::Choice choice(num_agents, -1);
    for (int a = 0; a < num_agents; ++a) {
      const std::optional<TaskId>& task = assignment.at(graph.agentId(a));
      if (task) choice[a] = graph.taskIndex(*task);
    }
    return choice;
  };
  const FactorGraph::Choice min_choice = toChoice(min_result.assignment);
  const FactorGraph::Choice max_choice = toChoice(max_result.assignment);
  for (int a = 0; a < num_agents; ++a) {
    double largest = 0.0;
    for (const auto& m : min_tree.tasksOf(a))
      largest = std::max(largest, std::abs(tieBreakPreference(a, num_agents, m.task, num_tasks,
                                                              params_.tie_break)));
    result.tie_break_slack += largest;
  }

  // 5. Certified bounds and the true values of both forest allocations; keep the better one.
  result.tree_value = min_tree.value(min_choice);
  result.rogers_bound = result.tree_value + result.removed_weight + result.tie_break_slack;
  result.relaxed_bound = max_tree.value(max_choice) + result.tie_break_slack;
  const Assignment min_assignment = graph.toAssignment(min_choice);
  const Assignment max_assignment = graph.toAssignment(max_choice);
  const double min_objective = evaluateAssignment(graph.problem(), min_assignment);
  const double max_objective = evaluateAssignment(graph.problem(), max_assignment);
  const bool use_max = max_objective > min_objective;
  result.allocation = use_max ? max_result : min_result;
  result.allocation.assignment = use_max ? max_assignment : min_assignment;
  result.allocation.objective = use_max ? max_objective : min_objective;
  result.allocation.iterations = min_result.iterations + max_result.iterations;
  if (!min_result.converged() || !max_result.converged())
    result.allocation.status = AllocationStatus::IterationLimit;
  result.allocation.upper_bound = std::min(result.rogers_bound, result.relaxed_bound);
  return result;
}

}  // namespace dtpp
