#pragma once
// The offline loop's view of the team state (paper Algorithm "multi-robot system planning" minus
// the planning itself): the one SharedTeamState with every robot alive, plus the step's cost and
// collisions. The decentralized runtime applies its evidence through the same SharedTeamState,
// which is what makes it produce dtpp_run's decisions.

#include <map>
#include <vector>

#include "dtpp/core/loop/shared_team_state.hpp"

namespace dtpp {

/// The outcome of one step as every robot sees it once the step barrier completes.
struct StepOutcome {
  std::map<AgentId, ActionId> actions;    ///< a_t per robot
  std::map<AgentId, Cell> cells;          ///< s_{t+1} per robot
  std::map<AgentId, ObsId> observations;  ///< o_{t+1} per robot
};

struct StepEffects {
  std::vector<CollectedReward> paid;
  int vertex_collisions = 0;
  int swap_collisions = 0;
  double cost = 0.0;
  bool belief_consistent = true;
};

class TeamState {
 public:
  /// `scenario` is copied with its task generator seed mixed with `seed` (see ClosedLoop); the
  /// models and the library must outlive the state.
  TeamState(const Scenario& scenario, const Momdp& execution_model, PolicyLibrary& library,
            std::uint64_t seed);
  TeamState(const TeamState&) = delete;
  TeamState& operator=(const TeamState&) = delete;

  /// t = 0: the tasks starting at 0.
  void begin();
  /// Belief update (transitions, team flips, observations in robot-id order), t + 1, arrivals
  /// and payouts, new tasks. `outcome` must name every robot.
  StepEffects apply(const StepOutcome& outcome);

  const Scenario& scenario() const { return state_.scenario(); }
  Time time() const { return state_.time(); }
  const std::map<AgentId, Cell>& cells() const { return state_.cells(); }
  const Belief& belief() const { return state_.belief(); }
  const TaskBook& book() const { return state_.book(); }

  /// Digests (FNV-1a 64) of the belief (bit patterns of the doubles) and of the task set (ids,
  /// t0, tf, goals, rewards, candidates, arrivals): two robots agree iff they are equal.
  std::uint64_t beliefDigest() const;
  std::uint64_t taskDigest() const;

 private:
  const Momdp& execution_model_;
  SharedTeamState state_;
};

/// Mixes a run seed into the scenario's task generator seed (identity without a generator).
Scenario withGeneratorSeed(const Scenario& s, std::uint64_t run_seed);

/// Counts pairs of robots in the same cell (vertex) and pairs that exchanged cells (swap).
std::pair<int, int> countCollisions(const std::map<AgentId, Cell>& before,
                                    const std::map<AgentId, Cell>& after);

}  // namespace dtpp
