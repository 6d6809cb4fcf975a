#pragma once
// Beliefs over the partially observable state E and their Bayesian update (paper: b in B_E;
// Algorithm "multi-robot system planning", Update_belief).
//
// Within one step the generative order is s' ~ T_s(s, a, e), e' ~ T_e(s, e, a), o ~ O(s', e', a).
// The update is split into the three factors so that the team loop can interleave several robots'
// transitions, one environment prediction and several observations.

#include <Eigen/Core>
#include <vector>

#include "dtpp/core/momdp.hpp"

namespace dtpp {

using Belief = Eigen::VectorXd;  ///< b(e), non-negative, sums to one.

/// Product prior from independent per-cell blocked probabilities (bit i of e = cell i blocked).
Belief productBelief(const std::vector<double>& prior_blocked);

/// Marginal probability that uncertain cell i is blocked.
double blockedMarginal(const Belief& b, int i);

/// Result of conditioning a belief on evidence: the posterior and the evidence's probability
/// under the prior. When the evidence has probability zero the posterior is the prior unchanged
/// and `likelihood` is 0, so callers can detect a model mismatch instead of dividing by zero.
struct BeliefUpdate {
  Belief posterior;
  double likelihood = 0.0;
};

/// b(e) <- b(e) T_s(s, a, e, s'), normalized.
BeliefUpdate conditionOnTransition(const Momdp& m, const Belief& b, StateId s, ActionId a,
                                   StateId s_next);
/// b'(e') = sum_e T_e(s, e, a, e') b(e).
Belief predictEnvironment(const Momdp& m, const Belief& b, StateId s, ActionId a);
/// b(e') <- b(e') O(s', e', a, o), normalized.
BeliefUpdate conditionOnObservation(const Momdp& m, const Belief& b, StateId s_next, ActionId a,
                                    ObsId o);
/// The full single-robot update from (s, a, s', o): transition, prediction, observation.
BeliefUpdate updateBelief(const Momdp& m, const Belief& b, StateId s, ActionId a, StateId s_next,
                          ObsId o);

}  // namespace dtpp
