#pragma once
// The ROS-free reference loop (paper Algorithm "multi-robot system planning"): plan, execute in
// the true world, update the shared belief, update the task set, record a trace. The
// decentralized ROS runtime must reproduce its decisions exactly.

#include <functional>
#include <map>
#include <optional>
#include <vector>

#include "dtpp/core/loop/grid_world_sim.hpp"
#include "dtpp/core/loop/team_planner.hpp"
#include "dtpp/core/loop/team_state.hpp"
#include "dtpp/core/loop/trace.hpp"

namespace dtpp {

struct EpisodeSummary {
  double collected_reward = 0.0;
  double total_cost = 0.0;
  double pure_reward = 0.0;  ///< collected_reward - total_cost
  int vertex_collisions = 0;
  int swap_collisions = 0;
  int steps = 0;
  int tasks_seen = 0;
  int tasks_paid = 0;                        ///< tasks that reached tf with a positive reward
  std::vector<double> expected_pure_reward;  ///< per t
  LocalResolutionCounts local;               ///< over the executed plans (t = 0 .. steps - 1)
};

struct ClosedLoopOptions {
  std::uint64_t seed = 1;  ///< world randomness (flips, observations) and generated tasks
  TeamPlannerOptions planner;
};

class ClosedLoop {
 public:
  /// The models and `library` must outlive the loop; the library may be shared by many episodes
  /// of the same scenario (policies do not depend on the episode). Generated tasks draw from
  /// SplitMix64(task_generator.seed XOR (seed * 0x9E3779B97F4A7C15)).next().
  ClosedLoop(const Scenario& scenario, const Momdp& planning_model, const Momdp& execution_model,
             PolicyLibrary& library, ClosedLoopOptions options);
  ClosedLoop(const ClosedLoop&) = delete;  // members refer to each other
  ClosedLoop& operator=(const ClosedLoop&) = delete;

  /// The record of t = 0 (call first).
  TraceStep start();
  /// Executes the plan of the current t and returns the record of t + 1.
  TraceStep step();
  /// start() and `steps` steps; every record goes to `on_step` if given.
  EpisodeSummary run(int steps, const std::function<void(const TraceStep&)>& on_step = {});

  Time time() const { return state_.time(); }
  const Belief& belief() const { return state_.belief(); }
  const std::map<AgentId, Cell>& cells() const { return state_.cells(); }
  const TeamState& state() const { return state_; }
  const StepPlan& currentPlan() const { return plan_; }
  const EpisodeSummary& summary() const { return summary_; }

 private:
  TraceStep record(const std::map<AgentId, ActionId>* actions, std::vector<CollectedReward> rewards,
                   int vertex, int swap);

  TeamState state_;
  TeamPlanner planner_;
  GridWorldSim world_;
  StepPlan plan_;
  EpisodeSummary summary_;
  bool consistent_ = true;
};

}  // namespace dtpp
