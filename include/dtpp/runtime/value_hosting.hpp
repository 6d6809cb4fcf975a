#pragma once
// Value hosting (issue 16 item 4, docs/runtime.md "Values round"): every live task has one host
// among the step's member set, and only the host synthesizes the task's policy; it sends the
// values of the step (TaskValuesMessage) and the others answer from that table.

#include <cstdint>
#include <set>
#include <vector>

#include "dtpp/core/loop/value_table_policy.hpp"
#include "dtpp/core/types.hpp"

namespace dtpp {

/// SplitMix64's finalizer: spreads consecutive task ids over the members.
std::uint64_t mixTaskId(TaskId task);
/// The host of `task` among `members` (non-empty): the member at index mixTaskId(task) mod
/// |members| in increasing id order. The same on every robot that agrees on the member set.
AgentId taskHost(TaskId task, const std::set<AgentId>& members);
/// Whether every point of `points` has an entry in `entries` (sorted by (steps_to_go, state)).
bool tableCovers(const std::vector<TaskValueEntry>& entries, const TaskValuePoints& points);

}  // namespace dtpp
