// Task-allocation benchmark: full solve time (pruning + factor tables + message passing) of
// max-sum, bounded max-sum and greedy for 10 / 50 / 200 agents and 5 / 20 / 80 tasks with
// |J_k| <= 8 (geometric instances: each task's candidates are its 8 nearest agents), and the
// solution quality: against the exact optimum where branch and bound finishes, otherwise against
// bounded max-sum's certified upper bound (a lower bound on the true ratio).
// Usage: bench_allocation [instances per size (default 15)] [repetitions (default 5)]
// Prints a markdown table. Single-threaded; times are medians over instances x repetitions, as
// thread CPU time (one core's work, robust to other load on the machine) and wall time.
// "ref": exact = every instance solved by branch and bound (2e6 nodes); bound = none, and the
// ratio is to the smaller certified upper bound (bounded max-sum's or the Lagrangian dual bound
// of dual_bound.hpp), so it is a lower bound on the true ratio; mixed = some of each.

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "bench_clock.hpp"
#include "dtpp/core/allocation/bounded_max_sum.hpp"
#include "dtpp/core/allocation/candidate_pruning.hpp"
#include "dtpp/core/allocation/dual_bound.hpp"
#include "dtpp/core/allocation/exact_solver.hpp"
#include "dtpp/core/allocation/greedy_solver.hpp"
#include "dtpp/core/allocation/max_sum_solver.hpp"
#include "dtpp/core/allocation/random_problem.hpp"

namespace {

using dtpp::bench::median;

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / v.size();
}

// CPU time of this thread (what one core spends, insensitive to other load) and wall time.
struct Timing {
  std::vector<double> cpu, wall;
  template <typename F>
  void run(F&& f) {
    const double c0 = dtpp::bench::threadCpuSeconds();
    const double t0 = dtpp::bench::wallSeconds();
    f();
    wall.push_back(1e3 * (dtpp::bench::wallSeconds() - t0));
    cpu.push_back(1e3 * (dtpp::bench::threadCpuSeconds() - c0));
  }
};

}  // namespace

int main(int argc, char** argv) {
  const int instances = argc > 1 ? std::max(1, std::atoi(argv[1])) : 15;
  const int reps = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
  const dtpp::PruningParams pruning;  // threshold 0, |J_k| <= 8
  std::printf("instances per size: %d, repetitions: %d, |J_k| <= %d\n\n", instances, reps,
              pruning.max_candidates);
  std::printf(
      "| agents | tasks | edges | max-sum CPU ms | max-sum wall ms | iterations | converged | "
      "bounded CPU ms | greedy CPU ms | max-sum / ref (min) | bounded / ref | greedy / ref | "
      "ref |\n"
      "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n");
  for (int num_agents : {10, 50, 200})
    for (int num_tasks : {5, 20, 80}) {
      std::mt19937_64 rng(1000 * num_agents + num_tasks);
      Timing t_ms, t_bounded, t_greedy;
      std::vector<double> iterations, edges;
      std::vector<double> r_ms, r_bounded, r_greedy;
      int converged = 0, exact_refs = 0;
      for (int i = 0; i < instances; ++i) {
        dtpp::RandomProblemParams params;
        params.num_agents = num_agents;
        params.num_tasks = num_tasks;
        params.max_candidates = 8;
        const dtpp::AllocationProblem raw = dtpp::randomGeometricProblem(params, rng);
        dtpp::AllocationResult ms, greedy;
        dtpp::BoundedMaxSumResult bounded;
        for (int r = 0; r < reps; ++r) {
          t_ms.run([&] { ms = dtpp::MaxSumSolver().solve(dtpp::pruneCandidates(raw, pruning)); });
          t_bounded.run([&] {
            bounded = dtpp::BoundedMaxSumSolver().solve(dtpp::pruneCandidates(raw, pruning));
          });
          t_greedy.run(
              [&] { greedy = dtpp::GreedySolver().solve(dtpp::pruneCandidates(raw, pruning)); });
        }
        const dtpp::AllocationProblem problem = dtpp::pruneCandidates(raw, pruning);
        int e = 0;
        for (const auto& t : problem.tasks) e += static_cast<int>(t.candidates.size());
        edges.push_back(e);
        iterations.push_back(ms.iterations);
        converged += ms.converged();
        // Reference: the exact optimum if branch and bound finishes, else the certified bound.
        dtpp::ExactParams limit;
        limit.max_nodes = 2'000'000;
        const dtpp::AllocationResult exact = dtpp::ExactSolver(limit).solve(problem);
        const double best_known = std::max(
            {ms.objective, bounded.allocation.objective, greedy.objective, exact.objective});
        const dtpp::FactorGraph graph(problem);
        double ref = std::min(*bounded.allocation.upper_bound,
                              dtpp::lagrangianUpperBound(graph, best_known, 1000).value);
        if (exact.status == dtpp::AllocationStatus::Optimal) {
          ref = exact.objective;
          ++exact_refs;
        }
        if (ref > 1e-9) {
          r_ms.push_back(ms.objective / ref);
          r_bounded.push_back(bounded.allocation.objective / ref);
          r_greedy.push_back(greedy.objective / ref);
        }
      }
      const char* ref_name = exact_refs == instances ? "exact"
                             : exact_refs == 0       ? "bound"
                                                     : "mixed";
      std::printf(
          "| %d | %d | %.0f | %.3f | %.3f | %.0f | %d/%d | %.3f | %.3f | %.4f (%.4f) | %.4f | "
          "%.4f | %s |\n",
          num_agents, num_tasks, median(edges), median(t_ms.cpu), median(t_ms.wall),
          median(iterations), converged, instances, median(t_bounded.cpu), median(t_greedy.cpu),
          mean(r_ms), *std::min_element(r_ms.begin(), r_ms.end()), mean(r_bounded), mean(r_greedy),
          ref_name);
      std::fflush(stdout);
    }
  return 0;
}
