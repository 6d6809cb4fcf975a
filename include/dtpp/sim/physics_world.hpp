#pragma once
// ODE (Open Dynamics Engine) world of the physics simulator (issue 7): a ground plane, the grid's
// border walls and known obstacles as static boxes, uncertain-cell obstacles that exist exactly
// while their state is "blocked", and robots of two kinds with their low-level controllers:
//   - Segway: chassis body above the axle and two driven wheels on hinge joints, wheel torques
//     K u_i with |u_i| limited, the physical parameters of the reduced model (SegwayModel),
//     driven by SegwayMpc (paper eq. (MPC)) at its control period;
//   - Turtlebot: base with two wheels on velocity-controlled hinge motors and two casters,
//     driven by TurtlebotPid (unicycle model).
// The world keeps a simulated clock (integer steps of dt) and reports every robot-robot,
// robot-obstacle and robot-ground (fall) contact found by ODE's collision detection.
//
// Deterministic: no threads, no wall clock in the dynamics; identical calls give bit-identical
// states. Not thread-safe; use one PhysicsWorld per thread.

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "dtpp/core/grid_world.hpp"
#include "dtpp/core/types.hpp"
#include "dtpp/sim/robot_config.hpp"
#include "dtpp/sim/segway_mpc.hpp"
#include "dtpp/sim/sim_types.hpp"

namespace dtpp {

/// The grid as the physics needs it (cell [x, y]: x column from the left, y row from the bottom).
struct GridDescription {
  int width = 0;
  int height = 0;
  double cell_size = 1.0;                            ///< c [m].
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  ///< Map-frame corner of cell [0, 0] [m].
  std::vector<Cell> obstacles;                       ///< Known obstacles.
  std::vector<Cell> uncertain;                       ///< Uncertain cells.
  std::vector<bool> uncertain_blocked;               ///< Initial true state of each uncertain cell.

  GridFrame frame() const { return {cell_size, origin}; }
};

struct PhysicsWorldParams {
  double dt = 0.001;               ///< Physics step [s].
  double gravity = 9.81;           ///< [m/s^2].
  double obstacle_height = 1.0;    ///< Height of walls and obstacle boxes [m].
  double wall_thickness = 0.2;     ///< Border walls, outside the grid [m].
  double contact_erp = 0.2;        ///< ODE contact error reduction.
  double contact_cfm = 1e-5;       ///< ODE contact constraint force mixing (softness).
  double obstacle_friction = 0.3;  ///< Friction of robot-obstacle and robot-robot contacts.
  int max_contacts_per_pair = 4;
  bool quick_step = false;  ///< dWorldQuickStep (iterative) instead of dWorldStep.
};

/// Per-robot statistics accumulated since the robot was added.
struct RobotStats {
  /// Largest distance [m] of the axle midpoint outside the state box C of the command in force.
  double max_state_box_violation = 0.0;
  long control_steps = 0;
  long mpc_solved = 0, mpc_shifted_plan = 0, mpc_balance = 0;  ///< Segway only.
  int mpc_max_qp_iterations = 0;
  double mpc_max_solve_seconds = 0.0;  ///< Wall time (statistics only).
  double mpc_total_solve_seconds = 0.0;
  bool ever_fallen = false;
};

class PhysicsWorld {
 public:
  /// Throws std::invalid_argument for an empty grid, a cell size <= 0, cells outside the grid,
  /// mismatched uncertain_blocked, or a dt <= 0 that does not divide the controllers' periods.
  PhysicsWorld(const GridDescription& grid, const PhysicsWorldParams& params,
               const SegwayConfig& segway, const TurtlebotConfig& turtlebot);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  /// Adds a robot with its axle midpoint at the centre of `cell`, heading `yaw` [rad], at rest.
  /// A Segway starts at pitch psi_eq + pitch_offset [rad] (a release disturbance); ignored for
  /// turtlebots. Its initial command holds it in `cell`. Throws std::invalid_argument for a
  /// duplicate id or a cell outside the grid or on a known obstacle.
  void addRobot(RobotKind kind, AgentId id, const Cell& cell, double yaw = 0.0,
                double pitch_offset = 0.0);

  /// Installs a command (takes effect at the robot's next control instant).
  /// Throws std::out_of_range for an unknown id.
  void setCommand(AgentId id, const RobotCommand& command);
  const RobotCommand& command(AgentId id) const;

  /// Sets the true state of an uncertain cell; its obstacle box exists exactly while blocked.
  /// Throws std::invalid_argument if `cell` is not an uncertain cell.
  void setUncertainBlocked(const Cell& cell, bool blocked);
  bool uncertainBlocked(const Cell& cell) const;
  /// Whether an obstacle body is present in the physics at `cell` (known obstacle, or blocked
  /// uncertain cell). Independent of uncertainBlocked(): it queries ODE's geometry state.
  bool obstaclePresent(const Cell& cell) const;

  /// One physics step of dt: controllers whose period starts now compute, torques and motor
  /// targets are applied, collisions are detected and the world is integrated.
  void step();
  /// Steps until `seconds` more of simulated time have passed (rounded to whole steps).
  void advance(double seconds);
  double time() const;
  long stepCount() const;
  double dt() const;

  std::vector<AgentId> robotIds() const;  ///< Sorted.
  /// Throws std::out_of_range for an unknown id.
  RobotState robotState(AgentId id) const;
  const RobotStats& robotStats(AgentId id) const;
  /// Segway's reduced-model state measured from the ODE bodies (nullptr-safe: throws
  /// std::invalid_argument for a turtlebot).
  SegwayModel::State segwayState(AgentId id) const;
  /// The last MPC step result of a Segway.
  const MpcStepResult& lastMpcResult(AgentId id) const;

  /// Pairs in contact during the last step, sorted, one entry per pair.
  const std::vector<Contact>& contacts() const;
  /// Pairs that started touching since the previous call (a contact "onset": the pair was not in
  /// contact in the step before). Onsets are also counted in contactOnsetCount().
  std::vector<Contact> takeContactOnsets();
  long contactOnsetCount(ContactKind kind) const;
  /// Informational messages ODE emitted in this process (e.g. recovered LCP failures).
  static long odeMessageCount();

  /// Test hook: overrides a turtlebot's controller with fixed wheel twist (v, omega) until
  /// cleared with clearTwistOverride(). Throws std::invalid_argument for a Segway.
  void setTwistOverride(AgentId id, double v, double omega);
  void clearTwistOverride(AgentId id);
  /// Test hook: overrides a Segway's MPC with fixed wheel commands u (then saturated to
  /// motor_input_limit) until clearInputOverride(). Throws std::invalid_argument for a turtlebot.
  void setInputOverride(AgentId id, const SegwayModel::Input& u);
  void clearInputOverride(AgentId id);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dtpp
