#pragma once
// Scenario files (YAML): the grid world, the model parameters, the agents and the tasks. The
// format is documented in README.md ("Scenario files"); every error names the file, the field and
// the value.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dtpp/core/grid_map.hpp"
#include "dtpp/core/grid_world.hpp"
#include "dtpp/core/task.hpp"

namespace dtpp {

struct AgentSpec {
  AgentId id = 0;
  Cell start;
  std::string kind = "segway";  ///< "segway" or "turtlebot" (used by the simulators).
};

/// Keeps `tasks_alive` tasks alive at all times with random goals and horizons (paper's turtlebot
/// experiment).
struct TaskGeneratorSpec {
  int tasks_alive = 2;
  int horizon_min = 5;
  int horizon_max = 9;
  std::vector<double> reward = {0, 10, 18};
  std::vector<AgentId> candidates;  ///< Empty: every agent.
  int goal_size = 1;                ///< Cells per goal set (a square-ish patch of free cells).
  std::uint64_t seed = 1;
  /// Secondary objective of the generated tasks (the scenario's planner.secondary).
  SecondaryObjective secondary = SecondaryObjective::kMoves;
};

/// Planner settings shared by the offline loop and the planner nodes.
struct PlannerParams {
  int lookahead = 3;                 ///< Local-resolution horizon T.
  int max_iterations = 50;           ///< Max-sum iterations per step.
  double damping = 0.0;              ///< Max-sum message damping in [0, 1).
  double candidate_threshold = 0.0;  ///< Agents with V_G <= threshold are not candidates.
  int max_candidates = 8;            ///< Cap on |J_k|.
  int max_belief_points = 64;        ///< PBVI belief points.
  /// Default secondary objective of the scenario's tasks (a task's `secondary` overrides it).
  SecondaryObjective secondary = SecondaryObjective::kMoves;
};

struct Scenario {
  std::string name;
  std::string source_file;
  double cell_size = 1.0;  ///< Metres per grid cell (ROS layer and simulators).
  /// Cell-to-metre mapping: a map_server map's origin and yaw, else origin 0; resolution is
  /// cell_size. Use frame.cellCentre() rather than (x + 0.5) * cell_size.
  MapFrame frame;
  GridWorld world;
  GridModelParams model;
  PlannerParams planner;
  std::vector<AgentSpec> agents;
  std::vector<TaskSpec> tasks;
  std::optional<TaskGeneratorSpec> task_generator;

  const AgentSpec* agent(AgentId id) const;
  const TaskSpec* task(TaskId id) const;
};

/// Loads and validates a scenario file. Throws InputError naming file, field and value.
Scenario loadScenario(const std::string& path);
/// Same from YAML text; `source_name` is used in error messages.
Scenario parseScenario(const std::string& yaml_text, const std::string& source_name);

}  // namespace dtpp
