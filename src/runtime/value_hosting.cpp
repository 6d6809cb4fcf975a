#include "dtpp/runtime/value_hosting.hpp"

#include <algorithm>
#include <iterator>
#include <stdexcept>
#include <utility>

namespace dtpp {

std::uint64_t mixTaskId(TaskId task) {
  std::uint64_t z = static_cast<std::uint64_t>(task) + 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

AgentId taskHost(TaskId task, const std::set<AgentId>& members) {
  if (members.empty()) throw std::invalid_argument("taskHost: no members");
  auto it = members.begin();
  std::advance(it, static_cast<long>(mixTaskId(task) % members.size()));
  return *it;
}

bool tableCovers(const std::vector<TaskValueEntry>& entries, const TaskValuePoints& points) {
  auto key = [](const TaskValueEntry& e) { return std::make_pair(e.steps_to_go, e.state); };
  auto it = entries.begin();
  for (const auto& p : points) {
    it = std::lower_bound(
        it, entries.end(), p,
        [&](const TaskValueEntry& e, const std::pair<int, StateId>& q) { return key(e) < q; });
    if (it == entries.end() || key(*it) != p) return false;
  }
  return true;
}

}  // namespace dtpp
