#pragma once
// The PhysicsWorld (dtpp_sim) of a scenario, seen through plain types for simulator_node.
//
// Why a separate layer: the ROS messages live in namespace dtpp like the libraries, and the
// messages dtpp/RobotCommand and dtpp/Contact have the same names as dtpp_sim's RobotCommand and
// Contact structs (include/dtpp/sim/sim_types.hpp), so no translation unit can include both. This
// header includes neither the sim headers nor ROS; physics_bridge.cpp includes only the former.
//
// Grid to physics: border walls, '#' cells as static boxes, uncertain cells as boxes that exist
// while blocked (initially the scenario's true state), cell [x, y] centred at
// ((x + 0.5) c, (y + 0.5) c). Robots start at rest at their start cells' centres; kind from the
// scenario's `kind` field ("segway": wheeled inverted pendulum with the MPC, "turtlebot":
// differential drive with the PID). Deterministic; not thread-safe.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "dtpp/core/scenario.hpp"

namespace dtpp {

class PhysicsWorld;

struct PhysicsBridgeOptions {
  double cell_size = 1.0;        ///< c [m].
  double dt = 0.001;             ///< Physics step [s]; must divide the controllers' periods.
  bool quick_step = false;       ///< ODE's iterative dWorldQuickStep instead of dWorldStep.
  std::string segway_config;     ///< launch_scripts/config/segway.yaml; empty = built-in defaults.
  std::string turtlebot_config;  ///< launch_scripts/config/turtlebot.yaml; empty = defaults.
  double initial_yaw = 0.0;      ///< Heading of every robot at start [rad] (0 = +x, east).
};

/// base_link of a robot in the map frame (the axle midpoint; see docs/simulator.md, "Frames").
struct PhysicsPose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();               ///< [m]
  Eigen::Vector4d orientation_wxyz{1.0, 0.0, 0.0, 0.0};             ///< unit quaternion
  Eigen::Vector3d linear_velocity_body = Eigen::Vector3d::Zero();   ///< [m/s], in base_link
  Eigen::Vector3d angular_velocity_body = Eigen::Vector3d::Zero();  ///< [rad/s], in base_link
  bool in_terminal_box = false;  ///< Axle midpoint inside C_f of the command in force.
};

enum class PhysicsContactKind { kRobotRobot, kRobotObstacle, kRobotGround };

/// A contact onset: a pair that started touching in one physics step.
struct PhysicsContact {
  double time = 0.0;  ///< Simulated time [s].
  PhysicsContactKind kind = PhysicsContactKind::kRobotRobot;
  AgentId robot_a = 0;          ///< The lower id for robot-robot.
  AgentId robot_b = -1;         ///< The other robot, -1 otherwise.
  Cell obstacle_cell{-1, -1};   ///< Robot-obstacle: the cell; {-1, -1} = border wall.
  bool uncertain_cell = false;  ///< The obstacle is a (blocked) uncertain cell.
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< One contact point [m].
  double depth = 0.0;                                  ///< Deepest penetration [m].
};
const char* physicsContactKindName(PhysicsContactKind k);

struct PhysicsRobotStats {
  double max_state_box_violation = 0.0;  ///< Largest distance outside C [m].
  bool fallen = false;                   ///< Ever beyond the Segway's fall pitch.
  long mpc_fallbacks = 0;                ///< Segway MPC steps that applied a fallback.
  long mpc_steps = 0;                    ///< Segway MPC steps (control instants).
  double mpc_seconds = 0.0;              ///< Wall time inside the MPC [s] (statistics only).
};

class PhysicsBridge {
 public:
  /// Throws InputError for a bad configuration file (naming file, field and value) and
  /// std::invalid_argument when the physics rejects the world (e.g. a dt that does not divide
  /// the control periods).
  PhysicsBridge(const Scenario& scenario, const PhysicsBridgeOptions& options);
  ~PhysicsBridge();
  PhysicsBridge(const PhysicsBridge&) = delete;
  PhysicsBridge& operator=(const PhysicsBridge&) = delete;

  /// The paper's low-level command of one step (Section VI): waypoint x* = centre of `to`,
  /// C = box(from) U box(to), C_f = box(to). A new `sequence` starts a new step (the Segway MPC
  /// restarts its terminal horizon). Throws std::out_of_range for an unknown id.
  void commandMove(AgentId id, const Cell& from, const Cell& to, long sequence);

  /// True state of an uncertain cell: its box exists in the physics exactly while blocked.
  /// Throws std::invalid_argument if `cell` is not an uncertain cell.
  void setUncertainBlocked(const Cell& cell, bool blocked);
  bool uncertainBlocked(const Cell& cell) const;
  /// Whether ODE currently has an obstacle body at `cell` (known or blocked uncertain).
  bool obstaclePresent(const Cell& cell) const;

  /// One physics step of dt (controllers run at their periods inside).
  void step();
  double time() const;  ///< Simulated time [s] = stepCount() dt.
  long stepCount() const;
  double dt() const;

  /// Throws std::out_of_range for an unknown id.
  PhysicsPose pose(AgentId id) const;
  PhysicsRobotStats stats(AgentId id) const;
  std::vector<PhysicsContact> takeContactOnsets();
  long contactOnsetCount(PhysicsContactKind kind) const;

 private:
  double cell_size_;        ///< options.cell_size [m].
  Eigen::Vector2d origin_;  ///< The scenario's map origin (frame.origin_x, origin_y) [m].
  std::unique_ptr<PhysicsWorld> world_;
};

}  // namespace dtpp
