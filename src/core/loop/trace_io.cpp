#include "dtpp/core/loop/trace_io.hpp"

namespace dtpp {

namespace {
nlohmann::json cellJson(const Cell& c) {
  return nlohmann::json::array({c.x, c.y});
}

template <typename T>
nlohmann::json optionalJson(const std::optional<T>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}
}  // namespace

nlohmann::json traceStepToJson(const TraceStep& step) {
  nlohmann::json robots = nlohmann::json::array();
  for (const TraceRobot& r : step.robots)
    robots.push_back({{"id", r.id},
                      {"cell", cellJson(r.cell)},
                      {"action", r.action ? nlohmann::json(gridActionName(*r.action)) : nullptr},
                      {"commitment", optionalJson(r.commitment)},
                      {"next_action", gridActionName(r.next_action)}});
  nlohmann::json tasks = nlohmann::json::array();
  for (const TraceTask& t : step.tasks) {
    nlohmann::json goal = nlohmann::json::array();
    for (const Cell& c : t.task.goal) goal.push_back(cellJson(c));
    tasks.push_back({{"id", t.task.id},
                     {"goal", goal},
                     {"t0", t.task.t0},
                     {"tf", t.task.tf},
                     {"time_left", t.task.tf - step.t},
                     {"reward", t.task.reward},
                     {"candidates", t.task.candidates},
                     {"expected_pure_reward", t.expected_pure_reward},
                     {"arrived", t.arrived}});
    // Written only for tasks that have them, so traces without goal candidates stay as they were.
    if (!t.task.goal_candidates.empty()) tasks.back()["goal_candidates"] = t.task.goal_candidates;
  }
  nlohmann::json rewards = nlohmann::json::array();
  for (const CollectedReward& c : step.rewards_collected)
    rewards.push_back({{"task", c.task}, {"arrivals", c.arrivals}, {"reward", c.reward}});
  nlohmann::json out = {
      {"t", step.t},
      {"robots", robots},
      {"tasks", tasks},
      {"belief", step.belief},
      {"true_blocked", step.true_blocked},
      {"rewards_collected", rewards},
      {"collisions", {{"vertex", step.vertex_collisions}, {"swap", step.swap_collisions}}},
      {"expected_pure_reward", step.expected_pure_reward},
      {"belief_consistent", step.belief_consistent}};
  if (!step.goal_belief.empty()) {
    out["goal_belief"] = step.goal_belief;
    out["true_goal"] = step.true_goal;
  }
  return out;
}

nlohmann::json summaryToJson(const EpisodeSummary& s) {
  nlohmann::json sizes = nlohmann::json::object();
  for (const auto& [size, n] : s.local.component_sizes) sizes[std::to_string(size)] = n;
  const int calls = s.local.calls;
  return {{"collected_reward", s.collected_reward},
          {"total_cost", s.total_cost},
          {"pure_reward", s.pure_reward},
          {"collisions", {{"vertex", s.vertex_collisions}, {"swap", s.swap_collisions}}},
          {"steps", s.steps},
          {"tasks_seen", s.tasks_seen},
          {"tasks_paid", s.tasks_paid},
          {"expected_pure_reward", s.expected_pure_reward},
          {"local_resolution",
           {{"component_sizes", sizes},
            {"calls", calls},
            {"fallback_plans", s.local.fallback_plans},
            {"budget_exhausted", s.local.budget_exhausted},
            {"fallback_rate", calls ? double(s.local.fallback_plans) / calls : 0.0}}}};
}

}  // namespace dtpp
