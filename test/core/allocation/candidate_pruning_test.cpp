#include "dtpp/core/allocation/candidate_pruning.hpp"

#include <gtest/gtest.h>

#include <random>

#include "dtpp/core/allocation/exact_solver.hpp"
#include "dtpp/core/allocation/random_problem.hpp"

namespace dtpp {
namespace {

std::vector<AgentId> candidateIds(const AllocationTask& t) {
  std::vector<AgentId> ids;
  for (const AllocationCandidate& c : t.candidates) ids.push_back(c.agent);
  return ids;
}

TEST(CandidatePruning, ThresholdArrivedAndCap) {
  AllocationProblem p;
  p.agents = {1, 2, 3, 4, 5, 6};
  // Unsorted on purpose: the output is canonical.
  p.tasks.push_back({2,
                     {0, 10, 18},
                     {6},
                     {{5, 0.9, -1.0},
                      {1, 0.0, 0.0},      // V_G = 0: never a candidate at threshold 0
                      {6, 1.0, 0.0},      // already arrived
                      {2, 0.5, -1.0},     // score 0.5 * 8 - 1 = 3
                      {3, 0.5, -1.0},     // same score as 2: higher id loses
                      {4, 0.6, -3.0}}});  // score 4.8 - 3 = 1.8
  PruningParams params;
  params.max_candidates = 2;
  PruningStats stats;
  const AllocationProblem out = pruneCandidates(p, params, &stats);
  ASSERT_EQ(out.tasks.size(), 1u);
  // Scores: 5: 0.9 * (18 - 10) - 1 = 6.2; 2 and 3: 3; 4: 1.8. Keep 5 and 2.
  EXPECT_EQ(candidateIds(out.tasks[0]), (std::vector<AgentId>{2, 5}));
  EXPECT_EQ(stats.below_threshold, 1);
  EXPECT_EQ(stats.already_arrived, 1);
  EXPECT_EQ(stats.over_cap, 2);
  params.max_candidates = 0;
  params.min_reach = 0.55;
  // Threshold 0.55, no cap: 5 (0.9) and 4 (0.6) stay; 6 arrived, 1, 2, 3 are below.
  EXPECT_EQ(candidateIds(pruneCandidates(p, params).tasks[0]), (std::vector<AgentId>{4, 5}));
}

TEST(CandidatePruning, DefaultThresholdNeverLowersTheOptimum) {
  // Agents with V_G = 0 only cost (V_J <= 0): dropping them is lossless.
  std::mt19937_64 rng(51);
  for (int trial = 0; trial < 200; ++trial) {
    RandomProblemParams params;
    params.num_agents = 3 + trial % 5;
    params.num_tasks = 2 + trial % 3;
    AllocationProblem p = randomCyclicProblem(params, rng);
    for (AllocationTask& t : p.tasks)
      for (AllocationCandidate& c : t.candidates)
        if (uniform01(rng) < 0.3) c.reach_probability = 0.0;
    PruningParams no_cap;
    no_cap.max_candidates = 0;
    const AllocationProblem pruned = pruneCandidates(p, no_cap);
    EXPECT_NEAR(ExactSolver().solve(pruned).objective, ExactSolver().solve(p).objective, 1e-9);
  }
}

}  // namespace
}  // namespace dtpp
