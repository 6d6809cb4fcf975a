// MaxSumSolver: the paper's Table I example, exactness on acyclic factor graphs (random trees
// against brute force), behaviour on ties, limits and parameters. Quality on cyclic graphs is in
// allocation_quality_test.cpp.
#include "dtpp/core/allocation/max_sum_solver.hpp"

#include <gtest/gtest.h>

#include <random>

#include "brute_force.hpp"
#include "dtpp/core/allocation/random_problem.hpp"

namespace dtpp {
namespace {

AllocationProblem oneTaskTwoAgents(std::vector<double> reward, double p1, double c1, double p2,
                                   double c2) {
  AllocationProblem p;
  p.agents = {1, 2};
  p.tasks.push_back({1, std::move(reward), {}, {{1, p1, -c1}, {2, p2, -c2}}});
  return p;
}

// Paper Table I, task (0,50,50). t = 2: only agent 1 commits, as the paper says.
TEST(MaxSum, PaperTableIAtT2OnlyTheFirstAgentCommits) {
  const AllocationProblem p = oneTaskTwoAgents({0, 50, 50}, 0.999, 2.22, 0.974, 5.49);
  const AllocationResult r = MaxSumSolver().solve(p);
  EXPECT_EQ(r.assignment, (Assignment{{1, 1}, {2, std::nullopt}}));
  EXPECT_NEAR(r.objective, 0.999 * 50 - 2.22, 1e-9);
  EXPECT_EQ(r.status, AllocationStatus::Converged);
}

// t = 0: the paper's text says both commit, but its own eq. for E[R] gives
// 0.947 * 50 - 7.616 = 39.734 for agent 2 alone against (1 - 0.273 * 0.053) * 50 - 11.252 =
// 38.025 for both. We follow the formula: only agent 2 commits.
TEST(MaxSum, PaperTableIAtT0FollowsTheFormulaNotTheText) {
  const AllocationProblem p = oneTaskTwoAgents({0, 50, 50}, 0.727, 3.636, 0.947, 7.616);
  const double both = (1 - 0.273 * 0.053) * 50 - 3.636 - 7.616;
  const double second_alone = 0.947 * 50 - 7.616;
  ASSERT_NEAR(both, 38.02455, 1e-9);
  ASSERT_NEAR(second_alone, 39.734, 1e-9);
  const AllocationResult r = MaxSumSolver().solve(p);
  EXPECT_EQ(r.assignment, (Assignment{{1, std::nullopt}, {2, 1}}));
  EXPECT_NEAR(r.objective, second_alone, 1e-9);
  EXPECT_NEAR(evaluateAssignment(p, {{1, 1}, {2, 1}}), both, 1e-9);
}

// t = 1 (0.800 / 0.962, costs 2.89 / 6.56): 41.54 for agent 2 alone beats 40.17 for both.
TEST(MaxSum, PaperTableIAtT1) {
  const AllocationProblem p = oneTaskTwoAgents({0, 50, 50}, 0.800, 2.89, 0.962, 6.56);
  const AllocationResult r = MaxSumSolver().solve(p);
  EXPECT_EQ(r.assignment, (Assignment{{1, std::nullopt}, {2, 1}}));
  EXPECT_NEAR(r.objective, 0.962 * 50 - 6.56, 1e-9);
}

// Every reward shape of the paper with a closed-form answer.
TEST(MaxSum, PaperRewardShapes) {
  // (0,5,5) surveillance: a sure agent is enough, the second only costs.
  EXPECT_EQ(MaxSumSolver().solve(oneTaskTwoAgents({0, 5, 5}, 1.0, 1.0, 1.0, 2.0)).assignment,
            (Assignment{{1, 1}, {2, std::nullopt}}));
  // (0,5,8) sand: the second sure agent adds 3 > its cost 2.
  EXPECT_EQ(MaxSumSolver().solve(oneTaskTwoAgents({0, 5, 8}, 1.0, 1.0, 1.0, 2.0)).assignment,
            (Assignment{{1, 1}, {2, 1}}));
  // (0,0,8) box: one agent alone earns nothing; two sure agents earn 8 - 3.
  AllocationResult box = MaxSumSolver().solve(oneTaskTwoAgents({0, 0, 8}, 1.0, 1.0, 1.0, 2.0));
  EXPECT_EQ(box.assignment, (Assignment{{1, 1}, {2, 1}}));
  EXPECT_NEAR(box.objective, 5.0, 1e-12);
  // (0,0,8) with a 0.5 chance each: 8 * 0.25 = 2 < 3, nobody goes.
  box = MaxSumSolver().solve(oneTaskTwoAgents({0, 0, 8}, 0.5, 1.0, 0.5, 2.0));
  EXPECT_EQ(box.assignment, (Assignment{{1, std::nullopt}, {2, std::nullopt}}));
  EXPECT_DOUBLE_EQ(box.objective, 0.0);
  // (0,10,18) two tasks, two agents, each agent better at a different task: they split.
  AllocationProblem split;
  split.agents = {1, 2};
  split.tasks.push_back({1, {0, 10, 18}, {}, {{1, 0.9, -1.0}, {2, 0.5, -1.0}}});
  split.tasks.push_back({2, {0, 10, 18}, {}, {{1, 0.5, -1.0}, {2, 0.9, -1.0}}});
  EXPECT_EQ(MaxSumSolver().solve(split).assignment, (Assignment{{1, 1}, {2, 2}}));
}

TEST(MaxSum, ArrivedAgentsAreCertainAndFreeToLeave) {
  // Agent 1 already reached task 1's goal (0,50,50): task 1 is earned, so agent 1 takes task 2
  // and agent 2 stays idle rather than pay for task 1.
  AllocationProblem p;
  p.agents = {1, 2};
  p.tasks.push_back({1, {0, 50, 50}, {1}, {{2, 0.9, -3.0}}});
  p.tasks.push_back({2, {0, 10, 18}, {}, {{1, 0.8, -2.0}}});
  const AllocationResult r = MaxSumSolver().solve(p);
  EXPECT_EQ(r.assignment, (Assignment{{1, 2}, {2, std::nullopt}}));
  EXPECT_NEAR(r.objective, 50 + 8 - 2, 1e-12);
}

TEST(MaxSum, SymmetricTiesGiveAConsistentAllocation) {
  // Identical agents: exactly one of them should take the task (the lower id), never both or
  // neither (independent argmax decisions would do that on a tie).
  const AllocationProblem p = oneTaskTwoAgents({0, 50, 50}, 0.9, 5.0, 0.9, 5.0);
  const AllocationResult r = MaxSumSolver().solve(p);
  EXPECT_EQ(r.assignment, (Assignment{{1, 1}, {2, std::nullopt}}));
  // Two identical agents, two identical tasks: a swap tie. One per task, agent 1 on task 1.
  AllocationProblem swap;
  swap.agents = {1, 2};
  for (TaskId k : {1, 2})
    swap.tasks.push_back({k, {0, 5, 5}, {}, {{1, 0.9, -1.0}, {2, 0.9, -1.0}}});
  const AllocationResult s = MaxSumSolver().solve(swap);
  EXPECT_NEAR(s.objective, 2 * (0.9 * 5 - 1.0), 1e-6);
  EXPECT_EQ(s.assignment, (Assignment{{1, 1}, {2, 2}}));
}

TEST(MaxSum, ExactOnRandomTrees) {
  std::mt19937_64 rng(1);
  int instances = 0, agents_total = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    RandomProblemParams params;
    params.num_agents = 2 + trial % 8;
    params.num_tasks = 1 + (trial / 8) % 5;
    params.max_candidates = 2 + trial % 4;
    params.arrived_probability = 0.15;
    const AllocationProblem p = randomTreeProblem(params, rng);
    ASSERT_TRUE(isAcyclic(p));
    MaxSumParams msp;
    msp.anytime = trial % 2 == 0;  // exact with and without the anytime choice
    const AllocationResult r = MaxSumSolver(msp).solve(p);
    const test::BruteForceResult truth = test::bruteForce(p);
    ASSERT_EQ(r.status, AllocationStatus::Converged) << "trial " << trial;
    // The tie-break terms can cost at most 4 tie_break per agent.
    ASSERT_NEAR(r.objective, truth.optimum, 4e-7 * params.num_agents + 1e-9)
        << "trial " << trial << "\n";
    // On a tree synchronous max-sum is stationary after at most diameter + 1 iterations.
    EXPECT_LE(r.iterations, params.num_agents + params.num_tasks + 2);
    ++instances;
    agents_total += params.num_agents;
  }
  EXPECT_EQ(instances, 1500);
  RecordProperty("tree_instances", instances);
}

TEST(MaxSum, DampedIsStillExactOnTrees) {
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 300; ++trial) {
    RandomProblemParams params;
    params.num_agents = 3 + trial % 6;
    params.num_tasks = 2 + trial % 3;
    const AllocationProblem p = randomTreeProblem(params, rng);
    MaxSumParams msp;
    msp.damping = 0.5;
    msp.max_iterations = 200;
    const AllocationResult r = MaxSumSolver(msp).solve(p);
    EXPECT_EQ(r.status, AllocationStatus::Converged);
    EXPECT_NEAR(r.objective, test::bruteForce(p).optimum, 4e-7 * params.num_agents + 1e-9);
  }
}

TEST(MaxSum, IterationLimitAndAnytime) {
  std::mt19937_64 rng(5);
  RandomProblemParams params;
  params.num_agents = 10;
  params.num_tasks = 6;
  params.min_candidates = 3;
  params.max_candidates = 5;
  const AllocationProblem p = randomCyclicProblem(params, rng);
  MaxSumParams one;
  one.max_iterations = 1;
  const AllocationResult r = MaxSumSolver(one).solve(p);
  EXPECT_EQ(r.iterations, 1);
  EXPECT_EQ(r.status, AllocationStatus::IterationLimit);
  EXPECT_FALSE(r.converged());
  // Anytime never returns worse than the last decision of the same run.
  int better = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const AllocationProblem q = randomCyclicProblem(params, rng);
    MaxSumParams last;
    last.anytime = false;
    const double with = MaxSumSolver().solve(q).objective;
    const double without = MaxSumSolver(last).solve(q).objective;
    EXPECT_GE(with, without - 1e-9);
    better += with > without + 1e-9;
  }
  RecordProperty("anytime_better_of_200", better);
}

TEST(MaxSum, DeterministicAndIndependentOfInputOrder) {
  std::mt19937_64 rng(8);
  RandomProblemParams params;
  params.num_agents = 8;
  params.num_tasks = 5;
  params.max_candidates = 4;
  AllocationProblem p = randomCyclicProblem(params, rng);
  const AllocationResult a = MaxSumSolver().solve(p);
  std::reverse(p.agents.begin(), p.agents.end());
  std::reverse(p.tasks.begin(), p.tasks.end());
  for (AllocationTask& t : p.tasks) std::reverse(t.candidates.begin(), t.candidates.end());
  const AllocationResult b = MaxSumSolver().solve(p);
  EXPECT_EQ(a.assignment, b.assignment);
  EXPECT_EQ(a.objective, b.objective);  // bit-identical
  EXPECT_EQ(a.iterations, b.iterations);
}

TEST(MaxSum, EdgeCasesAndBadParameters) {
  AllocationProblem empty;
  EXPECT_TRUE(MaxSumSolver().solve(empty).assignment.empty());
  AllocationProblem idle;
  idle.agents = {3};
  idle.tasks.push_back({1, {2.0}, {}, {}});
  const AllocationResult r = MaxSumSolver().solve(idle);
  EXPECT_EQ(r.assignment, (Assignment{{3, std::nullopt}}));
  EXPECT_DOUBLE_EQ(r.objective, 2.0);
  EXPECT_EQ(r.status, AllocationStatus::Converged);
  MaxSumParams bad;
  bad.max_iterations = 0;
  EXPECT_THROW(MaxSumSolver{bad}, std::invalid_argument);
  bad = {};
  bad.damping = 1.0;
  EXPECT_THROW(MaxSumSolver{bad}, std::invalid_argument);
  bad = {};
  bad.tolerance = -1;
  EXPECT_THROW(MaxSumSolver{bad}, std::invalid_argument);
}

}  // namespace
}  // namespace dtpp
