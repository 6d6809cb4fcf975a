#pragma once
// A multi-robot task (G, J, t0, tf, R) in the homogeneous form of the paper (Section II
// "Multi-robot tasks"): the reward depends only on how many candidates reach G in [t0, tf].

#include <vector>

#include "dtpp/core/grid_world.hpp"
#include "dtpp/core/types.hpp"

namespace dtpp {

struct TaskSpec {
  TaskId id = 0;
  std::vector<Cell> goal;  ///< Certain goal cells (in G in every environment).
  /// Uncertain goal candidates (indices into GridWorld::goalCandidate): (cell, e) is in G when
  /// candidate j is a real goal in e. `goal` may be empty when there are candidates.
  std::vector<int> goal_candidates;
  Time t0 = 0;                      ///< First step at which the task exists.
  Time tf = 0;                      ///< Deadline: the reward is collected at tf.
  std::vector<double> reward;       ///< [r_0, r_1, ...]: reward for 0, 1, ... arrivals.
  std::vector<AgentId> candidates;  ///< Candidate set J; empty means every agent.
  /// What V_J counts (moves, or steps before arrival).
  SecondaryObjective secondary = SecondaryObjective::kMoves;

  /// Horizon of the task's policy: tf - t0 actions.
  int horizon() const { return tf - t0; }
  bool activeAt(Time t) const { return t >= t0 && t <= tf; }
  bool isCandidate(AgentId a) const;
};

}  // namespace dtpp
