// Solution quality on random cyclic factor graphs against the exact optimum (>= 1000 instances
// per family): mean and worst ratio for max-sum, bounded max-sum and greedy, and the certified
// bound always holding. The numbers are printed (and recorded as test properties) for
// docs/allocation.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <random>

#include "dtpp/core/allocation/bounded_max_sum.hpp"
#include "dtpp/core/allocation/exact_solver.hpp"
#include "dtpp/core/allocation/greedy_solver.hpp"
#include "dtpp/core/allocation/max_sum_solver.hpp"
#include "dtpp/core/allocation/random_problem.hpp"

namespace dtpp {
namespace {

struct Ratio {
  double sum = 0.0, worst = 1e300, largest = 0.0;
  int count = 0, optimal = 0;
  void add(double ratio) {
    sum += ratio;
    worst = std::min(worst, ratio);
    largest = std::max(largest, ratio);
    ++count;
    optimal += ratio >= 1.0 - 1e-6;
  }
  double mean() const { return sum / count; }
};

struct FamilyStats {
  int instances = 0, skipped = 0, bound_violations = 0, converged = 0, damped_converged = 0;
  Ratio max_sum, damped, bounded, greedy, bound, rogers, relaxed, certified;
};

FamilyStats runFamily(const char* name, int count, std::uint64_t seed,
                      const std::function<RandomProblemParams(int)>& params_of) {
  std::mt19937_64 rng(seed);
  FamilyStats s;
  MaxSumParams damping;
  damping.damping = 0.5;
  damping.max_iterations = 100;
  for (int trial = 0; trial < count; ++trial) {
    const AllocationProblem p = randomCyclicProblem(params_of(trial), rng);
    EXPECT_FALSE(isAcyclic(p));
    const AllocationResult exact = ExactSolver().solve(p);
    EXPECT_EQ(exact.status, AllocationStatus::Optimal);
    const double optimum = exact.objective;
    const AllocationResult ms = MaxSumSolver().solve(p);
    const AllocationResult msd = MaxSumSolver(damping).solve(p);
    const BoundedMaxSumResult bms = BoundedMaxSumSolver().solve(p);
    const AllocationResult gr = GreedySolver().solve(p);
    // Nobody beats the optimum, and the certificates always hold.
    EXPECT_LE(ms.objective, optimum + 1e-9);
    EXPECT_LE(bms.allocation.objective, optimum + 1e-9);
    EXPECT_LE(gr.objective, optimum + 1e-9);
    const double bound = *bms.allocation.upper_bound;
    if (bound < optimum - 1e-9 || bms.rogers_bound < optimum - 1e-9 ||
        bms.relaxed_bound < optimum - 1e-9)
      ++s.bound_violations;
    ++s.instances;
    s.converged += ms.converged();
    s.damped_converged += msd.converged();
    if (!(optimum > 1e-6)) {
      ++s.skipped;  // ratios undefined
      continue;
    }
    s.max_sum.add(ms.objective / optimum);
    s.damped.add(msd.objective / optimum);
    s.bounded.add(bms.allocation.objective / optimum);
    s.greedy.add(gr.objective / optimum);
    s.bound.add(bound / optimum);
    s.rogers.add(bms.rogers_bound / optimum);
    s.relaxed.add(bms.relaxed_bound / optimum);
    if (bms.allocation.objective > 0.0) s.certified.add(bound / bms.allocation.objective);
  }
  std::printf("%s: %d cyclic instances (%d with optimum <= 0 left out of the ratios)\n", name,
              s.instances, s.skipped);
  auto line = [](const char* solver, const Ratio& r) {
    std::printf("  %-20s mean ratio %.4f  worst %.4f  optimal %5.1f%%\n", solver, r.mean(), r.worst,
                100.0 * r.optimal / r.count);
  };
  line("max-sum", s.max_sum);
  line("max-sum damping 0.5", s.damped);
  line("bounded max-sum", s.bounded);
  line("greedy", s.greedy);
  std::printf("  max-sum converged %d / %d (damping 0.5: %d)\n", s.converged, s.instances,
              s.damped_converged);
  std::printf("  upper bound / optimum: mean %.4f  worst %.4f  violations %d\n", s.bound.mean(),
              s.bound.largest, s.bound_violations);
  std::printf("    Rogers alone: mean %.4f worst %.4f; relaxed alone: mean %.4f worst %.4f\n",
              s.rogers.mean(), s.rogers.largest, s.relaxed.mean(), s.relaxed.largest);
  std::printf("  certified ratio upper bound / bounded objective: mean %.4f worst %.4f (%d)\n",
              s.certified.mean(), s.certified.largest, s.certified.count);
  return s;
}

void record(const FamilyStats& s) {
  ::testing::Test::RecordProperty("maxsum_mean_ratio", std::to_string(s.max_sum.mean()));
  ::testing::Test::RecordProperty("maxsum_worst_ratio", std::to_string(s.max_sum.worst));
  ::testing::Test::RecordProperty("bounded_mean_ratio", std::to_string(s.bounded.mean()));
  ::testing::Test::RecordProperty("greedy_mean_ratio", std::to_string(s.greedy.mean()));
  ::testing::Test::RecordProperty("bound_mean_ratio", std::to_string(s.bound.mean()));
  ::testing::Test::RecordProperty("bound_violations", s.bound_violations);
}

TEST(AllocationQuality, SmallCyclicInstances) {
  const FamilyStats s =
      runFamily("small (4-10 agents, 2-6 tasks, |J_k| 2-5)", 2000, 2023, [](int trial) {
        RandomProblemParams p;
        p.num_agents = 4 + trial % 7;
        p.num_tasks = 2 + (trial / 7) % 5;
        p.min_candidates = 2;
        p.max_candidates = 2 + trial % 4;
        p.arrived_probability = 0.1;
        return p;
      });
  record(s);
  EXPECT_GE(s.max_sum.count, 1000);
  EXPECT_EQ(s.bound_violations, 0);
  // Regression floors a little below the measured values (see docs/allocation.md).
  EXPECT_GE(s.max_sum.mean(), 0.99);
  EXPECT_GE(s.bounded.mean(), 0.95);
  EXPECT_GE(s.greedy.mean(), 0.88);
  EXPECT_LE(s.bound.mean(), 1.05);
}

TEST(AllocationQuality, DenseCyclicInstances) {
  const FamilyStats s = runFamily("dense (10 agents, 7 tasks, |J_k| 3-6)", 1000, 2024, [](int) {
    RandomProblemParams p;
    p.num_agents = 10;
    p.num_tasks = 7;
    p.min_candidates = 3;
    p.max_candidates = 6;
    p.arrived_probability = 0.1;
    return p;
  });
  record(s);
  EXPECT_GE(s.max_sum.count, 1000 * 0.98);
  EXPECT_EQ(s.bound_violations, 0);
  EXPECT_GE(s.max_sum.mean(), 0.99);
  EXPECT_GE(s.bounded.mean(), 0.92);
  EXPECT_GE(s.greedy.mean(), 0.85);
  EXPECT_LE(s.bound.mean(), 1.08);
}

}  // namespace
}  // namespace dtpp
