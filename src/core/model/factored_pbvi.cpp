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

TaskPolicyPtr factoredPbvi(const Momdp& m, const std::vector<StateId>& goal, int horizon,
                           const Belief& initial, const std::vector<StateId>& start_states,
                           const SynthesisOptions& options) {
  const int ns = m.numStates(), ne = m.numEnvs();
  auto policy = std::make_shared<AlphaVectorPolicy>(
      horizon, ns, goalMask(m, goal), options.reach_tolerance, options.value_tolerance);
  const auto reached = std::make_shared<const AlphaSet>(constantSet(ne, 1.0, m.idleAction()));
  const auto missed = std::make_shared<const AlphaSet>(constantSet(ne, 0.0, m.idleAction()));
  for (StateId s = 0; s < ns; ++s) policy->share(0, s, policy->isGoal(s) ? reached : missed);
  if (horizon == 0) return policy;
  const FactoredModel model = buildFactoredModel(m);
  const Eigen::MatrixXd points =
      collectBeliefPoints(m, initial, start_states, horizon, options.max_belief_points,
                          options.belief_merge_distance, representativeObservations(m, model));
  const FactoredBackup backup(model, points, options.reach_tolerance, options.value_tolerance);
  const std::vector<int> dist = goalDistance(m, policy->goal());
  const int threads = resolveThreads(options.threads);
  for (int h = 1; h <= horizon; ++h)
    parallelFor(ns, threads, 16, [&](int s) {
      if (policy->isGoal(s))
        policy->share(h, s, reached);
      else if (dist[s] > h)  // G out of reach in h steps under any environment
        policy->share(h, s, missed);
      else
        policy->put(h, s, backup.run(*policy, h, s));
    });
  return policy;
}

}  // namespace dtpp::detail
