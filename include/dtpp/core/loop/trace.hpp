#pragma once
// The trace schema (README "Trace format", docs/render.md): one JSON object per time t (JSON
// Lines). The writer side (TraceStep, produced by ClosedLoop and written by trace_io.hpp) and the
// read side (TraceRecord, read by trace_reader.hpp for the renderer and the checkers) are the two
// views of the same lines: a record keeps action names as text and optional fields optional, so
// that whoever uses it can name the file line of a bad value.

#include <optional>
#include <string>
#include <vector>

#include "dtpp/core/loop/task_book.hpp"
#include "dtpp/core/scenario.hpp"
#include "dtpp/core/types.hpp"

namespace dtpp {

/// One line of the trace (README, "Trace format"): the state at t, the actions that led to it,
/// and the plan made at t (commitments, next actions, expected pure rewards).
struct TraceRobot {
  AgentId id = 0;
  Cell cell;
  std::optional<ActionId> action;    ///< action of step t-1 (nullopt at t = 0)
  std::optional<TaskId> commitment;  ///< commitment decided at t
  ActionId next_action = 0;          ///< action decided at t
};
struct TraceTask {
  TaskSpec task;
  std::vector<AgentId> arrived;
  double expected_pure_reward = 0.0;  ///< F_k at the allocation made at t (0 if not allocated)
};
struct TraceStep {
  Time t = 0;
  std::vector<TraceRobot> robots;
  std::vector<TraceTask> tasks;
  std::vector<double> belief;  ///< P(uncertain cell i blocked)
  std::vector<bool> true_blocked;
  std::vector<double> goal_belief;  ///< P(goal candidate j is a real goal) (issue 17)
  std::vector<bool> true_goal;      ///< whether goal candidate j is a real goal
  std::vector<CollectedReward> rewards_collected;
  int vertex_collisions = 0;
  int swap_collisions = 0;
  double expected_pure_reward = 0.0;  ///< sum of F_k at t
  bool belief_consistent = true;      ///< false if evidence had zero probability under the model
};

// ---- read side

struct TraceRecordRobot {
  AgentId id = 0;
  Cell cell;
  std::optional<std::string> action;  ///< "N", "S", "W", "E", "IDLE"; empty at t = 0.
  std::optional<TaskId> commitment;   ///< Empty: idle.
  /// The planned action from this state, when the trace records it (dtpp_run does); otherwise
  /// the renderer takes the action of the next record.
  std::optional<std::string> next_action;
};

struct TraceRecordTask {
  TaskId id = 0;
  std::vector<Cell> goal;
  /// Indices into the scenario's goal candidates (absent in traces without them).
  std::vector<int> goal_candidates;
  Time t0 = 0;
  Time tf = 0;
  int time_left = 0;
  std::vector<double> reward;
  std::optional<double> expected_pure_reward;
  std::vector<AgentId> arrived;
};

/// A payout as read back (the same fields as CollectedReward).
using TraceRewardCollected = CollectedReward;

struct TraceRecord {
  Time t = 0;
  int line = 0;  ///< 1-based line in the file, for error messages.
  std::vector<TraceRecordRobot> robots;
  std::vector<TraceRecordTask> tasks;
  std::vector<double> belief;
  std::vector<bool> true_blocked;
  /// P(goal candidate j is a real goal); empty in traces without goal candidates (and old ones).
  std::vector<double> goal_belief;
  std::vector<bool> true_goal;
  std::vector<TraceRewardCollected> rewards_collected;
  int vertex_collisions = 0;
  int swap_collisions = 0;
};

struct Trace {
  std::string source;                ///< File name used in error messages.
  std::vector<TraceRecord> records;  ///< Strictly increasing t.

  /// Index of the record with time t, or -1.
  int indexOf(Time t) const;
};

}  // namespace dtpp
