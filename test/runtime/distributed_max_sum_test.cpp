#include "dtpp/runtime/distributed_max_sum.hpp"

#include <gtest/gtest.h>

#include <random>
#include <thread>

#include "dtpp/core/allocation/random_problem.hpp"
#include "rendezvous.hpp"

namespace dtpp {
namespace {

// Every robot in its own thread, rounds delivered all-to-all: the result must equal the
// in-process solver's bit for bit, on every robot.
void expectSameAsSolver(const AllocationProblem& problem, const MaxSumParams& params) {
  const FactorGraph graph(problem);
  const AllocationResult reference = MaxSumSolver(params).solve(graph);
  test::Rendezvous<AgentId, MaxSumRound> rv(problem.agents.size());
  std::map<AgentId, AllocationResult> results;
  std::mutex m;
  std::vector<std::thread> threads;
  for (AgentId id : problem.agents)
    threads.emplace_back([&, id] {
      int round = 0;
      const AllocationResult r = runDistributedMaxSum(
          graph, id, params,
          [&](const MaxSumRound& mine) { return rv.exchange(round++, id, mine); });
      std::lock_guard<std::mutex> lock(m);
      results[id] = r;
    });
  for (auto& t : threads) t.join();
  for (const auto& [id, r] : results) {
    EXPECT_EQ(r.assignment, reference.assignment) << "robot " << id;
    EXPECT_EQ(r.objective, reference.objective) << "robot " << id;  // bit-identical
    EXPECT_EQ(r.iterations, reference.iterations) << "robot " << id;
    EXPECT_EQ(r.best_iteration, reference.best_iteration) << "robot " << id;
    EXPECT_EQ(r.status, reference.status) << "robot " << id;
  }
}

TEST(DistributedMaxSum, ReproducesTheSolverOnRandomProblems) {
  std::mt19937_64 rng(21);
  RandomProblemParams p;
  for (int trial = 0; trial < 60; ++trial) {
    p.num_agents = 3 + trial % 6;
    p.num_tasks = 2 + trial % 4;
    p.min_candidates = 2;
    MaxSumParams params;
    params.damping = (trial % 3 == 0) ? 0.5 : 0.0;
    params.max_iterations = 5 + trial % 30;
    // Cyclic graphs (max-sum may oscillate: the anytime rule must still agree) and trees.
    expectSameAsSolver(trial % 2 ? randomCyclicProblem(p, rng) : randomTreeProblem(p, rng), params);
  }
}

TEST(DistributedMaxSum, FactorsAreHostedByTheirLowestIdCandidate) {
  AllocationProblem problem;
  problem.agents = {3, 5, 9};
  problem.tasks = {{1, {0, 10}, {}, {{5, 0.5, -1.0}, {9, 0.9, -2.0}}}, {2, {0, 10}, {}, {}}};
  const FactorGraph graph(problem);
  EXPECT_EQ(factorHost(graph, graph.taskIndex(1)), 5);
  EXPECT_EQ(factorHost(graph, graph.taskIndex(2)), std::nullopt);
  expectSameAsSolver(problem, MaxSumParams{});
}

}  // namespace
}  // namespace dtpp
