#include "dtpp/core/belief.hpp"

#include <algorithm>

namespace dtpp {

Belief productBelief(const std::vector<double>& prior_blocked) {
  const int n = static_cast<int>(prior_blocked.size());
  Belief b(1 << n);
  for (int e = 0; e < (1 << n); ++e) {
    double p = 1.0;
    for (int i = 0; i < n; ++i) p *= ((e >> i) & 1) ? prior_blocked[i] : 1.0 - prior_blocked[i];
    b[e] = p;
  }
  return b;
}

double blockedMarginal(const Belief& b, int i) {
  double p = 0.0;
  for (int e = 0; e < b.size(); ++e)
    if ((e >> i) & 1) p += b[e];
  return std::clamp(p, 0.0, 1.0);  // the sum may overshoot by rounding
}

namespace {
BeliefUpdate normalized(Belief weighted, const Belief& prior) {
  const double z = weighted.sum();
  if (!(z > 0.0)) return {prior, 0.0};
  return {weighted / z, z};
}

double transitionProbability(const Momdp& m, StateId s, ActionId a, EnvId e, StateId s_next) {
  for (const Outcome& o : m.stateTransition(s, a, e))
    if (o.index == s_next) return o.probability;
  return 0.0;
}
}  // namespace

BeliefUpdate conditionOnTransition(const Momdp& m, const Belief& b, StateId s, ActionId a,
                                   StateId s_next) {
  Belief w(b.size());
  for (EnvId e = 0; e < b.size(); ++e) w[e] = b[e] * transitionProbability(m, s, a, e, s_next);
  return normalized(std::move(w), b);
}

Belief predictEnvironment(const Momdp& m, const Belief& b, StateId s, ActionId a) {
  Belief out = Belief::Zero(b.size());
  for (EnvId e = 0; e < b.size(); ++e) {
    if (b[e] == 0.0) continue;
    for (const Outcome& o : m.envTransition(s, e, a)) out[o.index] += b[e] * o.probability;
  }
  return out;
}

BeliefUpdate conditionOnObservation(const Momdp& m, const Belief& b, StateId s_next, ActionId a,
                                    ObsId o) {
  Belief w(b.size());
  for (EnvId e = 0; e < b.size(); ++e) w[e] = b[e] * m.observationProbability(s_next, e, a, o);
  return normalized(std::move(w), b);
}

BeliefUpdate updateBelief(const Momdp& m, const Belief& b, StateId s, ActionId a, StateId s_next,
                          ObsId o) {
  const BeliefUpdate moved = conditionOnTransition(m, b, s, a, s_next);
  const Belief predicted = predictEnvironment(m, moved.posterior, s, a);
  const BeliefUpdate seen = conditionOnObservation(m, predicted, s_next, a, o);
  return {seen.posterior, moved.likelihood * seen.likelihood};
}

}  // namespace dtpp
