#pragma once
// Semantic aliases shared by every dtpp module.

#include <cstdint>

namespace dtpp {

using StateId = int;   ///< Fully observable state s in S (a grid cell in the grid world).
using EnvId = int;     ///< Partially observable state e in E (bit i set: uncertain cell i blocked).
using ActionId = int;  ///< Action a in A.
using ObsId = int;     ///< Observation o in O (bit i set: uncertain cell i observed blocked).
using AgentId = int;   ///< Robot id, as written in scenario files (any int, unique).
using TaskId = int;    ///< Task id, as written in scenario files (any int, unique).
using Time = int;      ///< Discrete planning step t = 0, 1, ...

/// A task's secondary objective (after the reach probability V_G): what V_J counts.
enum class SecondaryObjective {
  kMoves,  ///< Every move costs; IDLE is free (the paper's J).
  kTime,   ///< Every step before arrival costs the same, IDLE included (arrival time).
};

/// A grid cell [x, y]: x the column from the left, y the row from the bottom (ROS map frame);
/// ordered by y, then x (the order of grid states).
struct Cell {
  int x = 0;
  int y = 0;
  bool operator==(const Cell& o) const { return x == o.x && y == o.y; }
  bool operator!=(const Cell& o) const { return !(*this == o); }
  bool operator<(const Cell& o) const { return y != o.y ? y < o.y : x < o.x; }
};

inline int manhattanDistance(const Cell& a, const Cell& b) {
  return (a.x > b.x ? a.x - b.x : b.x - a.x) + (a.y > b.y ? a.y - b.y : b.y - a.y);
}

}  // namespace dtpp
