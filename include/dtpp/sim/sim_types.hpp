#pragma once
// Plain types shared by the physics world, the robot controllers and (later) the ROS wrapper.
// Units are SI throughout: metres, seconds, radians, kilograms. Positions are in the `map` frame
// (x east along grid columns, y north along grid rows, z up); grid cell [x, y] covers
// [x c, (x + 1) c] x [y c, (y + 1) c] for cell size c.

#include <Eigen/Core>
#include <algorithm>

#include "dtpp/core/types.hpp"

namespace dtpp {

/// Axis-aligned rectangle in the map frame [m]. Used for the paper's state box C and terminal
/// box C_f (Section VI, eq. (MPC)).
struct Box2 {
  double x_min = 0.0, x_max = 0.0, y_min = 0.0, y_max = 0.0;

  bool contains(const Eigen::Vector2d& p) const {
    return p.x() >= x_min && p.x() <= x_max && p.y() >= y_min && p.y() <= y_max;
  }
  /// Distance [m] from p to the box (0 inside): the "violation" of a box constraint.
  double violation(const Eigen::Vector2d& p) const {
    const double dx = std::max({x_min - p.x(), 0.0, p.x() - x_max});
    const double dy = std::max({y_min - p.y(), 0.0, p.y() - y_max});
    return std::max(dx, dy);
  }
  /// The box shrunk by `margin` on every side; a box narrower than 2 margin collapses to its
  /// centre line instead of inverting.
  Box2 shrunk(double margin) const {
    Box2 b = *this;
    const double mx = std::min(margin, 0.5 * (x_max - x_min));
    const double my = std::min(margin, 0.5 * (y_max - y_min));
    b.x_min += mx;
    b.x_max -= mx;
    b.y_min += my;
    b.y_max -= my;
    return b;
  }
  Eigen::Vector2d clamp(const Eigen::Vector2d& p) const {
    return {std::clamp(p.x(), x_min, x_max), std::clamp(p.y(), y_min, y_max)};
  }
  Eigen::Vector2d centre() const { return {0.5 * (x_min + x_max), 0.5 * (y_min + y_max)}; }
  /// Smallest box holding both (for adjacent cells this is their union, the paper's C).
  static Box2 hull(const Box2& a, const Box2& b) {
    return {std::min(a.x_min, b.x_min), std::max(a.x_max, b.x_max), std::min(a.y_min, b.y_min),
            std::max(a.y_max, b.y_max)};
  }
};

/// The square of grid cell `cell` for cell size `c` [m].
inline Box2 cellBox(const Cell& cell, double c) {
  return {cell.x * c, (cell.x + 1) * c, cell.y * c, (cell.y + 1) * c};
}
/// Centre of grid cell `cell`: ((x + 0.5) c, (y + 0.5) c).
inline Eigen::Vector2d cellCentre(const Cell& cell, double c) {
  return {(cell.x + 0.5) * c, (cell.y + 0.5) * c};
}

/// Where the grid sits in the map frame (axis-aligned): cell [x, y] covers
/// [o_x + x c, o_x + (x + 1) c] x [o_y + y c, o_y + (y + 1) c] for cell size c and origin o (a
/// map_server map's origin; 0 for grids written in the scenario).
struct GridFrame {
  double cell_size = 1.0;                            ///< c [m].
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  ///< Lower-left corner of cell [0, 0] [m].

  Box2 box(const Cell& cell) const {
    const double c = cell_size;
    return {origin.x() + cell.x * c, origin.x() + (cell.x + 1) * c, origin.y() + cell.y * c,
            origin.y() + (cell.y + 1) * c};
  }
  Eigen::Vector2d centre(const Cell& cell) const {
    return {origin.x() + (cell.x + 0.5) * cell_size, origin.y() + (cell.y + 0.5) * cell_size};
  }
};

enum class RobotKind { kSegway, kTurtlebot };

/// One high-level command to a robot's low-level controller (paper Section VI): the waypoint x*,
/// the state constraint C (current cell box union next cell box) and the terminal constraint C_f
/// (next cell box). `sequence` identifies the command: a new value means "a new high-level step"
/// (the Segway MPC then restarts its terminal horizon); resending the same sequence is a no-op.
struct RobotCommand {
  Eigen::Vector2d waypoint = Eigen::Vector2d::Zero();  ///< x* [m], map frame.
  Box2 state_box;                                      ///< C [m].
  Box2 terminal_box;                                   ///< C_f [m].
  long sequence = 0;

  /// The paper's grid command for a move from `current` to `next`: C = box(current) U box(next),
  /// C_f = box(next), x* = `waypoint` (the caller's choice: the next cell's centre, or the
  /// midpoint of the next and the following cell's centres as in the authors' Segway code).
  static RobotCommand forMove(const Cell& current, const Cell& next,
                              const Eigen::Vector2d& waypoint, double cell_size, long sequence) {
    RobotCommand cmd;
    cmd.waypoint = waypoint;
    cmd.terminal_box = cellBox(next, cell_size);
    cmd.state_box = Box2::hull(cellBox(current, cell_size), cmd.terminal_box);
    cmd.sequence = sequence;
    return cmd;
  }
  /// The same in a grid placed by `frame`.
  static RobotCommand forMove(const Cell& current, const Cell& next,
                              const Eigen::Vector2d& waypoint, const GridFrame& frame,
                              long sequence) {
    RobotCommand cmd;
    cmd.waypoint = waypoint;
    cmd.terminal_box = frame.box(next);
    cmd.state_box = Box2::hull(frame.box(current), cmd.terminal_box);
    cmd.sequence = sequence;
    return cmd;
  }
};

/// Kinematic state of one robot as the ROS layer needs it (nav_msgs/Odometry, tf2).
struct RobotState {
  AgentId id = 0;
  RobotKind kind = RobotKind::kTurtlebot;
  /// Pose of base_link in the map frame: the axle midpoint (on the ground for a turtlebot, at
  /// axle height for a Segway) and the orientation of the chassis (w, x, y, z).
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector4d orientation_wxyz{1.0, 0.0, 0.0, 0.0};
  /// Twist of base_link expressed in base_link (the nav_msgs/Odometry convention) [m/s, rad/s].
  Eigen::Vector3d linear_velocity_body = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity_body = Eigen::Vector3d::Zero();
  double yaw = 0.0;            ///< theta [rad].
  double pitch = 0.0;          ///< psi [rad] (Segway: about the axle, positive = leaning forward).
  double forward_speed = 0.0;  ///< v [m/s] along the heading.
  double yaw_rate = 0.0;       ///< theta_dot [rad/s].
  double pitch_rate = 0.0;     ///< psi_dot [rad/s].
  bool in_terminal_box = false;  ///< Axle midpoint inside C_f of the current command.
  bool in_state_box = false;     ///< Axle midpoint inside C of the current command.
  bool fallen = false;           ///< Segway only: |psi - psi_eq| exceeded the fall threshold.
  Eigen::Vector2d planarPosition() const { return position.head<2>(); }
};

enum class ContactKind {
  kRobotRobot,     ///< Two robots touch (any parts).
  kRobotObstacle,  ///< A robot touches a wall, a known obstacle or a blocked uncertain cell.
  kRobotGround,    ///< A robot part other than its wheels and casters touches the ground (a fall).
};

/// A pair of things in contact during one physics step.
struct Contact {
  double time = 0.0;  ///< Simulated time at the end of the step [s].
  ContactKind kind = ContactKind::kRobotRobot;
  AgentId robot_a = 0;
  AgentId robot_b = -1;  ///< Second robot for kRobotRobot, -1 otherwise.
  /// Obstacle cell for kRobotObstacle; {-1, -1} for the border walls.
  Cell obstacle_cell{-1, -1};
  bool uncertain_cell = false;  ///< The obstacle is an uncertain cell (blocked at that time).
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< One contact point [m].
  double depth = 0.0;                                  ///< Deepest penetration of the pair [m].
};

const char* contactKindName(ContactKind kind);

}  // namespace dtpp
