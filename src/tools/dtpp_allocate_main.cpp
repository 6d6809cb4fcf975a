// dtpp_allocate: solves one task-allocation instance (JSON, see docs/allocation.md) with max-sum,
// bounded max-sum, the exact solver or the greedy baseline, and prints the allocation.

#include <cstdio>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "dtpp/core/allocation/allocation_io.hpp"
#include "dtpp/core/allocation/bounded_max_sum.hpp"
#include "dtpp/core/allocation/candidate_pruning.hpp"
#include "dtpp/core/allocation/dual_bound.hpp"
#include "dtpp/core/allocation/exact_solver.hpp"
#include "dtpp/core/allocation/greedy_solver.hpp"
#include "dtpp/core/allocation/max_sum_solver.hpp"
#include "dtpp/core/error.hpp"
#include "tool_main.hpp"

namespace {

void printText(const dtpp::AllocationProblem& problem, const dtpp::AllocationResult& result,
               const std::string& solver, const dtpp::PruningStats& pruned) {
  std::printf("solver: %s (%s", solver.c_str(), dtpp::toString(result.status));
  if (result.iterations > 0) std::printf(", %d iterations", result.iterations);
  std::printf(")\nobjective: %.6f\n", result.objective);
  if (result.upper_bound) {
    std::printf("upper bound: %.6f", *result.upper_bound);
    if (result.objective > 0.0)
      std::printf(" (ratio %.4f)", *result.upper_bound / result.objective);
    std::printf("\n");
  }
  std::printf("pruned candidates: %d below threshold, %d already arrived, %d over cap\n",
              pruned.below_threshold, pruned.already_arrived, pruned.over_cap);
  for (dtpp::AgentId agent : problem.agents) {
    auto it = result.assignment.find(agent);
    if (it != result.assignment.end() && it->second)
      std::printf("agent %d -> task %d\n", agent, *it->second);
    else
      std::printf("agent %d -> none\n", agent);
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Task allocation for one instance (paper Section III: factor graph and max-sum)."};
  std::string instance_path;
  std::string solver = "maxsum";
  bool json_output = false;
  dtpp::MaxSumParams max_sum;
  bool no_anytime = false;
  dtpp::PruningParams pruning;
  dtpp::ExactParams exact;
  bool dual_bound = false;
  app.add_option("--instance", instance_path, "Instance file (JSON)")->required();
  app.add_option("--solver", solver, "maxsum | bounded | exact | greedy")
      ->check(CLI::IsMember({"maxsum", "bounded", "exact", "greedy"}))
      ->capture_default_str();
  app.add_flag("--json", json_output, "Print the result as one JSON object");
  app.add_option("--max-iterations", max_sum.max_iterations, "Max-sum iteration limit")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--damping", max_sum.damping, "Max-sum damping in [0, 1)")
      ->check(CLI::Range(0.0, 0.999999))
      ->capture_default_str();
  app.add_option("--tolerance", max_sum.tolerance, "Max-sum convergence tolerance (reward units)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_flag("--no-anytime", no_anytime, "Max-sum: return the last decision, not the best seen");
  app.add_option("--min-reach", pruning.min_reach,
                 "Candidates with reach_probability <= this are pruned")
      ->capture_default_str();
  app.add_option("--max-candidates", pruning.max_candidates,
                 "Keep at most this many candidates per task (0: no cap)")
      ->check(CLI::Range(0, dtpp::FactorTable::kMaxCandidates))
      ->capture_default_str();
  app.add_option("--max-nodes", exact.max_nodes, "Exact solver: search node limit")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_flag("--dual-bound", dual_bound,
               "Also report the Lagrangian upper bound on the optimum (any solver)");
  if (const auto status = dtpp::tool::parseCommandLine(app, argc, argv, "dtpp_allocate"))
    return *status;
  max_sum.anytime = !no_anytime;

  return dtpp::tool::runGuarded("dtpp_allocate", [&] {
    const dtpp::AllocationProblem original = dtpp::loadAllocationInstance(instance_path);
    dtpp::PruningStats pruned;
    const dtpp::AllocationProblem problem = dtpp::pruneCandidates(original, pruning, &pruned);
    for (const dtpp::AllocationTask& task : problem.tasks)
      if (static_cast<int>(task.candidates.size()) > dtpp::FactorTable::kMaxCandidates)
        throw dtpp::InputError(instance_path,
                               "tasks(id " + std::to_string(task.id) + ").candidates",
                               std::to_string(task.candidates.size()),
                               "too many candidates; use --max-candidates <= " +
                                   std::to_string(dtpp::FactorTable::kMaxCandidates));
    dtpp::AllocationResult result;
    if (solver == "maxsum") {
      result = dtpp::MaxSumSolver(max_sum).solve(problem);
    } else if (solver == "bounded") {
      dtpp::BoundedMaxSumParams params;
      params.tie_break = max_sum.tie_break;
      result = dtpp::BoundedMaxSumSolver(params).solve(problem).allocation;
    } else if (solver == "exact") {
      result = dtpp::ExactSolver(exact).solve(problem);
    } else {
      result = dtpp::GreedySolver().solve(problem);
    }
    std::optional<double> dual;
    if (dual_bound)
      dual = dtpp::lagrangianUpperBound(dtpp::FactorGraph(problem), result.objective, 1000).value;
    if (json_output) {
      auto doc =
          nlohmann::ordered_json::parse(dtpp::allocationResultToJson(problem, result, solver));
      if (dual) doc["dual_bound"] = *dual;
      std::printf("%s\n", doc.dump().c_str());
    } else {
      printText(problem, result, solver, pruned);
      if (dual) std::printf("dual bound: %.6f\n", *dual);
    }
    return 0;
  });
}
