#include "dtpp/core/loop/team_belief.hpp"

#include "dtpp/core/loop/grid_world_sim.hpp"

namespace dtpp {

Belief predictTeamFlips(const GridWorld& world, const GridModelParams& params, const Belief& b,
                        const std::vector<Cell>& acted_from) {
  Belief out = b;
  // Cells flip independently: apply one two-state mixing per flippable cell.
  for (int i = 0; i < world.numUncertain(); ++i) {
    if (!cellMayFlip(world, params, i, acted_from) || params.flip_probability <= 0.0) continue;
    const double q = params.flip_probability;
    Belief next(out.size());
    for (EnvId e = 0; e < out.size(); ++e) next[e] = (1 - q) * out[e] + q * out[e ^ (1 << i)];
    out = next;
  }
  return out;
}

TeamBeliefUpdate updateTeamBelief(const Momdp& execution_model, const GridWorld& world,
                                  const GridModelParams& params, const Belief& b,
                                  const std::vector<RobotStepEvidence>& evidence) {
  TeamBeliefUpdate result{b, true};
  std::vector<Cell> from;
  for (const RobotStepEvidence& ev : evidence) {
    const BeliefUpdate u = conditionOnTransition(
        execution_model, result.posterior, world.stateOf(ev.from), ev.action, world.stateOf(ev.to));
    result.consistent = result.consistent && u.likelihood > 0.0;
    result.posterior = u.posterior;
    from.push_back(ev.from);
  }
  result.posterior = predictTeamFlips(world, params, result.posterior, from);
  for (const RobotStepEvidence& ev : evidence) {
    const BeliefUpdate u = conditionOnObservation(execution_model, result.posterior,
                                                  world.stateOf(ev.to), ev.action, ev.observation);
    result.consistent = result.consistent && u.likelihood > 0.0;
    result.posterior = u.posterior;
  }
  return result;
}

}  // namespace dtpp
