#pragma once
// Local conflict resolution for one connected component of adjacent robots (paper Section IV,
// problem loc_res and Algorithm 3 "Forward DP for local resolution").
//
// Problem. For robots i of the component with current states s^i, a joint open-loop action
// sequence a_{0..T-1} is chosen to maximize
//   sum_i E[ sum_{k<T} -J(s^i_k, a^i_k, .) + V^i_J(h^i - D^i, s^i_{D^i}, b) + dR^i V^i_G(..) ],
// where successors are drawn from sum_e T_s(s, a, e, .) b(e) with the belief b held fixed over
// the horizon, robots evolve independently under that planning distribution, h^i is the robot's
// steps to go and D^i = min(T, h^i) (a task whose deadline falls inside the horizon is scored at
// its deadline, the paper's t + T otherwise). Robots without a task have no terminal reward, so
// they move only to make room.
//
// Constraint (stronger than the paper's). For every step k and every pair i != j:
//   * no state is possible for both at k + 1 (vertex collision), and
//   * no x != y with x -> y possible for i and y -> x possible for j in step k (swap),
// where "possible" means some combination of outcomes with T_s > 0 under environments with
// b(e) > 0 (or any e, see LocalResolutionOptions). Because the planning distribution gives every
// robot its own environment and every failure outcome, this excludes both kinds of collision with
// probability one under any execution model whose outcomes are among the model's, including
// deterministic execution and failed moves.
//
// Search (exact). The forward tree holds the joint state distribution of the component per node
// (a tuple of per-robot distributions, each robot's distributions being merged when equal), is
// expanded with every joint action robot by robot, trims nodes with a possible collision and
// nodes dominated by another node with the same joint distribution at the same depth, and adds
// the terminal reward at the leaves, exactly as Algorithm 3. On top of that, branches whose
// admissible bound (sum of every robot's best value ignoring the others) cannot beat the best
// plan found are cut, which keeps the result exact. Ties: among plans within tie_tolerance of the
// optimum, the lexicographically smallest joint sequence wins, ordered by step, then by robot id,
// then by ActionId.
//
// First-step recourse (option, on by default; off = exactly the paper's Algorithm 3). An open-loop
// plan cannot say "enter the cell once its occupant has left": under move failures the occupant may
// still be there with positive probability at every later step, so no open-loop plan ever enters a
// cell that is occupied now, and a robot at its goal never makes room (paper, Segway scenario).
// With first_step_recourse the first joint action a_0 is valued as
//   V(a_0) = E[step-0 reward] + sum_o P(o | a_0) W(o),
// where W(o) is the open-loop optimum above over the remaining T - 1 steps from the realized
// joint state o (belief still held fixed). V(a_0) is at least the open-loop value of every plan
// starting with a_0; the first action is the lexicographically first within tie_tolerance of
// the best V, and it is only taken when it is at least the open-loop optimum (up to the
// tolerance) and at least all-IDLE. Safety is unchanged: a_0 is checked as above, and each W(o)
// is the same constrained problem.
//
// Bounded work. The search counts its steps (one per tried robot action) and stops at
// node_budget. A prioritized fallback always runs first: starting from all-IDLE, robots in
// priority order repeatedly take their best collision-free sequence given the others' plans
// (never lowering the team value). The returned plan is therefore collision-free, never worse
// than all-IDLE, and optimal whenever status == kOptimal or kOptimalUnordered (recourse: every
// W(o) solved exactly as well).

#include <vector>

#include "dtpp/core/belief.hpp"
#include "dtpp/core/local/adjacency.hpp"
#include "dtpp/core/momdp.hpp"
#include "dtpp/core/task_policy.hpp"
#include "dtpp/core/types.hpp"

namespace dtpp {

/// One robot of a component.
struct LocalRobot {
  AgentId id = 0;             ///< Unique within the component; fixes the tie-breaking order.
  StateId state = 0;          ///< Current state s^i_t.
  TaskPolicyPtr policy;       ///< Policy of the committed task; null when committed to none.
  int steps_to_go = 0;        ///< tf - t of the committed task, in [0, policy->horizon()].
  double delta_reward = 0.0;  ///< dR^i (see localDeltaReward); ignored without a policy.
};

struct LocalResolutionOptions {
  int lookahead = 3;  ///< Horizon T of the forward DP, in steps, in [1, 6].
  /// Cap on the exact search's steps (one per robot action tried); 0 runs the fallback only.
  long node_budget = 200000;
  /// Plans whose values differ by at most tie_tolerance * max(1, |optimum|) count as ties.
  double tie_tolerance = 1e-9;
  /// Exclude collisions under every environment, not only those with b(e) > 0 (robust to a
  /// belief that wrongly rules out the true environment).
  bool collisions_under_all_envs = false;
  /// Most improvement passes of the prioritized fallback (each pass visits every robot once).
  int fallback_passes = 4;
  /// Value the first joint action with re-planning after its outcome (see the file comment).
  /// Needed for the make-room manoeuvre when the model has move failures; two to three times
  /// the work.
  /// false solves exactly the paper's open-loop problem (Algorithm 3).
  bool first_step_recourse = true;
};

enum class LocalResolutionStatus {
  kOptimal,           ///< Exact optimum with the lexicographic tie-break.
  kOptimalUnordered,  ///< Exact optimum; the tie-break search ran out of budget.
  /// The exact search (or, with recourse, a re-plan) stopped at node_budget: best plan found
  /// (>= fallback >= IDLE; >= the open-loop optimum when stats.open_loop_optimal).
  kBudgetExhausted,
};

struct LocalResolutionStats {
  long search_steps = 0;     ///< Robot actions tried by the exact search (budgeted).
  long joint_nodes = 0;      ///< Joint nodes expanded (complete joint actions at depth >= 1).
  long fallback_steps = 0;   ///< Robot actions tried by the fallback (not budgeted, bounded).
  int robot_tree_nodes = 0;  ///< Distinct per-robot distributions, all robots and depths.
  bool used_fallback_plan = false;  ///< The returned plan is the fallback's (no better found).
  bool open_loop_optimal = false;   ///< The open-loop problem was solved exactly.
  bool used_recourse = false;       ///< The first action comes from the recourse search.
  long recourse_outcomes = 0;       ///< Realized joint states re-planned from (recourse only).
};

struct LocalResolutionResult {
  /// First joint action, actions[i] for robots[i] of the input (receding horizon).
  std::vector<ActionId> actions;
  /// The whole plan: plan[k][i] is robots[i]'s action at step k, k < lookahead. With recourse,
  /// the steps after the first are the re-plan for the likeliest outcome of the first step.
  std::vector<std::vector<ActionId>> plan;
  double value = 0.0;       ///< Objective of the returned plan (reward units).
  double idle_value = 0.0;  ///< Objective of all-IDLE; value >= idle_value always.
  LocalResolutionStatus status = LocalResolutionStatus::kOptimal;
  LocalResolutionStats stats;
};

/// Loc_res for one Momdp. Construction precomputes the adjacency and checks that IDLE keeps
/// every state under every environment (the all-IDLE safety argument needs it); resolve() is
/// const and may be called concurrently.
class LocalResolver {
 public:
  /// `m` must be finalized and outlive the resolver. Throws ModelError if T_s(s, IDLE, e) is
  /// not the point mass on s for some s, e.
  explicit LocalResolver(const Momdp& m);

  const Momdp& model() const { return model_; }
  const StateAdjacency& adjacency() const { return adjacency_; }
  /// obtainPartition over this model's adjacency.
  std::vector<std::vector<int>> partition(const std::vector<StateId>& states) const {
    return obtainPartition(adjacency_, states);
  }

  /// Solves loc_res for one component (the paper lets a robot alone in its component follow its
  /// policy; resolve() works for one robot too, optimizing its T steps alone). Throws
  /// std::invalid_argument for an empty component, duplicate ids, a state out of range, two robots
  /// in the same state, steps_to_go outside [0, policy->horizon()], a non-finite delta_reward, a
  /// belief that is not a distribution over E (size |E|, entries >= 0, sum 1 within 1e-6) or
  /// options out of range.
  LocalResolutionResult resolve(const std::vector<LocalRobot>& robots, const Belief& belief,
                                const LocalResolutionOptions& options = {}) const;

 private:
  const Momdp& model_;
  StateAdjacency adjacency_;
};

}  // namespace dtpp
