#include "dtpp/core/synthesis.hpp"

#include "dtpp/core/error.hpp"

namespace dtpp {

std::vector<bool> goalMask(const Momdp& m, const std::vector<StateId>& goal) {
  std::vector<bool> mask(m.numStates(), false);
  for (StateId s : goal) {
    if (s < 0 || s >= m.numStates()) throw ModelError("goal state out of range");
    mask[s] = true;
  }
  return mask;
}

TaskPolicyPtr synthesizePolicy(const Momdp& m, const std::vector<StateId>& goal, int horizon,
                               const Belief& initial, const std::vector<StateId>& start_states,
                               const SynthesisOptions& options) {
  if (m.isMdp()) return synthesizeMdpPolicy(m, goal, horizon, options);
  return synthesizeMomdpPolicy(m, goal, horizon, initial, start_states, options);
}

}  // namespace dtpp
