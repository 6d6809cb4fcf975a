// GreedySolver: hand-computed cases and an independent re-implementation on expectedPureReward.
#include "dtpp/core/allocation/greedy_solver.hpp"

#include <gtest/gtest.h>

#include <random>

#include "dtpp/core/allocation/random_problem.hpp"

namespace dtpp {
namespace {

TEST(GreedySolver, PaperTableIAtT0CommitsBoth) {
  // Agent 1 first: 0.727 * 50 - 3.636 = 32.714 > 0. Agent 2 then adds 38.025 - 32.714 > 0.
  // Greedy reproduces the paper's text (both commit), which is not the optimum (39.734).
  AllocationProblem p;
  p.agents = {1, 2};
  p.tasks.push_back({1, {0, 50, 50}, {}, {{1, 0.727, -3.636}, {2, 0.947, -7.616}}});
  const AllocationResult r = GreedySolver().solve(p);
  EXPECT_EQ(r.assignment, (Assignment{{1, 1}, {2, 1}}));
  EXPECT_NEAR(r.objective, (1 - 0.273 * 0.053) * 50 - 11.252, 1e-9);
  EXPECT_EQ(r.status, AllocationStatus::Heuristic);
}

TEST(GreedySolver, MatchesAReferenceImplementation) {
  std::mt19937_64 rng(31);
  for (int trial = 0; trial < 300; ++trial) {
    RandomProblemParams params;
    params.num_agents = 2 + trial % 10;
    params.num_tasks = 1 + trial % 6;
    params.max_candidates = 1 + trial % 5;
    const AllocationProblem p = randomGeometricProblem(params, rng);
    Assignment reference;
    for (AgentId agent : p.agents) {
      double base = evaluateAssignment(p, reference), best_gain = 0.0;
      std::optional<TaskId> best;
      for (const AllocationTask& t : p.tasks)
        for (const AllocationCandidate& c : t.candidates)
          if (c.agent == agent) {
            Assignment trial_assignment = reference;
            trial_assignment[agent] = t.id;
            const double gain = evaluateAssignment(p, trial_assignment) - base;
            if (gain > best_gain + 1e-12) {
              best_gain = gain;
              best = t.id;
            }
          }
      reference[agent] = best;
    }
    const AllocationResult r = GreedySolver().solve(p);
    EXPECT_EQ(r.assignment, reference) << "trial " << trial;
  }
}

}  // namespace
}  // namespace dtpp
