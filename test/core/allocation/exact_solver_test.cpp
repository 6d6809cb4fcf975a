// ExactSolver against brute-force enumeration (scored with expectedPureReward, no tables).
#include "dtpp/core/allocation/exact_solver.hpp"

#include <gtest/gtest.h>

#include <random>

#include "brute_force.hpp"
#include "dtpp/core/allocation/dual_bound.hpp"
#include "dtpp/core/allocation/random_problem.hpp"

namespace dtpp {
namespace {

TEST(ExactSolver, MatchesBruteForceOnRandomInstances) {
  std::mt19937_64 rng(21);
  for (int trial = 0; trial < 600; ++trial) {
    RandomProblemParams params;
    params.num_agents = 1 + trial % 7;
    params.num_tasks = 1 + trial % 5;
    params.min_candidates = 1;
    params.max_candidates = 1 + trial % 6;
    params.arrived_probability = 0.2;
    const AllocationProblem p =
        trial % 3 == 0 ? randomTreeProblem(params, rng) : randomGeometricProblem(params, rng);
    const AllocationResult r = ExactSolver().solve(p);
    const test::BruteForceResult truth = test::bruteForce(p);
    ASSERT_EQ(r.status, AllocationStatus::Optimal);
    ASSERT_NEAR(r.objective, truth.optimum, 1e-9) << "trial " << trial;
    ASSERT_TRUE(r.upper_bound.has_value());
    EXPECT_NEAR(*r.upper_bound, truth.optimum, 1e-9);
    EXPECT_EQ(r.assignment.size(), p.agents.size());
  }
}

TEST(DualBound, AlwaysAboveTheOptimumAndTighterThanNoMultipliers) {
  std::mt19937_64 rng(23);
  for (int trial = 0; trial < 300; ++trial) {
    RandomProblemParams params;
    params.num_agents = 2 + trial % 6;
    params.num_tasks = 2 + trial % 4;
    params.min_candidates = 1;
    params.max_candidates = 2 + trial % 4;
    const AllocationProblem p = randomCyclicProblem(params, rng);
    const FactorGraph graph(p);
    const double optimum = test::bruteForce(p).optimum;
    const DualBound plain = lagrangianUpperBound(graph, optimum, 0);
    const DualBound dual = lagrangianUpperBound(graph, optimum - 1.0, 200);
    EXPECT_GE(dual.value, optimum - 1e-9) << "trial " << trial;
    EXPECT_LE(dual.value, plain.value + 1e-12);
    for (double l : dual.multipliers) EXPECT_GE(l, 0.0);
    // The exact solver is exact with or without the multipliers.
    ExactParams no_dual;
    no_dual.dual_iterations = 0;
    EXPECT_NEAR(ExactSolver(no_dual).solve(p).objective, optimum, 1e-9);
  }
}

TEST(ExactSolver, TiesAreBrokenLikeMaxSum) {
  // Two identical agents and one task where one agent is best: agent 1 gets it.
  AllocationProblem p;
  p.agents = {1, 2};
  p.tasks.push_back({1, {0, 50, 50}, {}, {{1, 0.9, -5.0}, {2, 0.9, -5.0}}});
  EXPECT_EQ(ExactSolver().solve(p).assignment, (Assignment{{1, 1}, {2, std::nullopt}}));
  // Zero gain: staying idle comes first.
  AllocationProblem zero;
  zero.agents = {1};
  zero.tasks.push_back({1, {0, 0, 8}, {}, {{1, 0.9, 0.0}}});
  EXPECT_EQ(ExactSolver().solve(zero).assignment, (Assignment{{1, std::nullopt}}));
  // Swap tie: two identical agents, two identical tasks: agent 1 on task 1.
  AllocationProblem swap;
  swap.agents = {1, 2};
  for (TaskId k : {1, 2})
    swap.tasks.push_back({k, {0, 5, 5}, {}, {{1, 0.9, -1.0}, {2, 0.9, -1.0}}});
  EXPECT_EQ(ExactSolver().solve(swap).assignment, (Assignment{{1, 1}, {2, 2}}));
}

TEST(ExactSolver, NodeLimitIsReported) {
  std::mt19937_64 rng(22);
  RandomProblemParams params;
  params.num_agents = 12;
  params.num_tasks = 6;
  params.min_candidates = 4;
  params.max_candidates = 6;
  const AllocationProblem p = randomCyclicProblem(params, rng);
  ExactParams tiny;
  tiny.max_nodes = 5;
  const AllocationResult r = ExactSolver(tiny).solve(p);
  EXPECT_EQ(r.status, AllocationStatus::NodeLimit);
  EXPECT_FALSE(r.converged());
  EXPECT_FALSE(r.upper_bound.has_value());
  // Still a valid allocation, at least as good as doing nothing.
  Assignment nothing;
  EXPECT_GE(r.objective, evaluateAssignment(p, nothing) - 1e-9);
  const AllocationResult full = ExactSolver().solve(p);
  EXPECT_EQ(full.status, AllocationStatus::Optimal);
  EXPECT_GE(full.objective, r.objective - 1e-9);
}

}  // namespace
}  // namespace dtpp
