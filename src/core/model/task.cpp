#include "dtpp/core/task.hpp"

#include <algorithm>

namespace dtpp {

bool TaskSpec::isCandidate(AgentId a) const {
  return candidates.empty() ||
         std::find(candidates.begin(), candidates.end(), a) != candidates.end();
}

}  // namespace dtpp
