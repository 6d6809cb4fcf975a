#pragma once
// Recognisable robot shapes built from primitive markers, at real sizes (reference:
// shared robot_models.md): a Segway (two 0.195 m wheels on a 0.5 m track, a platform, an upright
// body and handlebar) and a TurtleBot 2 (Kobuki disc base 0.354 m across, plates on standoffs).
// `scale` shrinks the shape when cells are smaller than the robot.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "dtpp/render/color.hpp"
#include "dtpp/render/scene.hpp"

namespace dtpp {

/// Appends the Segway's markers: ground position (metres), heading yaw (rad, the wheels' axle is
/// perpendicular to it), body colour. Returns the height of the top (metres) for labels.
double appendSegwayMarkers(std::vector<SceneMarker>& out, const std::string& ns, int first_id,
                           const Eigen::Vector2d& position, double yaw, const Rgba& color,
                           double scale = 1.0);
/// Appends the turtlebot's markers; returns the height of the top (metres).
double appendTurtlebotMarkers(std::vector<SceneMarker>& out, const std::string& ns, int first_id,
                              const Eigen::Vector2d& position, double yaw, const Rgba& color,
                              double scale = 1.0);

/// Footprint widths (metres, unscaled) used to choose `scale` for a cell size.
constexpr double kSegwayFootprint = 0.62;
constexpr double kTurtlebotFootprint = 0.354;

}  // namespace dtpp
