#pragma once
// A general finite Mixed Observable MDP (S, E, A, O, T_s, T_e, O, J) with sparse transitions
// (paper, Section II "Robot agent modeling"). An MDP is the case |E| = 1. Nothing here knows about
// grids: solvers, belief updates and the local resolution only use this interface.

#include <functional>
#include <vector>

#include "dtpp/core/types.hpp"

namespace dtpp {

/// One outcome of a sparse distribution: an index (state, environment or observation) and its
/// probability.
struct Outcome {
  int index;
  double probability;
};
using Distribution = std::vector<Outcome>;

/// Cost J(s, a, s', o) of a transition (the paper's J; a positive number is a penalty).
using CostFunction = std::function<double(StateId, ActionId, StateId, ObsId)>;

class Momdp {
 public:
  /// Creates a model with every distribution empty; fill it with the setters, then call
  /// finalize(). `idle` is the paper's IDLE action: it keeps the state and costs nothing.
  Momdp(int num_states, int num_envs, int num_actions, int num_observations, ActionId idle,
        bool env_transition_depends_on_action = false, bool observation_depends_on_action = false);

  int numStates() const { return num_states_; }
  int numEnvs() const { return num_envs_; }
  int numActions() const { return num_actions_; }
  int numObservations() const { return num_obs_; }
  ActionId idleAction() const { return idle_; }
  bool isMdp() const { return num_envs_ == 1; }

  /// T_s(s, a, e, .): distribution of s'.
  void setStateTransition(StateId s, ActionId a, EnvId e, Distribution next);
  /// T_e(s, e, a, .): distribution of e'. `a` is ignored when the model was built with
  /// env_transition_depends_on_action = false.
  void setEnvTransition(StateId s, EnvId e, ActionId a, Distribution next);
  /// O(s', e', a, .): distribution of the observation made after arriving in (s', e') with a.
  void setObservation(StateId s_next, EnvId e_next, ActionId a, Distribution obs);
  /// `observation_independent`: the caller promises J(s, a, s', o) does not depend on o, which
  /// lets finalize() skip the sum over observations (|O| = 2^N_u terms on a grid).
  void setCost(CostFunction cost, bool observation_independent = false);

  /// Checks that every distribution is set, has in-range indices and sums to one (within 1e-9),
  /// and precomputes expected costs. Throws ModelError on any inconsistency.
  void finalize();

  const Distribution& stateTransition(StateId s, ActionId a, EnvId e) const {
    return ts_[(static_cast<size_t>(s) * num_actions_ + a) * num_envs_ + e];
  }
  const Distribution& envTransition(StateId s, EnvId e, ActionId a) const {
    return te_pool_[te_[envIndex(s, e, a)]];
  }
  const Distribution& observation(StateId s_next, EnvId e_next, ActionId a) const {
    return obs_pool_[obs_[obsIndex(s_next, e_next, a)]];
  }
  /// O(s', e', a, o) looked up in the sparse list (0 when absent).
  double observationProbability(StateId s_next, EnvId e_next, ActionId a, ObsId o) const;
  /// J(s, a, s', o).
  double cost(StateId s, ActionId a, StateId s_next, ObsId o) const {
    return cost_(s, a, s_next, o);
  }
  /// E[J | s, a, e] over s' ~ T_s, e' ~ T_e, o ~ O. Available after finalize().
  double expectedCost(StateId s, ActionId a, EnvId e) const {
    return expected_cost_[(static_cast<size_t>(s) * num_actions_ + a) * num_envs_ + e];
  }
  bool envTransitionDependsOnAction() const { return te_action_; }
  bool observationDependsOnAction() const { return obs_action_; }

 private:
  size_t envIndex(StateId s, EnvId e, ActionId a) const;
  size_t obsIndex(StateId s, EnvId e, ActionId a) const;
  void checkRange(int value, int bound, const char* what) const;

  int num_states_, num_envs_, num_actions_, num_obs_;
  ActionId idle_;
  bool te_action_, obs_action_;
  // Environment and observation distributions repeat across states (2^N_u outcomes each on a
  // grid, the same wherever the same cells are in range): stored once, indexed per entry.
  int intern(std::vector<Distribution>& pool, Distribution d);
  std::vector<Distribution> ts_, te_pool_, obs_pool_;
  std::vector<int> te_, obs_;
  std::vector<std::vector<int>> intern_buckets_;
  CostFunction cost_;
  bool cost_observation_independent_ = false;
  std::vector<double> expected_cost_;
  bool finalized_ = false;
};

}  // namespace dtpp
