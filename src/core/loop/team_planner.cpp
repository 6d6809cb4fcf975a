#include "dtpp/core/loop/team_planner.hpp"

#include <algorithm>

#include "dtpp/core/allocation/bounded_max_sum.hpp"
#include "dtpp/core/allocation/exact_solver.hpp"
#include "dtpp/core/allocation/greedy_solver.hpp"
#include "dtpp/core/expected_reward.hpp"
#include "dtpp/core/local/delta_reward.hpp"

namespace dtpp {

const char* toString(AllocatorKind kind) {
  switch (kind) {
    case AllocatorKind::kMaxSum:
      return "maxsum";
    case AllocatorKind::kBoundedMaxSum:
      return "bounded";
    case AllocatorKind::kExact:
      return "exact";
    case AllocatorKind::kGreedy:
      return "greedy";
  }
  return "?";
}

std::optional<AllocatorKind> parseAllocatorKind(const std::string& name) {
  for (AllocatorKind k : {AllocatorKind::kMaxSum, AllocatorKind::kBoundedMaxSum,
                          AllocatorKind::kExact, AllocatorKind::kGreedy})
    if (name == toString(k)) return k;
  return std::nullopt;
}

TeamPlannerOptions plannerOptions(const PlannerParams& planner) {
  TeamPlannerOptions o;
  o.max_sum.max_iterations = planner.max_iterations;
  o.max_sum.damping = planner.damping;
  o.pruning.min_reach = planner.candidate_threshold;
  o.pruning.max_candidates = planner.max_candidates;
  o.local.lookahead = planner.lookahead;
  return o;
}

double taskExpectedReward(const AllocationTask& task, const Assignment& assignment) {
  std::vector<double> reach, value;
  for (const AllocationCandidate& c : task.candidates) {
    auto it = assignment.find(c.agent);
    if (it == assignment.end() || it->second != task.id) continue;
    reach.push_back(c.reach_probability);
    value.push_back(c.value_cost);
  }
  return expectedPureReward(task.reward, reach, value, static_cast<int>(task.arrived.size()));
}

TeamPlanner::TeamPlanner(const Momdp& planning_model, const GridWorld& world,
                         TeamPlannerOptions options)
    : model_(planning_model), world_(world), options_(options), resolver_(planning_model) {}

AllocationProblem TeamPlanner::allocationProblem(Time t, const std::map<AgentId, Cell>& cells,
                                                 const Belief& b,
                                                 const std::map<TaskId, ActiveTask>& tasks) const {
  AllocationProblem problem;
  for (const auto& [id, cell] : cells) problem.agents.push_back(id);
  for (const auto& [id, active] : tasks) {
    if (!(active.task.t0 <= t && t < active.task.tf)) continue;
    AllocationTask task;
    task.id = id;
    task.reward = active.task.reward;
    task.arrived.assign(active.arrived.begin(), active.arrived.end());
    for (const auto& [agent, cell] : cells) {
      if (!active.task.isCandidate(agent) || active.arrived.count(agent)) continue;
      const PolicyValue v = active.policy->evaluate(active.task.tf - t, world_.stateOf(cell), b);
      task.candidates.push_back({agent, v.reach_probability, v.value_cost});
    }
    problem.tasks.push_back(task);
  }
  sortProblem(problem);
  return pruneCandidates(problem, options_.pruning);
}

AllocationResult TeamPlanner::allocate(const AllocationProblem& problem) const {
  switch (options_.allocator) {
    case AllocatorKind::kExact:
      return ExactSolver().solve(problem);
    case AllocatorKind::kGreedy:
      return GreedySolver().solve(problem);
    case AllocatorKind::kBoundedMaxSum:
      return BoundedMaxSumSolver().solve(problem).allocation;
    case AllocatorKind::kMaxSum:
      break;
  }
  return MaxSumSolver(options_.max_sum).solve(problem);
}

ActionId TeamPlanner::policyAction(Time t, const Cell& cell, const Belief& b,
                                   const std::map<TaskId, ActiveTask>& tasks,
                                   const std::optional<TaskId>& commitment) const {
  if (!commitment) return model_.idleAction();
  const ActiveTask& a = tasks.at(*commitment);
  return a.policy->evaluate(a.task.tf - t, world_.stateOf(cell), b).action;
}

std::vector<ActionId> TeamPlanner::resolveComponent(Time t, const std::map<AgentId, Cell>& cells,
                                                    const Belief& b,
                                                    const std::map<TaskId, ActiveTask>& tasks,
                                                    const Assignment& assignment,
                                                    const std::vector<AgentId>& members,
                                                    LocalResolutionCounts* counts) const {
  auto commitmentOf = [&](AgentId id) -> std::optional<TaskId> {
    auto it = assignment.find(id);
    return it == assignment.end() ? std::nullopt : it->second;
  };
  std::vector<LocalRobot> robots;
  for (AgentId id : members) {
    LocalRobot r;
    r.id = id;
    r.state = world_.stateOf(cells.at(id));
    if (const auto k = commitmentOf(id)) {
      const ActiveTask& a = tasks.at(*k);
      r.policy = a.policy;
      r.steps_to_go = a.task.tf - t;
      // dR: the reward difference this arrival makes given the other robots committed to k.
      std::vector<double> others;
      for (const auto& [other, cell] : cells)
        if (other != id && commitmentOf(other) == k)
          others.push_back(
              a.policy->evaluate(a.task.tf - t, world_.stateOf(cell), b).reach_probability);
      r.delta_reward = localDeltaReward(a.task.reward, others, static_cast<int>(a.arrived.size()));
    }
    robots.push_back(r);
  }
  LocalResolutionResult r = resolver_.resolve(robots, b, options_.local);
  if (counts) {
    ++counts->calls;
    counts->fallback_plans += r.stats.used_fallback_plan;
    counts->budget_exhausted += r.status == LocalResolutionStatus::kBudgetExhausted;
  }
  return std::move(r.actions);
}

void LocalResolutionCounts::add(const LocalResolutionCounts& o) {
  for (const auto& [size, n] : o.component_sizes) component_sizes[size] += n;
  calls += o.calls;
  fallback_plans += o.fallback_plans;
  budget_exhausted += o.budget_exhausted;
}

std::vector<RobotDecision> TeamPlanner::act(Time t, const std::map<AgentId, Cell>& cells,
                                            const Belief& b,
                                            const std::map<TaskId, ActiveTask>& tasks,
                                            const Assignment& assignment,
                                            std::vector<std::vector<AgentId>>* components,
                                            int* local_calls, LocalResolutionCounts* counts) const {
  std::vector<AgentId> ids;
  std::vector<StateId> states;
  std::vector<RobotDecision> out;
  for (const auto& [id, cell] : cells) {
    ids.push_back(id);
    states.push_back(world_.stateOf(cell));
    auto it = assignment.find(id);
    const std::optional<TaskId> k = it == assignment.end() ? std::nullopt : it->second;
    out.push_back({id, k, policyAction(t, cell, b, tasks, k)});
  }
  if (!options_.local_resolution) return out;
  for (const auto& group : resolver_.partition(states)) {
    std::vector<AgentId> members;
    for (int i : group) members.push_back(ids[i]);
    if (components) components->push_back(members);
    if (counts) ++counts->component_sizes[static_cast<int>(group.size())];
    if (group.size() < 2) continue;
    const std::vector<ActionId> joint =
        resolveComponent(t, cells, b, tasks, assignment, members, counts);
    for (size_t k = 0; k < group.size(); ++k) out[group[k]].action = joint[k];
    if (local_calls) ++*local_calls;
  }
  return out;
}

StepPlan TeamPlanner::plan(Time t, const std::map<AgentId, Cell>& cells, const Belief& b,
                           const std::map<TaskId, ActiveTask>& tasks) const {
  StepPlan plan;
  plan.problem = allocationProblem(t, cells, b, tasks);
  plan.allocation = allocate(plan.problem);
  for (const AllocationTask& task : plan.problem.tasks) {
    const double f = taskExpectedReward(task, plan.allocation.assignment);
    plan.task_expected_reward[task.id] = f;
    plan.expected_pure_reward += f;
  }
  plan.robots = act(t, cells, b, tasks, plan.allocation.assignment, &plan.components,
                    &plan.local_resolution_calls, &plan.local);
  return plan;
}

}  // namespace dtpp
