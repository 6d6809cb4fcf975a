#include "dtpp/core/local/step_conflict.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace dtpp {

std::optional<StepConflict> findStepConflict(const Momdp& m, const std::vector<StateId>& states,
                                             const std::vector<ActionId>& actions,
                                             const Belief* belief) {
  const size_t n = states.size();
  if (actions.size() != n)
    throw std::invalid_argument("findStepConflict: states and actions differ in size");
  if (belief && belief->size() != m.numEnvs())
    throw std::invalid_argument("findStepConflict: belief size " + std::to_string(belief->size()) +
                                " != |E| " + std::to_string(m.numEnvs()));
  std::vector<std::vector<StateId>> next(n);
  for (size_t i = 0; i < n; ++i) {
    if (states[i] < 0 || states[i] >= m.numStates() || actions[i] < 0 ||
        actions[i] >= m.numActions())
      throw std::invalid_argument("findStepConflict: robot " + std::to_string(i) +
                                  " has a state or action out of range");
    for (EnvId e = 0; e < m.numEnvs(); ++e) {
      if (belief && !((*belief)[e] > 0.0)) continue;
      for (const Outcome& o : m.stateTransition(states[i], actions[i], e))
        if (o.probability > 0.0) next[i].push_back(o.index);
    }
    std::sort(next[i].begin(), next[i].end());
    next[i].erase(std::unique(next[i].begin(), next[i].end()), next[i].end());
  }
  auto contains = [](const std::vector<StateId>& v, StateId s) {
    return std::binary_search(v.begin(), v.end(), s);
  };
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j) {
      const int a = static_cast<int>(i), b = static_cast<int>(j);
      if (states[i] == states[j]) return StepConflict{a, b, ConflictKind::kSameState, states[i]};
      for (StateId s : next[i])
        if (contains(next[j], s)) return StepConflict{a, b, ConflictKind::kSameState, s};
      if (contains(next[i], states[j]) && contains(next[j], states[i]))
        return StepConflict{a, b, ConflictKind::kSwap, states[i]};
    }
  return std::nullopt;
}

}  // namespace dtpp
