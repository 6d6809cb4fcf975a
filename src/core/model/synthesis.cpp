#include "dtpp/core/synthesis.hpp"

#include <climits>
#include <deque>

#include "dtpp/core/error.hpp"
#include "pbvi_solvers.hpp"

namespace dtpp {

std::vector<bool> goalMask(const Momdp& m, const std::vector<StateId>& goal) {
  std::vector<bool> mask(m.numStates(), false);
  for (StateId s : goal) {
    if (s < 0 || s >= m.numStates()) throw ModelError("goal state out of range");
    mask[s] = true;
  }
  return mask;
}

GoalSet::GoalSet(int num_states, int num_envs)
    : ns_(num_states), ne_(num_envs), count_(num_states, 0), envs_(num_states) {
  if (num_states < 0 || num_envs < 1) throw ModelError("GoalSet: bad dimensions");
}

GoalSet GoalSet::ofStates(const Momdp& m, const std::vector<StateId>& states) {
  GoalSet g(m.numStates(), m.numEnvs());
  for (StateId s : states) g.addState(s);
  return g;
}

void GoalSet::addState(StateId s) {
  if (s < 0 || s >= ns_) throw ModelError("goal state out of range");
  count_[s] = ne_;
  envs_[s].clear();
}

void GoalSet::addPair(StateId s, EnvId e) {
  if (s < 0 || s >= ns_) throw ModelError("goal state out of range");
  if (e < 0 || e >= ne_) throw ModelError("goal environment out of range");
  if (count_[s] == ne_) return;
  if (envs_[s].empty()) envs_[s].assign(ne_, 0);
  if (envs_[s][e] != 0) return;
  envs_[s][e] = 1;
  if (++count_[s] == ne_) envs_[s].clear();
}

Eigen::VectorXd GoalSet::indicator(StateId s) const {
  Eigen::VectorXd v = Eigen::VectorXd::Zero(ne_);
  for (EnvId e = 0; e < ne_; ++e) v[e] = contains(s, e) ? 1.0 : 0.0;
  return v;
}

std::vector<bool> GoalSet::alwaysMask() const {
  std::vector<bool> m(ns_);
  for (StateId s = 0; s < ns_; ++s) m[s] = always(s);
  return m;
}

std::vector<bool> GoalSet::sometimesMask() const {
  std::vector<bool> m(ns_);
  for (StateId s = 0; s < ns_; ++s) m[s] = sometimes(s);
  return m;
}

std::vector<int> goalDistance(const Momdp& m, const std::vector<bool>& goal) {
  // Reverse BFS over the support graph.
  std::vector<std::vector<StateId>> predecessors(m.numStates());
  for (StateId s = 0; s < m.numStates(); ++s)
    for (ActionId a = 0; a < m.numActions(); ++a)
      for (EnvId e = 0; e < m.numEnvs(); ++e)
        for (const Outcome& o : m.stateTransition(s, a, e))
          if (o.probability > 0.0 && o.index != s) predecessors[o.index].push_back(s);
  std::vector<int> dist(m.numStates(), INT_MAX);
  std::deque<StateId> queue;
  for (StateId s = 0; s < m.numStates(); ++s)
    if (goal[s]) {
      dist[s] = 0;
      queue.push_back(s);
    }
  while (!queue.empty()) {
    const StateId s = queue.front();
    queue.pop_front();
    for (StateId p : predecessors[s])
      if (dist[p] == INT_MAX) {
        dist[p] = dist[s] + 1;
        queue.push_back(p);
      }
  }
  return dist;
}

TaskPolicyPtr synthesizeMomdpPolicy(const Momdp& m, const std::vector<StateId>& goal, int horizon,
                                    const Belief& initial, const std::vector<StateId>& start_states,
                                    const SynthesisOptions& options) {
  return synthesizeMomdpPolicy(m, GoalSet::ofStates(m, goal), horizon, initial, start_states,
                               options);
}

TaskPolicyPtr synthesizeMomdpPolicy(const Momdp& m, const GoalSet& goal, int horizon,
                                    const Belief& initial, const std::vector<StateId>& start_states,
                                    const SynthesisOptions& options) {
  if (goal.numStates() != m.numStates() || goal.numEnvs() != m.numEnvs())
    throw ModelError("synthesizeMomdpPolicy: goal set does not match the model");
  if (options.time_cost < 0.0) throw ModelError("synthesizeMomdpPolicy: negative time cost");
  if (horizon < 0) throw ModelError("synthesizeMomdpPolicy: negative horizon");
  if (initial.size() != m.numEnvs())
    throw ModelError("synthesizeMomdpPolicy: initial belief has the wrong size");
  if (options.threads < 0) throw ModelError("synthesizeMomdpPolicy: negative thread count");
  if (options.algorithm == PbviAlgorithm::kReference)
    return detail::referencePbvi(m, goal, horizon, initial, start_states, options);
  return detail::factoredPbvi(m, goal, horizon, initial, start_states, options);
}

TaskPolicyPtr synthesizePolicy(const Momdp& m, const std::vector<StateId>& goal, int horizon,
                               const Belief& initial, const std::vector<StateId>& start_states,
                               const SynthesisOptions& options) {
  return synthesizePolicy(m, GoalSet::ofStates(m, goal), horizon, initial, start_states, options);
}

TaskPolicyPtr synthesizePolicy(const Momdp& m, const GoalSet& goal, int horizon,
                               const Belief& initial, const std::vector<StateId>& start_states,
                               const SynthesisOptions& options) {
  if (m.isMdp()) return synthesizeMdpPolicy(m, goal, horizon, options);
  return synthesizeMomdpPolicy(m, goal, horizon, initial, start_states, options);
}

}  // namespace dtpp
