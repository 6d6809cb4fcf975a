#pragma once
// The step-synchronous true world behind the robot interface (kinematic simulator): it collects
// every robot's command for step t, then executes all moves in the true environment, flips the
// uncertain cells and samples each robot's observation in robot-id order. That is exactly the
// order in which ClosedLoop consumes the world's random stream, so with the same seed the
// decentralized team sees the same observations as dtpp_run. Thread-safe.

#include <map>
#include <mutex>
#include <optional>
#include <set>

#include "dtpp/core/loop/grid_world_sim.hpp"
#include "dtpp/core/scenario.hpp"
#include "dtpp/runtime/robot_link.hpp"

namespace dtpp {

class KinematicWorld {
 public:
  KinematicWorld(const Scenario& scenario, std::uint64_t seed);

  /// Command of robot `id` for step t (ignored if t is not the world's current step or the robot
  /// already commanded). Completes the step when every robot of `members()` has commanded.
  void submit(AgentId id, Time t, ActionId action);
  /// The arrival of robot `id` for step t once the step has completed.
  std::optional<RobotArrival> arrival(AgentId id, Time t) const;
  /// Robots that must command before a step completes (default: all scenario agents).
  void setMembers(const std::set<AgentId>& members);
  /// Completes the current step now, robots without a command staying IDLE (used by simulator
  /// nodes when a robot went silent).
  void forceStep();

  Time step() const;
  std::map<AgentId, Cell> cells() const;
  EnvId trueEnv() const;

 private:
  void completeLocked();

  mutable std::mutex mutex_;
  GridWorldSim sim_;
  Time t_ = 0;
  std::set<AgentId> members_;
  std::map<AgentId, Cell> cells_;
  std::map<AgentId, ActionId> pending_;
  std::map<Time, std::map<AgentId, RobotArrival>> arrivals_;
};

/// RobotLink straight onto a shared KinematicWorld.
class KinematicRobotLink : public RobotLink {
 public:
  KinematicRobotLink(KinematicWorld& world, AgentId id) : world_(world), id_(id) {}
  void command(Time t, const Cell&, ActionId action, const Cell&) override {
    world_.submit(id_, t, action);
  }
  std::optional<RobotArrival> arrival(Time t) override { return world_.arrival(id_, t); }

 private:
  KinematicWorld& world_;
  AgentId id_;
};

}  // namespace dtpp
