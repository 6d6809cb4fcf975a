#pragma once
// The paper's grid world (Section V "Multi-robot system setup"): cells, known obstacles and
// uncertain cells, and the builder that turns it into a Momdp.
//
// Conventions: a cell is [x, y] with x the column from the left and y the row from the bottom
// (ROS map frame). States are the non-obstacle cells in order of increasing y, then x. Uncertain
// cell i is the i-th uncertain cell in the same order; environment e has bit i set when uncertain
// cell i is blocked, and observation o has bit i set when cell i is observed blocked.
// Uncertain goal candidates (tasks whose goal is uncertain) follow the uncertain cells in the
// environment: bit N_u + j set when candidate j is a real goal (observed as one, for o). They never
// block and never flip; only the tasks that list them read their bits.

#include <string>
#include <vector>

#include "dtpp/core/momdp.hpp"
#include "dtpp/core/types.hpp"

namespace dtpp {

/// Grid actions, in the order of the paper: N (+y), S (-y), W (-x), E (+x), IDLE.
namespace grid_action {
constexpr ActionId kNorth = 0;
constexpr ActionId kSouth = 1;
constexpr ActionId kWest = 2;
constexpr ActionId kEast = 3;
constexpr ActionId kIdle = 4;
constexpr int kCount = 5;
}  // namespace grid_action

/// "N", "S", "W", "E" or "IDLE".
const char* gridActionName(ActionId a);
/// Inverse of gridActionName; returns -1 for an unknown name.
ActionId parseGridAction(const std::string& name);
/// The cell an action aims at (the same cell for IDLE); may be outside the grid.
Cell actionTarget(const Cell& from, ActionId a);

enum class CellKind { kFree, kObstacle, kUncertain };

/// Parameters of the grid MOMDP. Defaults are the paper's numbers.
struct GridModelParams {
  /// Probability that a move leaves the robot in place although the target is free. The paper
  /// plans with 0.1 (Remark in Section V) and executes with 0.
  double move_failure_probability = 0.1;
  /// Probability that the observation of an uncertain cell is correct, indexed by the Manhattan
  /// distance d from the robot to the cell; beyond the list, accuracy_beyond applies.
  std::vector<double> accuracy_by_distance = {1.0, 1.0, 0.8};
  double accuracy_beyond = 0.5;
  /// Per-step probability that an uncertain cell flips, applied only while the robot is farther
  /// than flip_guard_distance from the cell.
  double flip_probability = 0.05;
  int flip_guard_distance = 2;
  /// Cost J of every action except IDLE.
  double move_cost = 1.0;
  /// Largest N_u + N_g (uncertain cells plus goal candidates) the builder accepts (|E| = 2^(N_u +
  /// N_g) grows the tables exponentially).
  int max_uncertain_cells = 6;
  /// Probability that the observation of a goal candidate is correct, by Manhattan distance (as
  /// accuracy_by_distance). The default sees a candidate only when standing on it.
  std::vector<double> goal_accuracy_by_distance = {1.0};
  double goal_accuracy_beyond = 0.5;

  /// Accuracy at Manhattan distance d.
  double accuracy(int d) const {
    return d < static_cast<int>(accuracy_by_distance.size()) ? accuracy_by_distance[d]
                                                             : accuracy_beyond;
  }
  /// Goal-candidate accuracy at Manhattan distance d.
  double goalAccuracy(int d) const {
    return d < static_cast<int>(goal_accuracy_by_distance.size()) ? goal_accuracy_by_distance[d]
                                                                  : goal_accuracy_beyond;
  }
};

/// A cell that may or may not be a task's real goal (an environment component like an uncertain
/// cell, but it never blocks and never flips).
struct GoalCandidate {
  Cell cell;
  double prior = 0.5;  ///< Prior probability that the cell is a real goal.
  bool truth = false;  ///< Whether it is (used by the world simulation, never by planners).
};

class GridWorld {
 public:
  GridWorld() = default;
  /// `kinds` and `truly_blocked` are indexed by y * width + x; `truly_blocked` matters only for
  /// uncertain cells (their true initial state), `prior_blocked` too (default 0.5).
  GridWorld(int width, int height, std::vector<CellKind> kinds, std::vector<bool> truly_blocked,
            std::vector<double> prior_blocked);

  int width() const { return width_; }
  int height() const { return height_; }
  bool inside(const Cell& c) const { return c.x >= 0 && c.y >= 0 && c.x < width_ && c.y < height_; }
  CellKind kind(const Cell& c) const { return kinds_[index(c)]; }

  int numStates() const { return static_cast<int>(state_cells_.size()); }
  /// State of a cell, or -1 for obstacles and cells outside the grid.
  StateId stateOf(const Cell& c) const { return inside(c) ? state_of_[index(c)] : -1; }
  const Cell& cellOf(StateId s) const { return state_cells_[s]; }

  int numUncertain() const { return static_cast<int>(uncertain_cells_.size()); }
  const Cell& uncertainCell(int i) const { return uncertain_cells_[i]; }
  /// Index of an uncertain cell, or -1.
  int uncertainIndexOf(const Cell& c) const { return inside(c) ? uncertain_of_[index(c)] : -1; }
  /// Prior probability that uncertain cell i is blocked.
  double priorBlocked(int i) const { return priors_[i]; }
  /// True initial state of uncertain cell i (used by the world simulation, never by planners).
  bool trulyBlocked(int i) const { return truth_[i]; }
  /// Environment index of the true initial state (goal candidates included).
  EnvId trueEnv() const;

  /// Replaces the goal candidates; each must be a free cell (not an obstacle, not uncertain).
  /// Throws ModelError otherwise.
  void setGoalCandidates(std::vector<GoalCandidate> candidates);
  int numGoalCandidates() const { return static_cast<int>(goal_candidates_.size()); }
  const GoalCandidate& goalCandidate(int j) const { return goal_candidates_[j]; }
  /// Environment bit of goal candidate j: N_u + j.
  int goalBit(int j) const { return numUncertain() + j; }
  /// N_u + N_g: the number of binary environment components (|E| = 2^that).
  int numEnvComponents() const { return numUncertain() + numGoalCandidates(); }

 private:
  size_t index(const Cell& c) const { return static_cast<size_t>(c.y) * width_ + c.x; }

  int width_ = 0, height_ = 0;
  std::vector<CellKind> kinds_;
  std::vector<StateId> state_of_;
  std::vector<int> uncertain_of_;
  std::vector<Cell> state_cells_, uncertain_cells_;
  std::vector<double> priors_;
  std::vector<bool> truth_;
  std::vector<GoalCandidate> goal_candidates_;
};

inline bool envBlocked(EnvId e, int i) {
  return ((e >> i) & 1) != 0;
}

/// Whether a robot in `from` executing `a` in environment `e` ends in the target cell when the move
/// does not fail: false for walls, obstacles, the border and blocked uncertain cells.
bool moveAllowed(const GridWorld& world, const Cell& from, ActionId a, EnvId e);

/// Builds the grid MOMDP exactly as the paper describes (see GridModelParams for the numbers).
/// Throws InputError-free ModelError if N_u exceeds params.max_uncertain_cells.
Momdp buildGridMomdp(const GridWorld& world, const GridModelParams& params);

}  // namespace dtpp
