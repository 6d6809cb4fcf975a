#include "dtpp/core/loop/grid_world_sim.hpp"

namespace dtpp {

GridWorldSim::GridWorldSim(const GridWorld& world, const GridModelParams& params,
                           std::uint64_t seed)
    : world_(world), params_(params), rng_(seed), env_(world.trueEnv()) {}

Cell GridWorldSim::execute(const Cell& from, ActionId a) const {
  return moveAllowed(world_, from, a, env_) ? actionTarget(from, a) : from;
}

ObsId GridWorldSim::observe(const Cell& at) {
  ObsId o = 0;
  for (int i = 0; i < world_.numUncertain(); ++i) {
    const bool blocked = envBlocked(env_, i);
    const bool correct =
        rng_.bernoulli(params_.accuracy(manhattanDistance(at, world_.uncertainCell(i))));
    if (blocked == correct) o |= (1 << i);
  }
  return o;
}

bool cellMayFlip(const GridWorld& world, const GridModelParams& params, int i,
                 const std::vector<Cell>& acted_from) {
  for (const Cell& c : acted_from)
    if (manhattanDistance(c, world.uncertainCell(i)) <= params.flip_guard_distance) return false;
  return true;
}

void GridWorldSim::flip(const std::vector<Cell>& acted_from) {
  for (int i = 0; i < world_.numUncertain(); ++i) {
    // Draw for every cell so the random stream does not depend on where the robots are.
    const bool flips = rng_.bernoulli(params_.flip_probability);
    if (flips && cellMayFlip(world_, params_, i, acted_from)) env_ ^= (1 << i);
  }
}

}  // namespace dtpp
