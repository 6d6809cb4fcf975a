#include "dtpp/core/loop/closed_loop.hpp"

namespace dtpp {

ClosedLoop::ClosedLoop(const Scenario& scenario, const Momdp& planning_model,
                       const Momdp& execution_model, PolicyLibrary& library,
                       ClosedLoopOptions options)
    : state_(scenario, execution_model, library, options.seed),
      planner_(planning_model, state_.scenario().world, options.planner),
      world_(state_.scenario().world, state_.scenario().model, options.seed) {}

TraceStep ClosedLoop::record(const std::map<AgentId, ActionId>* actions,
                             std::vector<CollectedReward> rewards, int vertex, int swap) {
  const Time t = state_.time();
  const GridWorld& w = state_.scenario().world;
  TraceStep r;
  r.t = t;
  for (const RobotDecision& d : plan_.robots) {
    TraceRobot robot{d.id, state_.cells().at(d.id), std::nullopt, d.commitment, d.action};
    if (actions) robot.action = actions->at(d.id);
    r.robots.push_back(robot);
  }
  for (const auto& [id, active] : state_.book().tasks()) {
    if (!active.task.activeAt(t)) continue;
    auto f = plan_.task_expected_reward.find(id);
    r.tasks.push_back({active.task,
                       {active.arrived.begin(), active.arrived.end()},
                       f == plan_.task_expected_reward.end() ? 0.0 : f->second});
  }
  for (int i = 0; i < w.numUncertain(); ++i) {
    r.belief.push_back(blockedMarginal(state_.belief(), i));
    r.true_blocked.push_back(envBlocked(world_.trueEnv(), i));
  }
  for (int j = 0; j < w.numGoalCandidates(); ++j) {
    r.goal_belief.push_back(blockedMarginal(state_.belief(), w.goalBit(j)));
    r.true_goal.push_back(envBlocked(world_.trueEnv(), w.goalBit(j)));
  }
  r.rewards_collected = std::move(rewards);
  r.vertex_collisions = vertex;
  r.swap_collisions = swap;
  r.expected_pure_reward = plan_.expected_pure_reward;
  r.belief_consistent = consistent_;
  summary_.expected_pure_reward.push_back(plan_.expected_pure_reward);
  return r;
}

TraceStep ClosedLoop::start() {
  state_.begin();
  plan_ = planner_.plan(state_.time(), state_.cells(), state_.belief(), state_.book().tasks());
  return record(nullptr, {}, 0, 0);
}

TraceStep ClosedLoop::step() {
  // Execute (s' ~ T_s with the true e, deterministic moves), flip (team T_e), observe (O) in
  // robot-id order: the world's random stream is consumed in this fixed order.
  summary_.local.add(plan_.local);
  StepOutcome outcome;
  std::vector<Cell> acted_from;
  for (const RobotDecision& d : plan_.robots) {
    const Cell from = state_.cells().at(d.id);
    outcome.actions[d.id] = d.action;
    outcome.cells[d.id] = world_.execute(from, d.action);
    acted_from.push_back(from);
  }
  world_.flip(acted_from);
  for (const auto& [id, cell] : outcome.cells) outcome.observations[id] = world_.observe(cell);

  StepEffects fx = state_.apply(outcome);
  consistent_ = fx.belief_consistent;
  summary_.total_cost += fx.cost;
  summary_.vertex_collisions += fx.vertex_collisions;
  summary_.swap_collisions += fx.swap_collisions;
  for (const CollectedReward& c : fx.paid) {
    summary_.collected_reward += c.reward;
    summary_.tasks_paid += c.reward > 0.0;
  }
  plan_ = planner_.plan(state_.time(), state_.cells(), state_.belief(), state_.book().tasks());
  ++summary_.steps;
  return record(&outcome.actions, std::move(fx.paid), fx.vertex_collisions, fx.swap_collisions);
}

EpisodeSummary ClosedLoop::run(int steps, const std::function<void(const TraceStep&)>& on_step) {
  TraceStep r = start();
  if (on_step) on_step(r);
  for (int k = 0; k < steps; ++k) {
    r = step();
    if (on_step) on_step(r);
  }
  summary_.pure_reward = summary_.collected_reward - summary_.total_cost;
  summary_.tasks_seen = state_.book().tasksSeen();
  return summary_;
}

}  // namespace dtpp
