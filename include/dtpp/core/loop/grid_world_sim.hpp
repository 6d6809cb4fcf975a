#pragma once
// The true world of the closed loop (paper Algorithm "multi-robot system planning", Execute): it
// holds the true state of the uncertain cells, executes moves deterministically (a move into a
// truly blocked cell, an obstacle or the border leaves the robot in place), flips uncertain cells
// by T_e and samples observations from O. Planners never read it; they only see observations.

#include <vector>

#include "dtpp/core/grid_world.hpp"
#include "dtpp/core/random.hpp"

namespace dtpp {

class GridWorldSim {
 public:
  /// Starts from the scenario's true cell states; `seed` drives flips and observations.
  GridWorldSim(const GridWorld& world, const GridModelParams& params, std::uint64_t seed);

  const GridWorld& world() const { return world_; }
  /// True environment (bit i set: uncertain cell i blocked).
  EnvId trueEnv() const { return env_; }
  void setTrueEnv(EnvId e) { env_ = e; }

  /// Cell after executing `a` from `from` in the true environment.
  Cell execute(const Cell& from, ActionId a) const;
  /// Observation of all uncertain cells from `at` (bit i: cell i looks blocked), drawn from O.
  ObsId observe(const Cell& at);
  /// Flips each uncertain cell with the model's probability if no robot in `acted_from` is within
  /// the guard distance (the team version of T_e).
  void flip(const std::vector<Cell>& acted_from);

 private:
  GridWorld world_;
  GridModelParams params_;
  SplitMix64 rng_;
  EnvId env_;
};

/// Whether uncertain cell i may flip this step: no robot within the guard distance.
bool cellMayFlip(const GridWorld& world, const GridModelParams& params, int i,
                 const std::vector<Cell>& acted_from);

}  // namespace dtpp
