#pragma once
// Seeded random allocation problems for tests and benchmarks. Rewards are drawn from the paper's
// shapes (0,5,5), (0,5,8), (0,0,8), (0,50,50), (0,10,18); reach probabilities uniform in
// [0.05, 1]; expected costs uniform in [0, 0.4 max r]. Uniform numbers are made from the raw
// 64-bit output of the generator, so the problems are identical on every platform.

#include <random>
#include <vector>

#include "dtpp/core/allocation/allocation_problem.hpp"

namespace dtpp {

/// The paper's example reward vectors (Section II and Section V).
const std::vector<std::vector<double>>& paperRewardShapes();

struct RandomProblemParams {
  int num_agents = 6;
  int num_tasks = 3;
  int min_candidates = 1;            ///< Cyclic: smallest |J_k|.
  int max_candidates = 4;            ///< Cap on |J_k| (all generators).
  double arrived_probability = 0.1;  ///< Per task: chance that one non-candidate agent arrived.
};

/// A factor graph that is a forest: nodes join one at a time, each linked to one earlier node of
/// the other kind (agent ids 1..N, task ids 1..K). Always acyclic.
AllocationProblem randomTreeProblem(const RandomProblemParams& params, std::mt19937_64& rng);

/// Each task takes a uniform random candidate set of size in [min, max]; redrawn until the graph
/// has a cycle (throws std::invalid_argument if 1000 draws have none).
AllocationProblem randomCyclicProblem(const RandomProblemParams& params, std::mt19937_64& rng);

/// Agents and tasks uniform in a square with side sqrt(N) (distance unit = one grid step);
/// each task's candidates are its max_candidates nearest agents, with reach probability
/// max(0.05, 1 - d / (2 + 6 u)) (u uniform) and expected cost d (1 per step).
AllocationProblem randomGeometricProblem(const RandomProblemParams& params, std::mt19937_64& rng);

/// Uniform in [0, 1) from 53 random bits.
double uniform01(std::mt19937_64& rng);
/// Uniform integer in [0, n) (n >= 1), by rejection (no modulo bias).
int uniformIndex(std::mt19937_64& rng, int n);

}  // namespace dtpp
