#pragma once
// Conversions between the grid and the ROS map frame: cell [x, y] is centred at
// ((x + 0.5) c, (y + 0.5) c) metres, c = cell size. Header-only.

#include <dtpp/Box.h>
#include <dtpp/GridCell.h>
#include <dtpp/RobotCommand.h>
#include <geometry_msgs/Point.h>

#include <algorithm>

#include "dtpp/core/grid_world.hpp"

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

inline geometry_msgs::Point cellCentre(const Cell& c, double size) {
  geometry_msgs::Point p;
  p.x = (c.x + 0.5) * size;
  p.y = (c.y + 0.5) * size;
  return p;
}

/// Box of a cell, or of the union of two (adjacent or equal) cells, metres.
inline dtpp::Box cellBox(const Cell& a, const Cell& b, double size) {
  dtpp::Box box;
  box.x_min = std::min(a.x, b.x) * size;
  box.x_max = (std::max(a.x, b.x) + 1) * size;
  box.y_min = std::min(a.y, b.y) * size;
  box.y_max = (std::max(a.y, b.y) + 1) * size;
  return box;
}

/// The RobotCommand of a step: waypoint = target centre, C = current U target, C_f = target.
inline dtpp::RobotCommand makeCommand(int robot, int step, const Cell& from, ActionId action,
                                      const Cell& target, double size) {
  dtpp::RobotCommand m;
  m.header.frame_id = "map";
  m.robot_id = robot;
  m.step = step;
  m.action = gridActionName(action);
  m.cell = toMsg(from);
  m.target = toMsg(target);
  m.waypoint = cellCentre(target, size);
  m.state_box = cellBox(from, target, size);
  m.terminal_box = cellBox(target, target, size);
  return m;
}

}  // namespace dtpp::ros_conv
