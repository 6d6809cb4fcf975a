#pragma once
// The dtpp scene as visualization_msgs/MarkerArray for rviz (topic /dtpp/markers, frame `map`):
// the same markers the offline renderer draws (render/grid_scene.hpp, issue 8), split into layers
// so that the node that knows a piece of state publishes it:
//  - world layer (belief owner, e.g. the lowest-id planner, or a trace player): floor tiles,
//    known obstacles (red), uncertain cells (green, alpha = P(blocked), the belief marginal of
//    the paper's b in B_E), optional belief labels, optional true state of the uncertain cells,
//    and the `scene_info` title text ("t = 3", scenario name);
//  - task layer: goal pentagons with the steps left before tf (paper's Fig. 3 and Fig. 4);
//  - robot layer: robot shapes with ids, commitment lines to the committed task's goal, planned
//    next cells.
// Namespaces are those of docs/render.md plus `truth` and `scene_info` (docs/render_live.md).
// SceneMarker <-> Marker conversion copies the fields one to one (SceneMarker mirrors Marker).
// Units: metres, radians, map frame.

#include <visualization_msgs/MarkerArray.h>

#include <Eigen/Core>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "dtpp/core/belief.hpp"
#include "dtpp/core/loop/task_book.hpp"
#include "dtpp/core/scenario.hpp"
#include "dtpp/render/grid_scene.hpp"

namespace dtpp {

/// Namespace of the title marker: id 0 carries the title ("t = 3"), id 1 the scenario name.
/// rviz shows them as text north of the grid; snapshot_node turns them into its title overlay.
inline constexpr const char* kSceneInfoNs = "scene_info";
/// Namespace of the robots' legend labels ("R1 segway -> task 3"): one TEXT_VIEW_FACING marker
/// per robot (id = robot id) at the robot's centre. The shipped rviz config hides the namespace
/// (the robot_ids texts already name the robots); snapshot_node builds its legend from it.
inline constexpr const char* kLegendNs = "legend";
/// Namespace of the true state of the uncertain cells (a red cross on every truly blocked one).
inline constexpr const char* kTruthNs = "truth";

enum class SceneLayer { kWorld, kTasks, kRobots };

/// Which layer a namespace belongs to (robot_<id> parts, robot ids, footprints, legend labels,
/// commitments and next cells are robots; goal_* are tasks; everything else is world).
SceneLayer layerOfNamespace(const std::string& ns);

/// The markers of `layers` for a scene state: buildGridScene's markers filtered by layer, plus
/// the scene_info title (world layer), the truth crosses (world layer, when `true_blocked` has
/// one value per uncertain cell) and, per robot, its legend label as a `legend` text marker (never
/// text on a non-text marker: rviz warns "Non-empty text is ignored").
/// Throws InputError (source "scene", field "belief") like buildGridScene, and (field
/// "true_blocked") for a true state of the wrong size.
std::vector<SceneMarker> sceneLayerMarkers(const GridSceneState& state,
                                           const std::set<SceneLayer>& layers,
                                           const SceneStyle& style = {},
                                           const std::vector<bool>& true_blocked = {});

/// The `truth` marker alone (for a simulator, which knows the true environment but not the
/// belief): a red cross on every truly blocked uncertain cell; empty when none is blocked.
/// Throws InputError (source "scene", field "true_blocked") unless there is one value per
/// uncertain cell.
std::vector<SceneMarker> truthLayerMarkers(const Scenario& scenario,
                                           const std::vector<bool>& true_blocked,
                                           const SceneStyle& style = {});

/// A robot as a live node knows it.
struct LiveRobot {
  AgentId id = 0;
  std::optional<Cell> cell;                 ///< Grid cell (drawn at its centre) ...
  std::optional<Eigen::Vector2d> position;  ///< ... or a metric position (m, map), which wins.
  std::optional<double> yaw;                ///< Heading (rad); default: towards next_cell, else +x.
  std::optional<TaskId> commitment;         ///< Empty: idle.
  std::optional<Cell> next_cell;            ///< Planned next cell (e.g. the target of a_t).
};

/// Builds the renderer's state from live data: kinds and colours from the scenario's agents (a
/// robot keeps its colour index = its rank in the scenario), `belief` = P(blocked) per uncertain
/// cell (empty: the priors). Throws InputError (source "scene") for an unknown robot id, a robot
/// without cell or position, or a cell outside the grid.
GridSceneState liveSceneState(const Scenario& scenario, const std::vector<double>& belief,
                              const std::vector<LiveRobot>& robots,
                              const std::vector<TaskView>& tasks, Time t);

/// P(blocked) of every uncertain cell under a belief over E (blockedMarginal).
std::vector<double> beliefMarginals(const Belief& belief, int num_uncertain);
/// The tasks alive at t in a task book, with time_left = tf - t.
std::vector<TaskView> taskViews(const std::map<TaskId, ActiveTask>& tasks, Time t);
/// The same with each task's goal candidates (issue 17) after its certain goal cells, each with
/// P(real goal) under the team belief over E (bit numUncertain() + j is candidate j).
std::vector<TaskView> taskViews(const std::map<TaskId, ActiveTask>& tasks, Time t,
                                const GridWorld& world, const Belief& belief);

/// One SceneMarker as a Marker: header (frame "map", `stamp`), ns, id, type, action ADD, pose,
/// scale, colour, points, colours, text; lifetime 0 (forever), frame_locked false.
visualization_msgs::Marker toMarkerMsg(const SceneMarker& marker, const ros::Time& stamp);
/// The reverse (pose taken as is: the caller transforms it into the fixed frame first). Returns
/// nothing for a type that is not a visualization_msgs/Marker type (0..11).
std::optional<SceneMarker> fromMarkerMsg(const visualization_msgs::Marker& marker);

/// Keeps rviz in step with one publisher's markers without DELETEALL (which would also erase
/// other nodes' markers on the shared topic): every update re-sends all current markers as ADD
/// (so the latched last message is a complete picture) and a DELETE for every (ns, id) this
/// layer sent before that is gone now.
class MarkerLayer {
 public:
  visualization_msgs::MarkerArray update(const std::vector<SceneMarker>& markers,
                                         const ros::Time& stamp);
  /// DELETEs for everything this layer has shown.
  visualization_msgs::MarkerArray clear(const ros::Time& stamp);

 private:
  std::set<std::pair<std::string, int>> shown_;
};

}  // namespace dtpp
