#pragma once
// The planner's view of its robot: send the step's command, learn when the robot has reached its
// target box and what it observed. Implemented over ROS topics by the planner node and directly
// over a KinematicWorld in tests (KinematicRobotLink, kinematic_world.hpp).

#include <optional>

#include "dtpp/core/types.hpp"

namespace dtpp {

/// What a robot learns when step t completes: its cell at t + 1 and its observation o_{t+1}.
struct RobotArrival {
  Time step = 0;
  Cell cell;
  ObsId observation = 0;
};

class RobotLink {
 public:
  virtual ~RobotLink() = default;
  /// The command of step t: from `from` take `action` towards `target` (= from for IDLE).
  virtual void command(Time t, const Cell& from, ActionId action, const Cell& target) = 0;
  /// Non-blocking: the arrival for step t once the robot is in its target box (or knows it
  /// cannot enter it) and has its observation.
  virtual std::optional<RobotArrival> arrival(Time t) = 0;
};

}  // namespace dtpp
