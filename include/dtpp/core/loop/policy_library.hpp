#pragma once
// Synthesized policies, shared by every task with the same goal set (paper: one MOMDP policy per
// task; a policy indexed by steps to go serves every task with that goal and a horizon up to its
// own). Policies are synthesized from the scenario prior with belief points reachable from every
// state, so a policy does not depend on when or in which order it was requested: every robot of a
// decentralized team builds the same library.

#include <map>
#include <tuple>
#include <vector>

#include "dtpp/core/scenario.hpp"
#include "dtpp/core/synthesis.hpp"

namespace dtpp {

class PolicyLibrary {
 public:
  /// `planning_model` must outlive the library.
  PolicyLibrary(const Momdp& planning_model, const GridWorld& world, SynthesisOptions options);

  /// Policy for `goal` covering at least `horizon` steps to go. A request with a longer horizon
  /// than the stored policy synthesizes a new one (levels up to the old horizon are identical).
  TaskPolicyPtr policy(const std::vector<Cell>& goal, int horizon);
  /// Policy of `task` (its goal cells, goal candidates and secondary objective) covering at least
  /// its horizon; a task with certain goals and the library's objective shares policy(goal, h).
  TaskPolicyPtr policy(const TaskSpec& task);

  int synthesized() const { return synthesized_; }
  double synthesisSeconds() const { return synthesis_seconds_; }

 private:
  const Momdp& model_;
  const GridWorld& world_;
  SynthesisOptions options_;
  Belief prior_;
  std::map<std::vector<Cell>, TaskPolicyPtr> cache_;
  /// Tasks with goal candidates or another objective: (goal cells, candidates, objective).
  std::map<std::tuple<std::vector<Cell>, std::vector<int>, int>, TaskPolicyPtr> task_cache_;
  int synthesized_ = 0;
  double synthesis_seconds_ = 0.0;
};

}  // namespace dtpp
