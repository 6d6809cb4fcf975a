#include "dtpp/runtime/runtime_team_state.hpp"

#include "dtpp/comm/digest.hpp"

namespace dtpp {

std::int64_t RuntimeTeamState::taskDigest() const {
  Digest64 d;
  for (const auto& [id, a] : book().tasks()) {
    d.addInt(id).addInt(a.task.t0).addInt(a.task.tf);
    d.addInt(static_cast<std::int64_t>(a.task.goal.size()));
    for (const Cell& c : a.task.goal) d.addInt(c.x).addInt(c.y);
    d.addInt(static_cast<std::int64_t>(a.task.reward.size()));
    for (double r : a.task.reward) d.addDouble(r);
    d.addInt(static_cast<std::int64_t>(a.task.candidates.size()));
    for (AgentId c : a.task.candidates) d.addInt(c);
    d.addInt(static_cast<std::int64_t>(a.task.goal_candidates.size()));
    for (int j : a.task.goal_candidates) d.addInt(j);
    d.addInt(static_cast<int>(a.task.secondary));
    d.addInt(static_cast<std::int64_t>(a.arrived.size()));
    for (AgentId c : a.arrived) d.addInt(c);
  }
  return d.value();
}

std::int64_t RuntimeTeamState::stateDigest() const {
  Digest64 d;
  d.addInt(time());
  for (int e = 0; e < belief().size(); ++e) d.addDouble(belief()[e]);
  for (const auto& [id, c] : cells())
    d.addInt(id).addInt(c.x).addInt(c.y).addInt(alive().count(id));
  for (const auto& [id, possible] : departed()) {
    d.addInt(id).addInt(static_cast<std::int64_t>(possible.size()));
    for (const Cell& c : possible) d.addInt(c.x).addInt(c.y);
  }
  return d.value();
}

}  // namespace dtpp
