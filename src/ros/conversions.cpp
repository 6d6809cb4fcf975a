#include "dtpp/ros/conversions.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dtpp/core/grid_map.hpp"
#include "dtpp/core/grid_world.hpp"

namespace dtpp::ros_conv {

void requireAxisAligned(const MapFrame& frame, const std::string& source) {
  if (frame.origin_yaw != 0.0)
    throw std::invalid_argument(source + ": the map origin's yaw " +
                                std::to_string(frame.origin_yaw) +
                                " is not supported (rotated grids); use a map with yaw 0");
}

geometry_msgs::Point cellCentre(const Cell& c, const MapFrame& frame) {
  const std::array<double, 2> xy = frame.cellCentre(c);
  geometry_msgs::Point p;
  p.x = xy[0];
  p.y = xy[1];
  return p;
}

dtpp::Box cellBox(const Cell& a, const Cell& b, const MapFrame& frame) {
  const double r = frame.resolution;
  dtpp::Box box;
  box.x_min = frame.origin_x + std::min(a.x, b.x) * r;
  box.x_max = frame.origin_x + (std::max(a.x, b.x) + 1) * r;
  box.y_min = frame.origin_y + std::min(a.y, b.y) * r;
  box.y_max = frame.origin_y + (std::max(a.y, b.y) + 1) * r;
  return box;
}

dtpp::RobotCommand makeCommand(int robot, int step, const Cell& from, ActionId action,
                               const Cell& target, const MapFrame& frame) {
  dtpp::RobotCommand m;
  m.header.frame_id = ros_names::kMapFrame;
  m.robot_id = robot;
  m.step = step;
  m.action = gridActionName(action);
  m.cell = toMsg(from);
  m.target = toMsg(target);
  m.waypoint = cellCentre(target, frame);
  m.state_box = cellBox(from, target, frame);
  m.terminal_box = cellBox(target, target, frame);
  return m;
}

nav_msgs::OccupancyGrid occupancyGrid(const GridWorld& w, const MapFrame& frame,
                                      const std::vector<double>& blocked_probability) {
  if (!blocked_probability.empty() &&
      static_cast<int>(blocked_probability.size()) != w.numUncertain())
    throw std::invalid_argument("occupancyGrid: one probability per uncertain cell needed");
  nav_msgs::OccupancyGrid g;
  g.header.frame_id = ros_names::kMapFrame;
  g.info.resolution = static_cast<float>(frame.resolution);
  g.info.width = static_cast<std::uint32_t>(w.width());
  g.info.height = static_cast<std::uint32_t>(w.height());
  g.info.origin.position.x = frame.origin_x;
  g.info.origin.position.y = frame.origin_y;
  g.info.origin.orientation.z = std::sin(0.5 * frame.origin_yaw);
  g.info.origin.orientation.w = std::cos(0.5 * frame.origin_yaw);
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
