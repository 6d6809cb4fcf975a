#pragma once
// The planner's view of its robot: send the step's command, learn when the robot has reached its
// target box and what it observed. Implemented over ROS topics by the planner node and directly
// over a KinematicWorld in tests.

#include <optional>

#include "dtpp/runtime/kinematic_world.hpp"

namespace dtpp {

class RobotLink {
 public:
  virtual ~RobotLink() = default;
  /// The command of step t: from `from` take `action` towards `target` (= from for IDLE).
  virtual void command(Time t, const Cell& from, ActionId action, const Cell& target) = 0;
  /// Non-blocking: the arrival for step t once the robot is in its target box (or knows it
  /// cannot enter it) and has its observation.
  virtual std::optional<RobotArrival> arrival(Time t) = 0;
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
