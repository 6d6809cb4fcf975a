#pragma once
// Conversions between the planning grid and ROS messages in the map frame. Cell [x, y] is the
// square of side frame.resolution whose lower-left corner is frame.origin + (x, y) resolution
// (the scenario's MapFrame: a map_server map's origin, else 0), so that commands, tf, markers
// and the OccupancyGrid put a cell where the map says. Only axis-aligned grids (origin yaw 0)
// give axis-aligned cell boxes: requireAxisAligned() says so clearly at start-up.

#include <dtpp/Box.h>
#include <dtpp/GridCell.h>
#include <dtpp/RobotCommand.h>
#include <geometry_msgs/Point.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/OccupancyGrid.h>

#include <string>
#include <vector>

#include "dtpp/core/types.hpp"
#include "dtpp/ros/ros_names.hpp"

namespace dtpp {
class GridWorld;
struct MapFrame;
}  // namespace dtpp

namespace dtpp::ros_conv {

inline dtpp::GridCell toMsg(const Cell& c) {
  dtpp::GridCell m;
  m.x = c.x;
  m.y = c.y;
  return m;
}
inline Cell fromMsg(const dtpp::GridCell& m) {
  return {m.x, m.y};
}

/// Throws std::invalid_argument naming `source` when the grid is rotated in the map frame
/// (origin yaw != 0): cell boxes, the simulators and the renderer assume axis-aligned cells.
void requireAxisAligned(const MapFrame& frame, const std::string& source);

/// Map-frame centre of a cell [m], z = 0.
geometry_msgs::Point cellCentre(const Cell& c, const MapFrame& frame);

/// Box of a cell, or of the union of two (adjacent or equal) cells, map frame [m].
dtpp::Box cellBox(const Cell& a, const Cell& b, const MapFrame& frame);

/// The RobotCommand of a step: waypoint = target centre, C = current U target, C_f = target.
dtpp::RobotCommand makeCommand(int robot, int step, const Cell& from, ActionId action,
                               const Cell& target, const MapFrame& frame);

/// Height of base_link (the axle midpoint) above the floor for a scenario agent kind: the wheel
/// radius, 0.033 m for "turtlebot" (TurtleBot3 Burger, as simulated), else 0.195 m (Segway);
/// robot_models.md, urdf/.
inline double axleHeight(const std::string& kind) {
  return kind == "turtlebot" ? 0.033 : 0.195;
}

/// The identity map -> `odom_frame` (the simulators' odometry does not drift; REP 105).
inline geometry_msgs::TransformStamped mapToOdom(const std::string& odom_frame) {
  geometry_msgs::TransformStamped t;
  t.header.frame_id = ros_names::kMapFrame;
  t.child_frame_id = odom_frame;
  t.transform.rotation.w = 1.0;
  return t;
}

/// The grid as a nav_msgs/OccupancyGrid in `map` (resolution and origin from `frame`, cell
/// [x, y] at data[y * width + x]): known obstacles 100, free cells 0. Uncertain cells: -1
/// (unknown) when `blocked_probability` is empty, else round(100 P(blocked)) from its value per
/// uncertain cell (the team belief's marginals). Throws std::invalid_argument for a probability
/// list of the wrong size.
nav_msgs::OccupancyGrid occupancyGrid(const GridWorld& w, const MapFrame& frame,
                                      const std::vector<double>& blocked_probability = {});

}  // namespace dtpp::ros_conv
