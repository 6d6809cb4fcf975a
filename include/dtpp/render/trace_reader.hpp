#pragma once
// Reader of dtpp_run's trace (JSON Lines, one object per time t; format in docs/render.md and
// README "Traces"). Only the fields the renderer draws are required; the others are read when
// present and type-checked.

#include <optional>
#include <string>
#include <vector>

#include "dtpp/core/grid_world.hpp"
#include "dtpp/core/types.hpp"

namespace dtpp {

struct TraceRobot {
  AgentId id = 0;
  Cell cell;
  std::optional<std::string> action;  ///< "N", "S", "W", "E", "IDLE"; empty at t = 0.
  std::optional<TaskId> commitment;   ///< Empty: idle.
  /// The planned action from this state, when the trace records it (dtpp_run does); otherwise
  /// the renderer takes the action of the next record.
  std::optional<std::string> next_action;
};

struct TraceTask {
  TaskId id = 0;
  std::vector<Cell> goal;
  Time t0 = 0;
  Time tf = 0;
  int time_left = 0;
  std::vector<double> reward;
  std::optional<double> expected_pure_reward;
  std::vector<AgentId> arrived;
};

struct TraceRewardCollected {
  TaskId task = 0;
  int arrivals = 0;
  double reward = 0.0;
};

struct TraceRecord {
  Time t = 0;
  int line = 0;  ///< 1-based line in the file, for error messages.
  std::vector<TraceRobot> robots;
  std::vector<TraceTask> tasks;
  std::vector<double> belief;
  std::vector<bool> true_blocked;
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

/// Reads a trace file. Throws InputError("FILE:LINE", field, value, what) for unreadable files,
/// invalid JSON, missing or mistyped fields and non-increasing t; an empty trace is an error.
Trace loadTrace(const std::string& path);
/// Same from text; `source_name` is used in error messages.
Trace parseTrace(const std::string& jsonl, const std::string& source_name);

}  // namespace dtpp
