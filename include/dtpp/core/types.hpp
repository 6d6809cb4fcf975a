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

}  // namespace dtpp
