// The factored PBVI driver (PbviAlgorithm::kFactored): the same belief points and backup order as
// the reference solver, the backups of one step spread over threads (see parallel_for.hpp).

#include <Eigen/Dense>

#include "alpha_vector_policy.hpp"
#include "belief_points.hpp"
#include "factored_backup.hpp"
#include "factored_model.hpp"
#include "parallel_for.hpp"
#include "pbvi_solvers.hpp"

namespace dtpp::detail {

TaskPolicyPtr factoredPbvi(const Momdp& m, const GoalSet& goal, int horizon, const Belief& initial,
                           const std::vector<StateId>& start_states,
                           const SynthesisOptions& options) {
  const int ns = m.numStates(), ne = m.numEnvs();
  auto policy = std::make_shared<AlphaVectorPolicy>(horizon, ns, goal, options.reach_tolerance,
                                                    options.value_tolerance);
  const auto reached = std::make_shared<const AlphaSet>(constantSet(ne, 1.0, m.idleAction()));
  const auto missed = std::make_shared<const AlphaSet>(constantSet(ne, 0.0, m.idleAction()));
  for (StateId s = 0; s < ns; ++s) {
    if (goal.always(s) || !goal.sometimes(s)) {
      policy->share(0, s, goal.always(s) ? reached : missed);
      continue;
    }
    AlphaSet set = constantSet(ne, 0.0, m.idleAction());
    set.reach.col(0) = goal.indicator(s);
    set.finish(options.reach_tolerance, options.value_tolerance);
    policy->put(0, s, std::move(set));
  }
  if (horizon == 0) return policy;
  FactoredModel model = buildFactoredModel(m);
  if (options.secondary == SecondaryObjective::kTime)
    for (Eigen::VectorXd& c : model.cost) c.setConstant(options.time_cost);
  const Eigen::MatrixXd points =
      collectBeliefPoints(m, initial, start_states, horizon, options.max_belief_points,
                          options.belief_merge_distance, representativeObservations(m, model));
  const FactoredBackup backup(model, points, options.reach_tolerance, options.value_tolerance);
  const std::vector<int> dist = goalDistance(m, goal.sometimesMask());
  const int threads = resolveThreads(options.threads);
  const bool timed = options.secondary == SecondaryObjective::kTime && options.time_cost > 0.0;
  for (int h = 1; h <= horizon; ++h) {
    // Under the time objective a missed state still pays every step: one set per h.
    const auto missed_h =
        timed
            ? std::make_shared<const AlphaSet>(missedSet(ne, h, options.time_cost, m.idleAction()))
            : missed;
    parallelFor(ns, threads, 16, [&](int s) {
      if (goal.always(s)) {
        policy->share(h, s, reached);
      } else if (dist[s] > h) {  // G out of reach in h steps under any environment
        policy->share(h, s, missed_h);
      } else if (goal.sometimes(s)) {
        AlphaSet set = withGoalComponents(backup.run(*policy, h, s), goal.indicator(s));
        set.finish(options.reach_tolerance, options.value_tolerance);
        policy->put(h, s, std::move(set));
      } else {
        policy->put(h, s, backup.run(*policy, h, s));
      }
    });
    checkPolicyBudget(*policy, options.max_policy_bytes, h, horizon);
  }
  return policy;
}

}  // namespace dtpp::detail
