#pragma once
// The factor graph of eq. (task_assignment): one variable m^i per agent, one factor F_k per task,
// an edge (i, k) for every candidate i of J_k. Holds the problem in canonical form, dense indices
// and the factor tables, and builds the max-sum nodes; every solver works on it.

#include <cstdint>
#include <vector>

#include "dtpp/core/allocation/allocation_problem.hpp"
#include "dtpp/core/allocation/factor_node.hpp"
#include "dtpp/core/allocation/factor_table.hpp"
#include "dtpp/core/allocation/variable_node.hpp"

namespace dtpp {

/// Unary tie-breaking preference u_i(k) for agent rank a and task rank k (0-based, scaled to
/// [0, 1) by num_agents and num_tasks): -epsilon (1 + k + a - k a). Committing is slightly worse
/// than staying idle at equal value, lower task ids are preferred, then lower agent ids; the
/// negative k a term also orders swaps (agents a < b on tasks k < l prefer a->k, b->l over
/// a->l, b->k), so symmetric problems get a unique optimum. epsilon <= |u| < 2 epsilon.
double tieBreakPreference(int agent_rank, int num_agents, int task_rank, int num_tasks,
                          double epsilon);

class FactorGraph {
 public:
  /// Validates (validateProblem with source "allocation problem"), sorts and builds the tables
  /// (FactorTable::fromTask). Throws InputError or std::invalid_argument (|J_k| too large).
  explicit FactorGraph(const AllocationProblem& problem);
  /// Same structure with caller-provided tables (one per task, in the canonical task order, with
  /// candidates equal to that task's candidates). Used by bounded max-sum for the cut factors.
  FactorGraph(const AllocationProblem& problem, std::vector<FactorTable> tables);

  const AllocationProblem& problem() const { return problem_; }  ///< Canonical form.
  int numAgents() const { return static_cast<int>(problem_.agents.size()); }
  int numTasks() const { return static_cast<int>(problem_.tasks.size()); }
  int numEdges() const { return num_edges_; }
  AgentId agentId(int a) const { return problem_.agents[a]; }
  TaskId taskId(int k) const { return problem_.tasks[k].id; }
  int agentIndex(AgentId id) const;  ///< -1 if unknown.
  int taskIndex(TaskId id) const;    ///< -1 if unknown.
  /// Agent indices of J_k (ascending; position = bit in the table).
  const std::vector<int>& candidatesOf(int k) const { return candidates_[k]; }
  /// Per agent: (task index, bit of the agent in that task's table), ascending by task.
  struct Membership {
    int task;
    int bit;
  };
  const std::vector<Membership>& tasksOf(int a) const { return memberships_[a]; }
  const FactorTable& table(int k) const { return tables_[k]; }
  bool isAcyclic() const;

  /// Choice vector: per agent index, the chosen task index or -1 (none).
  using Choice = std::vector<int>;
  /// sum_k table_k(mask of agents choosing k). Throws std::invalid_argument if an agent chose a
  /// task it is not a candidate for.
  double value(const Choice& choice) const;
  Assignment toAssignment(const Choice& choice) const;

  /// Variable node of agent index a with tieBreakPreference(epsilon) as unary preferences.
  VariableNode makeVariableNode(int a, double damping, double tie_break_epsilon) const;
  /// Factor node of task index k.
  FactorNode makeFactorNode(int k, double damping) const;

 private:
  AllocationProblem problem_;
  std::vector<FactorTable> tables_;
  std::vector<std::vector<int>> candidates_;
  std::vector<std::vector<Membership>> memberships_;
  int num_edges_ = 0;

  void index();
};

}  // namespace dtpp
