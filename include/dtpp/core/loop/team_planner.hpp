#pragma once
// One planning step of the paper's Algorithm "multi-robot system planning" for the whole team:
// Task_allocation (max-sum or a reference solver over the factor graph), Obtain_partition, then
// Policy for isolated robots and Loc_res for components of adjacent robots. Deterministic: the
// same inputs give the same decisions on every robot of a decentralized team.

#include <map>
#include <optional>
#include <vector>

#include "dtpp/core/allocation/allocation_problem.hpp"
#include "dtpp/core/allocation/allocation_result.hpp"
#include "dtpp/core/allocation/candidate_pruning.hpp"
#include "dtpp/core/allocation/max_sum_solver.hpp"
#include "dtpp/core/local/local_resolver.hpp"
#include "dtpp/core/loop/task_book.hpp"

namespace dtpp {

enum class AllocatorKind { kMaxSum, kBoundedMaxSum, kExact, kGreedy };
/// "maxsum", "bounded", "exact", "greedy"; parse returns nullopt for anything else.
const char* toString(AllocatorKind kind);
std::optional<AllocatorKind> parseAllocatorKind(const std::string& name);

struct TeamPlannerOptions {
  AllocatorKind allocator = AllocatorKind::kMaxSum;
  bool local_resolution = true;  ///< false: every robot follows its policy (comparison runs)
  MaxSumParams max_sum;
  PruningParams pruning;
  LocalResolutionOptions local;
};

/// TeamPlannerOptions from a scenario's planner section.
TeamPlannerOptions plannerOptions(const PlannerParams& planner);

/// What one robot does this step.
struct RobotDecision {
  AgentId id = 0;
  std::optional<TaskId> commitment;  ///< m^i; nullopt = the paper's empty set (idle)
  ActionId action = 0;
};

/// How local resolution went in one step (or summed over steps): components of Obtain_partition by
/// size, and of the Loc_res calls (components of two or more robots) those whose plan is the
/// prioritized fallback's and those whose exact search stopped at the node budget.
struct LocalResolutionCounts {
  std::map<int, int> component_sizes;  ///< robots per component -> components
  int calls = 0;
  int fallback_plans = 0;    ///< stats.used_fallback_plan
  int budget_exhausted = 0;  ///< status == kBudgetExhausted
  void add(const LocalResolutionCounts& other);
};

struct StepPlan {
  std::vector<RobotDecision> robots;  ///< by robot id
  AllocationProblem problem;          ///< after candidate pruning
  AllocationResult allocation;
  std::vector<std::vector<AgentId>> components;   ///< Obtain_partition, robot ids
  std::map<TaskId, double> task_expected_reward;  ///< F_k at the chosen assignment
  double expected_pure_reward = 0.0;              ///< sum_k F_k
  int local_resolution_calls = 0;
  LocalResolutionCounts local;
};

class TeamPlanner {
 public:
  /// `planning_model` (the grid MOMDP with the planning move failure) must outlive the planner.
  TeamPlanner(const Momdp& planning_model, const GridWorld& world, TeamPlannerOptions options);

  /// The allocation problem at t: per task alive at t (t0 <= t < tf), the arrived candidates as
  /// certain arrivals and every other candidate with its V_G and V_J at (tf - t, s, b); pruned.
  AllocationProblem allocationProblem(Time t, const std::map<AgentId, Cell>& cells, const Belief& b,
                                      const std::map<TaskId, ActiveTask>& tasks) const;
  /// Solves the problem with the configured allocator.
  AllocationResult allocate(const AllocationProblem& problem) const;
  /// Actions given an assignment: partition, policies, local resolution.
  std::vector<RobotDecision> act(Time t, const std::map<AgentId, Cell>& cells, const Belief& b,
                                 const std::map<TaskId, ActiveTask>& tasks,
                                 const Assignment& assignment,
                                 std::vector<std::vector<AgentId>>* components = nullptr,
                                 int* local_calls = nullptr,
                                 LocalResolutionCounts* counts = nullptr) const;
  /// Loc_res for one component (robot ids, ascending, at least two): the joint first action,
  /// index-aligned with `members`. What a component's host computes and shares.
  std::vector<ActionId> resolveComponent(Time t, const std::map<AgentId, Cell>& cells,
                                         const Belief& b, const std::map<TaskId, ActiveTask>& tasks,
                                         const Assignment& assignment,
                                         const std::vector<AgentId>& members,
                                         LocalResolutionCounts* counts = nullptr) const;
  /// The policy action of one robot for its commitment (IDLE when uncommitted).
  ActionId policyAction(Time t, const Cell& cell, const Belief& b,
                        const std::map<TaskId, ActiveTask>& tasks,
                        const std::optional<TaskId>& commitment) const;
  /// The whole step.
  StepPlan plan(Time t, const std::map<AgentId, Cell>& cells, const Belief& b,
                const std::map<TaskId, ActiveTask>& tasks) const;

  const TeamPlannerOptions& options() const { return options_; }
  const LocalResolver& resolver() const { return resolver_; }

 private:
  const Momdp& model_;
  const GridWorld& world_;
  TeamPlannerOptions options_;
  LocalResolver resolver_;
};

/// F_k of one task for the committed agents of an assignment (certain arrivals included).
double taskExpectedReward(const AllocationTask& task, const Assignment& assignment);

}  // namespace dtpp
