#pragma once
// The dtpp picture of one moment (the paper's Fig. 3 and Fig. 4 style): grid world with known
// obstacles as red blocks and uncertain cells as green blocks whose opacity is the belief that
// they are blocked, robots (Segway or turtlebot shapes) with their ids, goal pentagons with the
// steps left before tf, commitment lines from robots to their tasks' goals, planned next cells
// and a legend. GridSceneState is the semantic input, filled from a trace (trace_scene.hpp) or,
// live, from the planners' messages; buildGridScene turns it into markers, the same markers a
// live node publishes as a MarkerArray.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "dtpp/core/grid_world.hpp"
#include "dtpp/core/types.hpp"
#include "dtpp/render/camera.hpp"
#include "dtpp/render/scene.hpp"

namespace dtpp {

enum class RobotKind { kSegway, kTurtlebot };

/// "segway" or "turtlebot"; throws InputError(source, field, value) for anything else.
RobotKind parseRobotKind(const std::string& kind, const std::string& source,
                         const std::string& field);

struct RobotView {
  AgentId id = 0;
  RobotKind kind = RobotKind::kSegway;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< Metres, map frame.
  double yaw = 0.0;                                    ///< Heading (rad), 0 = +x.
  std::optional<TaskId> commitment;                    ///< Empty: idle.
  std::optional<Cell> next_cell;                       ///< Planned next cell, if known.
  /// Palette entry (robotColor). trace_scene.hpp uses the agent's rank in the scenario, so a
  /// robot keeps its colour in every frame and when others are missing.
  int color_index = 0;
};

struct TaskView {
  TaskId id = 0;
  std::vector<Cell> goal;
  int time_left = 0;  ///< tf - t.
  /// P(real goal) per goal cell, drawn as the goal's opacity (uncertain goal candidates); empty
  /// or shorter than `goal`: 1 for the rest.
  std::vector<double> goal_belief;
};

struct GridSceneState {
  GridWorld world;
  double cell_size = 1.0;  ///< Metres per cell.
  /// Map-frame corner of cell [0, 0] [m] (Scenario::frame's origin); robot positions are in the
  /// map frame, so a map_server scenario draws where its map says.
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  std::vector<double> belief;  ///< P(blocked) per uncertain cell (GridWorld order), in [0, 1].
  std::vector<RobotView> robots;
  std::vector<TaskView> tasks;
  Time t = 0;
  std::string name;  ///< Scenario name, shown in the subtitle.
};

enum class Theme {
  kRviz,   ///< rviz's dark background, light grid.
  kPaper,  ///< White background for printed figures.
};

/// "rviz" or "paper"; throws InputError(source, field, value) otherwise.
Theme parseTheme(const std::string& name, const std::string& source, const std::string& field);

struct SceneStyle {
  Theme theme = Theme::kRviz;
  bool legend = true;
  bool robot_labels = true;    ///< Robot ids as text.
  bool goal_labels = true;     ///< Time left (and task id) above goals.
  bool belief_labels = false;  ///< Belief value above every uncertain cell.
  bool commitments = true;     ///< Lines from robots to their tasks' goals.
  bool next_cells = true;      ///< Outlines and arrows for the planned next cells.
  double block_height = 0.5;   ///< Obstacle / uncertain block height, in cells.
  int grid_margin_cells = 2;   ///< Ground grid cells beyond the world on each side.
  std::string title;           ///< Empty: "t = <t>".
};

/// Colours of the semantic classes (also used by tests that read pixels back).
struct SceneColors {
  static Rgba obstacle() { return rgba8(200, 30, 30); }
  static Rgba uncertain() { return rgba8(20, 200, 40); }
  static Rgba goal() { return rgba8(250, 200, 20); }
};

/// Centre of cell c at height z, metres: ((x + 0.5) s, (y + 0.5) s, z).
Eigen::Vector3d cellCenter(const Cell& c, double cell_size, double z = 0.0);

/// Builds the scene. Throws InputError (source "scene", field "belief") if belief does not have
/// one value in [0, 1] per uncertain cell.
Scene buildGridScene(const GridSceneState& state, const SceneStyle& style = {});

/// rviz-like defaults: the oblique Orbit view (yaw -1.35 rad, pitch 0.9 rad: from the south, a
/// little east) or TopDownOrtho, looking at the centre of the grid, auto-fitted.
CameraParams defaultGridCamera(const GridSceneState& state, CameraMode mode);

}  // namespace dtpp
