#include "dtpp/core/momdp.hpp"

#include <cmath>
#include <string>

#include "dtpp/core/error.hpp"

namespace dtpp {

Momdp::Momdp(int num_states, int num_envs, int num_actions, int num_observations, ActionId idle,
             bool env_transition_depends_on_action, bool observation_depends_on_action)
    : num_states_(num_states),
      num_envs_(num_envs),
      num_actions_(num_actions),
      num_obs_(num_observations),
      idle_(idle),
      te_action_(env_transition_depends_on_action),
      obs_action_(observation_depends_on_action) {
  if (num_states <= 0 || num_envs <= 0 || num_actions <= 0 || num_observations <= 0)
    throw ModelError("Momdp: every set must be non-empty");
  checkRange(idle, num_actions, "idle action");
  const size_t sae = static_cast<size_t>(num_states) * num_actions * num_envs;
  ts_.resize(sae);
  te_.resize(te_action_ ? sae : static_cast<size_t>(num_states) * num_envs);
  obs_.resize(obs_action_ ? sae : static_cast<size_t>(num_states) * num_envs);
}

void Momdp::checkRange(int value, int bound, const char* what) const {
  if (value < 0 || value >= bound)
    throw ModelError(std::string("Momdp: ") + what + " " + std::to_string(value) +
                     " out of range [0, " + std::to_string(bound) + ")");
}

size_t Momdp::envIndex(StateId s, EnvId e, ActionId a) const {
  return te_action_ ? (static_cast<size_t>(s) * num_actions_ + a) * num_envs_ + e
                    : static_cast<size_t>(s) * num_envs_ + e;
}

size_t Momdp::obsIndex(StateId s, EnvId e, ActionId a) const {
  return obs_action_ ? (static_cast<size_t>(s) * num_actions_ + a) * num_envs_ + e
                     : static_cast<size_t>(s) * num_envs_ + e;
}

void Momdp::setStateTransition(StateId s, ActionId a, EnvId e, Distribution next) {
  checkRange(s, num_states_, "state");
  checkRange(a, num_actions_, "action");
  checkRange(e, num_envs_, "environment");
  ts_[(static_cast<size_t>(s) * num_actions_ + a) * num_envs_ + e] = std::move(next);
  finalized_ = false;
}

void Momdp::setEnvTransition(StateId s, EnvId e, ActionId a, Distribution next) {
  checkRange(s, num_states_, "state");
  checkRange(e, num_envs_, "environment");
  checkRange(a, num_actions_, "action");
  te_[envIndex(s, e, a)] = std::move(next);
  finalized_ = false;
}

void Momdp::setObservation(StateId s_next, EnvId e_next, ActionId a, Distribution obs) {
  checkRange(s_next, num_states_, "state");
  checkRange(e_next, num_envs_, "environment");
  checkRange(a, num_actions_, "action");
  obs_[obsIndex(s_next, e_next, a)] = std::move(obs);
  finalized_ = false;
}

void Momdp::setCost(CostFunction cost) {
  cost_ = std::move(cost);
  finalized_ = false;
}

double Momdp::observationProbability(StateId s_next, EnvId e_next, ActionId a, ObsId o) const {
  for (const Outcome& out : observation(s_next, e_next, a))
    if (out.index == o) return out.probability;
  return 0.0;
}

namespace {
void checkDistribution(const Distribution& d, int bound, const char* what) {
  if (d.empty()) throw ModelError(std::string("Momdp: empty ") + what + " distribution");
  double sum = 0.0;
  for (const Outcome& o : d) {
    if (o.index < 0 || o.index >= bound)
      throw ModelError(std::string("Momdp: ") + what + " outcome index out of range");
    if (!(o.probability >= 0.0 && o.probability <= 1.0 + 1e-12))
      throw ModelError(std::string("Momdp: ") + what + " probability outside [0, 1]");
    sum += o.probability;
  }
  if (std::abs(sum - 1.0) > 1e-9)
    throw ModelError(std::string("Momdp: ") + what + " distribution sums to " +
                     std::to_string(sum));
}
}  // namespace

void Momdp::finalize() {
  if (!cost_) throw ModelError("Momdp: cost function not set");
  for (const auto& d : ts_) checkDistribution(d, num_states_, "state transition");
  for (const auto& d : te_) checkDistribution(d, num_envs_, "environment transition");
  for (const auto& d : obs_) checkDistribution(d, num_obs_, "observation");
  expected_cost_.assign(ts_.size(), 0.0);
  for (StateId s = 0; s < num_states_; ++s)
    for (ActionId a = 0; a < num_actions_; ++a)
      for (EnvId e = 0; e < num_envs_; ++e) {
        double c = 0.0;
        for (const Outcome& sn : stateTransition(s, a, e))
          for (const Outcome& en : envTransition(s, e, a))
            for (const Outcome& o : observation(sn.index, en.index, a))
              c += sn.probability * en.probability * o.probability * cost_(s, a, sn.index, o.index);
        expected_cost_[(static_cast<size_t>(s) * num_actions_ + a) * num_envs_ + e] = c;
      }
  finalized_ = true;
}

}  // namespace dtpp
