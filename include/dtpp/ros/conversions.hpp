#pragma once
// Conversions between the grid and the ROS map frame: cell [x, y] is centred at
// ((x + 0.5) c, (y + 0.5) c) metres, c = cell size. Header-only.

#include <dtpp/Box.h>
#include <dtpp/GridCell.h>
#include <dtpp/RobotCommand.h>
#include <geometry_msgs/Point.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/OccupancyGrid.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "dtpp/core/grid_world.hpp"
#include "dtpp/ros/ros_names.hpp"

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
  m.header.frame_id = ros_names::kMapFrame;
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

/// The grid as a nav_msgs/OccupancyGrid in `map` (resolution c, origin (0, 0), cell [x, y] at
/// data[y * width + x]): known obstacles 100, free cells 0. Uncertain cells: -1 (unknown) when
/// `blocked_probability` is empty, else round(100 P(blocked)) from its value per uncertain cell
/// (the team belief's marginals). Throws std::invalid_argument for a probability list of the
/// wrong size.
inline nav_msgs::OccupancyGrid occupancyGrid(const GridWorld& w, double cell_size,
                                             const std::vector<double>& blocked_probability = {}) {
  if (!blocked_probability.empty() &&
      static_cast<int>(blocked_probability.size()) != w.numUncertain())
    throw std::invalid_argument("occupancyGrid: one probability per uncertain cell needed");
  nav_msgs::OccupancyGrid g;
  g.header.frame_id = ros_names::kMapFrame;
  g.info.resolution = static_cast<float>(cell_size);
  g.info.width = static_cast<std::uint32_t>(w.width());
  g.info.height = static_cast<std::uint32_t>(w.height());
  g.info.origin.orientation.w = 1.0;
  g.data.assign(static_cast<size_t>(w.width()) * w.height(), 0);
  for (int y = 0; y < w.height(); ++y)
    for (int x = 0; x < w.width(); ++x)
      if (w.kind({x, y}) == CellKind::kObstacle) g.data[y * w.width() + x] = 100;
  for (int i = 0; i < w.numUncertain(); ++i) {
    const Cell c = w.uncertainCell(i);
    const double p = blocked_probability.empty() ? -0.01 : blocked_probability[i];
    g.data[c.y * w.width() + c.x] =
        static_cast<std::int8_t>(std::lround(100.0 * std::clamp(p, -0.01, 1.0)));
  }
  return g;
}

}  // namespace dtpp::ros_conv
