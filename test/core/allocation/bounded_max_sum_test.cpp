// BoundedMaxSumSolver: exact with a tight bound on trees, a bound that holds on cyclic graphs,
// the right number of cut edges, and the cut factors' definition.
#include "dtpp/core/allocation/bounded_max_sum.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <random>

#include "brute_force.hpp"
#include "dtpp/core/allocation/random_problem.hpp"

namespace dtpp {
namespace {

int components(const AllocationProblem& p) {
  // Nodes: agents + tasks; count connected components by union-find.
  std::map<AgentId, int> index;
  for (AgentId a : p.agents) index.emplace(a, static_cast<int>(index.size()));
  std::vector<int> parent(p.agents.size() + p.tasks.size());
  for (size_t i = 0; i < parent.size(); ++i) parent[i] = static_cast<int>(i);
  std::function<int(int)> find = [&](int x) {
    return parent[x] == x ? x : parent[x] = find(parent[x]);
  };
  for (size_t k = 0; k < p.tasks.size(); ++k)
    for (const AllocationCandidate& c : p.tasks[k].candidates)
      parent[find(index[c.agent])] = find(static_cast<int>(p.agents.size() + k));
  int count = 0;
  for (size_t i = 0; i < parent.size(); ++i)
    count += find(static_cast<int>(i)) == static_cast<int>(i);
  return count;
}

TEST(BoundedMaxSum, OnTreesNothingIsCutAndTheBoundIsTight) {
  std::mt19937_64 rng(41);
  for (int trial = 0; trial < 300; ++trial) {
    RandomProblemParams params;
    params.num_agents = 2 + trial % 7;
    params.num_tasks = 1 + trial % 4;
    const AllocationProblem p = randomTreeProblem(params, rng);
    const BoundedMaxSumResult r = BoundedMaxSumSolver().solve(p);
    const double optimum = test::bruteForce(p).optimum;
    EXPECT_TRUE(r.removed_edges.empty());
    EXPECT_DOUBLE_EQ(r.removed_weight, 0.0);
    EXPECT_NEAR(r.allocation.objective, optimum, 2e-7 * params.num_agents + 1e-9);
    ASSERT_TRUE(r.allocation.upper_bound.has_value());
    EXPECT_GE(*r.allocation.upper_bound, optimum - 1e-9);
    EXPECT_LE(*r.allocation.upper_bound, optimum + 4e-7 * params.num_agents + 1e-9);
  }
}

TEST(BoundedMaxSum, PaperFactorGraphExample) {
  // Paper Fig. "factor graph of 4 robot agents and 3 tasks": J1 = {1, 4}, J2 = {1, 2},
  // J3 = {1, 3, 4}. 7 edges, 7 nodes, one component: exactly one edge is cut.
  AllocationProblem p;
  p.agents = {1, 2, 3, 4};
  p.tasks.push_back({1, {0, 5, 5}, {}, {{1, 0.8, -1.0}, {4, 0.6, -0.5}}});
  p.tasks.push_back({2, {0, 10, 18}, {}, {{1, 0.7, -2.0}, {2, 0.9, -1.0}}});
  p.tasks.push_back({3, {0, 0, 8}, {}, {{1, 0.9, -1.0}, {3, 0.9, -1.0}, {4, 0.8, -1.5}}});
  ASSERT_FALSE(isAcyclic(p));
  const BoundedMaxSumResult r = BoundedMaxSumSolver().solve(p);
  ASSERT_EQ(r.removed_edges.size(), 1u);
  const double optimum = test::bruteForce(p).optimum;
  EXPECT_LE(r.allocation.objective, optimum + 1e-9);
  EXPECT_GE(*r.allocation.upper_bound, optimum - 1e-9);
  EXPECT_GE(r.approximationRatio(), 1.0);
  EXPECT_GE(r.allocation.objective, r.tree_value - 1e-9);  // F >= F~ pointwise
}

TEST(BoundedMaxSum, BoundHoldsAndCutsCloseEveryCycle) {
  std::mt19937_64 rng(42);
  for (int trial = 0; trial < 400; ++trial) {
    RandomProblemParams params;
    params.num_agents = 3 + trial % 6;
    params.num_tasks = 2 + trial % 4;
    params.min_candidates = 2;
    params.max_candidates = 4;
    const AllocationProblem p = randomCyclicProblem(params, rng);
    const BoundedMaxSumResult r = BoundedMaxSumSolver().solve(p);
    int edges = 0;
    for (const AllocationTask& t : p.tasks) edges += static_cast<int>(t.candidates.size());
    const int nodes = static_cast<int>(p.agents.size() + p.tasks.size());
    EXPECT_EQ(static_cast<int>(r.removed_edges.size()), edges - (nodes - components(p)));
    const double optimum = test::bruteForce(p).optimum;
    EXPECT_LE(r.allocation.objective, optimum + 1e-9);
    EXPECT_GE(*r.allocation.upper_bound, optimum - 1e-9) << "trial " << trial;
    EXPECT_GE(r.allocation.objective, r.tree_value - 1e-9);
    EXPECT_EQ(r.allocation.status, AllocationStatus::Converged);
  }
}

TEST(BoundedMaxSum, RejectsZeroTieBreak) {
  BoundedMaxSumParams params;
  params.tie_break = 0.0;
  EXPECT_THROW(BoundedMaxSumSolver{params}, std::invalid_argument);
}

}  // namespace
}  // namespace dtpp
