#pragma once
// Quantitative policy synthesis (paper eq. for pi*, Appendix A): the policy that maximizes the
// probability of reaching the goal set G by tf and, among those, maximizes V_J (minimizes the
// expected cost). MDPs (|E| = 1) are solved exactly by backward DP over (t, s); MOMDPs by
// point-based value iteration with pairs of alpha vectors (alpha_G, alpha_J).

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "dtpp/core/belief.hpp"
#include "dtpp/core/momdp.hpp"
#include "dtpp/core/task_policy.hpp"

namespace dtpp {

/// Which point-based solver synthesizeMomdpPolicy runs. Both back up the same belief points with
/// the same lexicographic rule and agree up to rounding (tested to 1e-9).
enum class PbviAlgorithm {
  /// Groups observations that carry the same information (proportional likelihood columns, e.g.
  /// every observation made beyond the sensing distance), shares the projections of one successor
  /// among the actions that reach it, and backs up the states of one step on `threads` threads.
  kFactored,
  /// The original solver: one projection per (action, successor, observation). Kept to compare.
  kReference,
};

struct SynthesisOptions {
  /// Two reach probabilities closer than this count as equal when choosing among actions: the
  /// policy maximizes V_G up to this absolute tolerance, then maximizes V_J.
  double reach_tolerance = 1e-9;
  /// PBVI: among those, expected costs closer than this count as equal (then the lowest action or
  /// alpha pair wins), so that ties of symmetric paths do not depend on rounding.
  double value_tolerance = 1e-10;
  /// PBVI: most belief points backed up per (t, s), simplex corners included.
  int max_belief_points = 64;
  /// PBVI: beliefs closer than this in max-norm are merged when collecting belief points.
  double belief_merge_distance = 1e-6;
  /// PBVI solver (see PbviAlgorithm).
  PbviAlgorithm algorithm = PbviAlgorithm::kFactored;
  /// Threads of the factored solver (>= 1; 0 = the machine's cores). The policy is bit-identical
  /// for every thread count: each (h, s) backup is computed by one thread from step h - 1 alone.
  int threads = 1;
  /// What V_J counts: moves (the model's cost J) or steps before arrival (every action, IDLE
  /// included, costs time_cost).
  SecondaryObjective secondary = SecondaryObjective::kMoves;
  /// Cost of one step before arrival under SecondaryObjective::kTime (>= 0).
  double time_cost = 1.0;
  /// PBVI: the most bytes the policy's alpha vectors may hold (0: no limit). Synthesis throws
  /// SynthesisBudgetExceeded after the first step at which they hold more, so a task that needs
  /// far more than its estimate (synthesis_budget.hpp) stops early instead of exhausting memory.
  std::uint64_t max_policy_bytes = 0;
};

/// Thrown by the PBVI solvers when a policy outgrows SynthesisOptions::max_policy_bytes.
class SynthesisBudgetExceeded : public std::runtime_error {
 public:
  SynthesisBudgetExceeded(std::uint64_t bytes, std::uint64_t budget, int steps_done, int horizon)
      : std::runtime_error("the policy holds " + std::to_string(bytes >> 20) + " MiB after " +
                           std::to_string(steps_done) + " of " + std::to_string(horizon) +
                           " steps, more than the budget of " + std::to_string(budget >> 20) +
                           " MiB"),
        bytes_(bytes),
        budget_(budget) {}
  std::uint64_t bytes() const { return bytes_; }
  std::uint64_t budget() const { return budget_; }

 private:
  std::uint64_t bytes_, budget_;
};

/// Goal set G as (state, environment) pairs: a fixed goal cell is in G in every environment, an
/// uncertain goal candidate only in the environments where it is a real goal. Reaching any pair
/// of G by tf achieves the task (V_G); G is absorbing (values (1, 0) there).
class GoalSet {
 public:
  GoalSet() = default;
  GoalSet(int num_states, int num_envs);
  /// The goal set {(s, e) : s in `states`, every e}. Throws ModelError on a state out of range.
  static GoalSet ofStates(const Momdp& m, const std::vector<StateId>& states);
  /// Adds (s, e) for every e.
  void addState(StateId s);
  /// Adds (s, e). Throws ModelError when s or e is out of range.
  void addPair(StateId s, EnvId e);
  int numStates() const { return ns_; }
  int numEnvs() const { return ne_; }
  /// (s, e) in G for every e.
  bool always(StateId s) const { return count_[s] == ne_; }
  /// (s, e) in G for some e.
  bool sometimes(StateId s) const { return count_[s] > 0; }
  bool contains(StateId s, EnvId e) const {
    return count_[s] == ne_ || (count_[s] > 0 && envs_[s][e] != 0);
  }
  /// Indicator over E of {e : (s, e) in G}.
  Eigen::VectorXd indicator(StateId s) const;
  /// always(s) per state (the mask the solvers treat as absorbing goal states).
  std::vector<bool> alwaysMask() const;
  /// sometimes(s) per state.
  std::vector<bool> sometimesMask() const;

 private:
  int ns_ = 0, ne_ = 0;
  std::vector<int> count_;
  std::vector<std::vector<char>> envs_;  // per state, filled on the first addPair
};

/// Goal set G as a membership vector over S.
std::vector<bool> goalMask(const Momdp& m, const std::vector<StateId>& goal);

/// Fewest transitions from each state to G in the support graph of T_s (any action, any e);
/// INT_MAX where G is unreachable. A state with distance > h has V_G = V_J = 0 and IDLE at h
/// steps to go, which both solvers use to skip its backup.
std::vector<int> goalDistance(const Momdp& m, const std::vector<bool>& goal);

/// Exact backward DP for an MDP (requires m.isMdp()). Cost O(horizon * sum of transitions).
TaskPolicyPtr synthesizeMdpPolicy(const Momdp& m, const std::vector<StateId>& goal, int horizon,
                                  const SynthesisOptions& options = {});
TaskPolicyPtr synthesizeMdpPolicy(const Momdp& m, const GoalSet& goal, int horizon,
                                  const SynthesisOptions& options = {});

/// Point-based value iteration for a MOMDP. Belief points: the simplex corners, `initial`, and
/// the beliefs reachable from (s, initial) for s in `start_states` (all states when empty),
/// breadth first, until options.max_belief_points are collected.
/// With uncertain goals, the backup of a state that is a goal in some environments is the
/// ordinary backup with alpha components (1, 0) in those environments (the plan stops there).
TaskPolicyPtr synthesizeMomdpPolicy(const Momdp& m, const std::vector<StateId>& goal, int horizon,
                                    const Belief& initial, const std::vector<StateId>& start_states,
                                    const SynthesisOptions& options = {});
TaskPolicyPtr synthesizeMomdpPolicy(const Momdp& m, const GoalSet& goal, int horizon,
                                    const Belief& initial, const std::vector<StateId>& start_states,
                                    const SynthesisOptions& options = {});

/// Dispatches on m.isMdp(): exact DP for MDPs, PBVI otherwise.
TaskPolicyPtr synthesizePolicy(const Momdp& m, const std::vector<StateId>& goal, int horizon,
                               const Belief& initial, const std::vector<StateId>& start_states,
                               const SynthesisOptions& options = {});
TaskPolicyPtr synthesizePolicy(const Momdp& m, const GoalSet& goal, int horizon,
                               const Belief& initial, const std::vector<StateId>& start_states,
                               const SynthesisOptions& options = {});

/// The per-step cost the solvers use: E[J | s, a, e] for SecondaryObjective::kMoves, else
/// options.time_cost for every action.
inline double stepCost(const Momdp& m, StateId s, ActionId a, EnvId e,
                       const SynthesisOptions& options) {
  return options.secondary == SecondaryObjective::kTime ? options.time_cost
                                                        : m.expectedCost(s, a, e);
}

}  // namespace dtpp
