#include "dtpp/runtime/joint_actions.hpp"

#include <algorithm>
#include <climits>

#include "dtpp/comm/digest.hpp"
#include "dtpp/core/error.hpp"
#include "dtpp/core/expected_reward.hpp"
#include "dtpp/runtime/hold_back.hpp"

namespace dtpp {

std::optional<TaskId> commitmentOf(const Assignment& a, AgentId id) {
  auto it = a.find(id);
  return it == a.end() ? std::nullopt : it->second;
}

JointActions::JointActions(const TeamPlanner& planner, const std::vector<AgentId>& agents,
                           bool local_resolution)
    : planner_(planner), agents_(agents), local_resolution_(local_resolution) {}

bool JointActions::isAgent(AgentId id) const {
  return std::find(agents_.begin(), agents_.end(), id) != agents_.end();
}

// The cells a robot that left at this barrier may occupy: where it was at t - 1, plus the target
// of the action it was to take if that move is possible and nobody is there now.
std::vector<Cell> JointActions::departedCells(const RuntimeTeamState& prev, const Assignment& a,
                                              AgentId d, const std::set<Cell>& occupied) const {
  const Cell from = prev.cells().at(d);
  const ActionId action = intendedAction(prev, a, d);
  const Cell to = actionTarget(from, action);
  const GridWorld& w = prev.scenario().world;
  const bool may_move =
      action != grid_action::kIdle && w.inside(to) && w.kind(to) != CellKind::kObstacle;
  if (!may_move || occupied.count(to)) return {from};
  if (occupied.count(from)) return {to};  // a robot followed: it did move
  return {from, to};
}

int JointActions::applyEvidence(const MessageStore& store, Time t, const std::set<AgentId>& v,
                                const RuntimeTeamState& prev, const Assignment& prev_assignment,
                                RuntimeTeamState& state) const {
  std::map<AgentId, RobotStepInput> in;
  std::set<Cell> occupied;
  int violations = 0;
  for (AgentId a : agents_) {
    RobotStepInput& r = in[a];
    const bool was = prev.alive().count(a) > 0, is = v.count(a) > 0;
    if (!is) {
      r.kind = was ? RobotStepInput::Kind::kLeft : RobotStepInput::Kind::kAbsent;
      continue;
    }
    const BarrierMessage& m = *store.barrier(t, a);
    r.cell = m.cell;
    occupied.insert(r.cell);
    if (was && m.action >= 0 && m.observation >= 0) {
      r.kind = RobotStepInput::Kind::kAlive;
      r.action = m.action;
      r.observation = m.observation;
    } else {
      if (was) ++violations;  // a member without evidence: keep its cell only
      r.kind = RobotStepInput::Kind::kJoined;
    }
  }
  for (auto& [a, r] : in)
    if (r.kind == RobotStepInput::Kind::kLeft)
      r.possible = departedCells(prev, prev_assignment, a, occupied);
  state.apply(in);
  return violations;
}

void JointActions::departAtStart(const std::set<AgentId>& v, RuntimeTeamState& state) const {
  std::map<AgentId, std::vector<Cell>> departed;
  for (AgentId a : agents_)
    if (!v.count(a)) departed[a] = {state.cells().at(a)};
  if (departed.empty()) return;
  std::vector<TaskWithArrivals> tasks;
  for (const auto& [id, active] : state.book().tasks())
    tasks.push_back({active.task, active.arrived});
  state.restore(0, state.cells(), v, departed, state.belief(), tasks);
}

std::map<TaskId, ActiveTask> JointActions::allocationTasks(const RuntimeTeamState& state) {
  std::map<TaskId, ActiveTask> tasks = state.book().tasks();
  if (state.departed().empty()) return tasks;
  for (auto& [id, active] : tasks) {
    int k = 0;
    for (auto it = active.arrived.begin(); it != active.arrived.end();)
      if (state.alive().count(*it)) {
        ++it;
      } else {
        it = active.arrived.erase(it);
        ++k;
      }
    if (k == 0) continue;
    const std::vector<double> r = active.task.reward;
    active.task.reward.clear();
    const int n = std::max(1, static_cast<int>(r.size()) - k);
    for (int i = 0; i < n; ++i) active.task.reward.push_back(rewardForArrivals(r, i + k));
  }
  return tasks;
}

std::vector<std::vector<AgentId>> JointActions::components(const RuntimeTeamState& s,
                                                           const PlanningCells& pc) const {
  std::vector<AgentId> ids;
  std::vector<StateId> states;
  for (const auto& [id, cell] : pc.cells) {
    ids.push_back(id);
    states.push_back(s.scenario().world.stateOf(cell));
  }
  std::vector<std::vector<AgentId>> out;
  for (const auto& group : planner_.resolver().partition(states)) {
    std::vector<AgentId> c;
    for (int i : group) c.push_back(ids[i]);
    out.push_back(c);
  }
  return out;
}

std::map<AgentId, ActionId> JointActions::resolveJoint(const RuntimeTeamState& s,
                                                       const PlanningCells& pc, const Assignment& a,
                                                       const std::vector<AgentId>& component,
                                                       int* held) const {
  const auto joint =
      planner_.resolveComponent(s.time(), pc.cells, s.belief(), s.book().tasks(), a, component);
  std::map<AgentId, ActionId> actions;
  for (size_t k = 0; k < component.size(); ++k) actions[component[k]] = joint[k];
  const int n = holdBackMoves(s.scenario().world, pc.cells, pc.frozen, actions);
  if (held) *held = n;
  return actions;
}

ActionId JointActions::ownAction(const RuntimeTeamState& s, const Assignment& a, AgentId d) const {
  return planner_.policyAction(s.time(), s.cells().at(d), s.belief(), s.book().tasks(),
                               commitmentOf(a, d));
}

ActionId JointActions::intendedAction(const RuntimeTeamState& s, const Assignment& a,
                                      AgentId d) const {
  const ActionId own = ownAction(s, a, d);
  if (!local_resolution_) return own;
  const PlanningCells pc = s.planningCells();
  for (const auto& component : components(s, pc)) {
    if (std::find(component.begin(), component.end(), d) == component.end()) continue;
    if (component.size() < 2) return own;
    try {
      return resolveJoint(s, pc, a, component, nullptr).at(d);
    } catch (const ProtocolViolation&) {
      return own;  // what act() fell back to at that step (cells reported twice)
    }
  }
  return own;
}

std::int64_t JointActions::resolutionDigest(const RuntimeTeamState& s, Time t, const Assignment& a,
                                            const std::vector<AgentId>& component) {
  Digest64 d;
  d.addInt(t).addInt(s.stateDigest()).addInt(s.taskDigest());
  for (AgentId id : component) {
    d.addInt(id);
    const auto k = commitmentOf(a, id);
    d.addInt(k ? *k : INT32_MIN);
  }
  return d.value();
}

}  // namespace dtpp
