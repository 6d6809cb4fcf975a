// Value hosting (docs/runtime.md "Values round"), between steps 3 and 4 of a step: the host of
// each live task (taskHost over V_t) synthesizes its policy and publishes the values of the
// step's points; every robot waits for the values of every live task (await, re-send, restart
// as in max-sum) and installs the host's table as the task's policy for this step. A table whose
// digests or points differ from ours is a protocol violation: we synthesize the policy instead.

#include <algorithm>

#include "dtpp/runtime/value_hosting.hpp"
#include "planner_runtime_impl.hpp"

namespace dtpp {

namespace {
bool liveAt(const ActiveTask& a, Time t) {
  return a.task.t0 <= t && t < a.task.tf;
}
}  // namespace

std::optional<StepInterrupt> PlannerRuntime::Impl::valuesRound(Time t, const std::set<AgentId>& v) {
  setPhase(RobotPhase::kMaxSum);
  const PlanningCells pc = state.planningCells();
  const GridWorld& world = state.scenario().world;
  const std::int64_t task_digest = state.taskDigest(), state_digest = state.stateDigest();
  auto points = [&](const TaskSpec& k) {
    return taskValuePoints(planner.resolver().model(), world, planner.resolver().adjacency(), k, t,
                           pc.cells, options.planner.local.lookahead);
  };
  std::vector<std::pair<TaskId, AgentId>> awaited;  // (task, host) of the others' tasks
  for (const auto& [id, a] : state.book().tasks()) {
    if (!liveAt(a, t)) continue;
    const AgentId host = taskHost(id, v);
    if (host != self) {
      awaited.emplace_back(id, host);
      continue;
    }
    const TaskPolicyPtr policy = library.policy(a.task);
    TaskValuesMessage m{
        t, self, id, task_digest, state_digest, tabulate(*policy, points(a.task), state.belief())};
    state.setPolicy(id, policy);
    if (hosted.insert(id).second) {
      std::lock_guard<std::mutex> lock(status_mutex);
      st.tasks_hosted = static_cast<int>(hosted.size());
    }
    store.put(m);
    store.send(
        TeamChannel::kValues, t, id, [this, m] { wire.publish(m); }, false);
  }
  auto check = [&]() -> std::optional<StepInterrupt> {
    if (auto stop = membership.checkRestart(t, v, true)) return stop;
    return membership.checkMovedOn(t, v);
  };
  for (const auto& [id, host] : awaited) {
    auto missing = [&, id = id, host = host] {
      if (store.values(t, id, host) && membership.inView(t, host, v)) return std::vector<AgentId>{};
      return std::vector<AgentId>{host};
    };
    if (auto stop = store.await(TeamChannel::kValues, t, id, missing, check)) return stop;
  }
  for (const auto& [id, host] : awaited) {
    const TaskValuesMessage& m = *store.values(t, id, host);
    const TaskSpec& k = state.book().tasks().at(id).task;
    if (m.task_digest == task_digest && m.state_digest == state_digest &&
        tableCovers(m.entries, points(k))) {
      state.setPolicy(id, ValueTablePolicy::forTask(world, k, m.entries));
      continue;
    }
    countViolations(1);  // the host's state or table is not ours: compute the values ourselves
    state.setPolicy(id, library.policy(k));
    std::lock_guard<std::mutex> lock(status_mutex);
    ++st.values_refused;
  }
  return std::nullopt;
}

void PlannerRuntime::Impl::installOwnPolicies() {
  for (const auto& [id, a] : state.book().tasks())
    if (!a.policy && a.task.activeAt(state.time())) state.setPolicy(id, library.policy(a.task));
}

}  // namespace dtpp
