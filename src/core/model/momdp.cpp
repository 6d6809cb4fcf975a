#include "dtpp/core/momdp.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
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
  te_pool_.resize(1);  // entry 0: the empty distribution of unset entries
  obs_pool_.resize(1);
  te_.assign(te_action_ ? sae : static_cast<size_t>(num_states) * num_envs, 0);
  obs_.assign(obs_action_ ? sae : static_cast<size_t>(num_states) * num_envs, 0);
}

int Momdp::intern(std::vector<Distribution>& pool, Distribution d) {
  // Hash of the outcomes; buckets hold indices of both pools, told apart by the pool's tag.
  size_t h = &pool == &te_pool_ ? 1 : 2;
  for (const Outcome& o : d)
    h = (h * 1099511628211ULL) ^
        (static_cast<size_t>(o.index) * 31 + std::hash<double>()(o.probability));
  const size_t nb = 1 << 16;
  if (intern_buckets_.empty()) intern_buckets_.resize(nb);
  std::vector<int>& bucket = intern_buckets_[h % nb];
  const int tag = &pool == &te_pool_ ? 0 : 1;
  for (int code : bucket) {
    if ((code & 1) != tag) continue;
    const Distribution& c = pool[code >> 1];
    if (c.size() == d.size() &&
        std::equal(c.begin(), c.end(), d.begin(), [](const Outcome& x, const Outcome& y) {
          return x.index == y.index && x.probability == y.probability;
        }))
      return code >> 1;
  }
  pool.push_back(std::move(d));
  const int i = static_cast<int>(pool.size()) - 1;
  bucket.push_back(i * 2 + tag);
  return i;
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
  te_[envIndex(s, e, a)] = intern(te_pool_, std::move(next));
  finalized_ = false;
}

void Momdp::setObservation(StateId s_next, EnvId e_next, ActionId a, Distribution obs) {
  checkRange(s_next, num_states_, "state");
  checkRange(e_next, num_envs_, "environment");
  checkRange(a, num_actions_, "action");
  obs_[obsIndex(s_next, e_next, a)] = intern(obs_pool_, std::move(obs));
  finalized_ = false;
}

void Momdp::setCost(CostFunction cost, bool observation_independent) {
  cost_ = std::move(cost);
  cost_observation_independent_ = observation_independent;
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
  std::vector<char> checked(te_pool_.size(), 0);
  for (int i : te_)
    if (!checked[i]++) checkDistribution(te_pool_[i], num_envs_, "environment transition");
  checked.assign(obs_pool_.size(), 0);
  for (int i : obs_)
    if (!checked[i]++) checkDistribution(obs_pool_[i], num_obs_, "observation");
  intern_buckets_ = {};  // later setters start a fresh index (a repeat is then stored twice)
  expected_cost_.assign(ts_.size(), 0.0);
  for (StateId s = 0; s < num_states_; ++s)
    for (ActionId a = 0; a < num_actions_; ++a)
      for (EnvId e = 0; e < num_envs_; ++e) {
        double c = 0.0;
        if (cost_observation_independent_) {
          for (const Outcome& sn : stateTransition(s, a, e))
            c += sn.probability * cost_(s, a, sn.index, 0);
          expected_cost_[(static_cast<size_t>(s) * num_actions_ + a) * num_envs_ + e] = c;
          continue;
        }
        for (const Outcome& sn : stateTransition(s, a, e))
          for (const Outcome& en : envTransition(s, e, a))
            for (const Outcome& o : observation(sn.index, en.index, a))
              c += sn.probability * en.probability * o.probability * cost_(s, a, sn.index, o.index);
        expected_cost_[(static_cast<size_t>(s) * num_actions_ + a) * num_envs_ + e] = c;
      }
  finalized_ = true;
}

}  // namespace dtpp
