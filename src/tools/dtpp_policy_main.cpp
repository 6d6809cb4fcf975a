// dtpp_policy: synthesize every task's policy of a scenario and print V_G and V_J at t0 for each
// candidate agent at its start cell under the prior belief.

#include <CLI/CLI.hpp>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "dtpp/core/error.hpp"
#include "dtpp/core/synthesis_budget.hpp"
#include "dtpp/core/task_synthesis.hpp"
#include "tool_main.hpp"

namespace {

struct Row {
  dtpp::TaskId task;
  dtpp::AgentId agent;
  dtpp::Cell cell;
  double reach;
  double cost;
};

std::vector<Row> evaluate(const dtpp::Scenario& sc, int only_task, std::uint64_t max_bytes) {
  const dtpp::Momdp m = dtpp::buildGridMomdp(sc.world, sc.model);
  const dtpp::Belief prior = dtpp::priorBelief(sc.world);
  std::vector<Row> rows;
  for (const dtpp::TaskSpec& task : sc.tasks) {
    if (only_task >= 0 && task.id != only_task) continue;
    std::vector<dtpp::StateId> starts;
    for (const auto& a : sc.agents)
      if (task.isCandidate(a.id)) starts.push_back(sc.world.stateOf(a.start));
    dtpp::SynthesisOptions options = dtpp::synthesisOptions(sc.planner);
    options.max_policy_bytes = max_bytes;
    dtpp::TaskPolicyPtr policy;
    try {
      policy = dtpp::synthesizeTaskPolicy(m, sc.world, task, prior, starts, options);
    } catch (const dtpp::SynthesisBudgetExceeded& e) {
      throw dtpp::budgetExceededError(sc, e, "--max-memory");
    }
    for (const auto& a : sc.agents) {
      if (!task.isCandidate(a.id)) continue;
      const auto v = policy->evaluate(task.horizon(), sc.world.stateOf(a.start), prior);
      rows.push_back({task.id, a.id, a.start, v.reach_probability, -v.value_cost});
    }
  }
  return rows;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Synthesize each task's policy and print V_G and V_J at t0 (see README)."};
  std::string scenario_path;
  int task_id = -1;
  bool json = false;
  std::uint64_t max_memory_mib = 4096;
  app.add_option("--scenario", scenario_path, "scenario YAML file")->required();
  app.add_option("--task", task_id, "only this task id");
  app.add_flag("--json", json, "print JSON instead of a table");
  app.add_option("--max-memory", max_memory_mib,
                 "MiB one policy synthesis may need (estimated before it starts)")
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1} << 30))
      ->capture_default_str();
  if (const auto status = dtpp::tool::parseCommandLine(app, argc, argv, "dtpp_policy"))
    return *status;
  return dtpp::tool::runGuarded("dtpp_policy", [&] {
    const dtpp::Scenario sc = dtpp::loadScenario(scenario_path);
    if (task_id >= 0 && !sc.task(task_id))
      throw dtpp::InputError(scenario_path, "--task", std::to_string(task_id),
                             "the scenario has no task with this id");
    dtpp::checkSynthesisBudget(sc, max_memory_mib << 20, "--max-memory");
    const std::vector<Row> rows = evaluate(sc, task_id, max_memory_mib << 20);
    if (json) {
      nlohmann::json out = {{"values", nlohmann::json::array()}};
      for (const Row& r : rows)
        out["values"].push_back({{"task", r.task},
                                 {"agent", r.agent},
                                 {"cell", {r.cell.x, r.cell.y}},
                                 {"reach_probability", r.reach},
                                 {"expected_cost", r.cost}});
      std::cout << out.dump(2) << "\n";
    } else {
      std::cout << "task  agent  cell      reach_probability  expected_cost\n";
      for (const Row& r : rows)
        std::cout << std::setw(4) << r.task << std::setw(7) << r.agent << "  [" << r.cell.x << ", "
                  << r.cell.y << "]" << std::setw(20) << std::fixed << std::setprecision(6)
                  << r.reach << std::setw(15) << r.cost << "\n";
    }
    return 0;
  });
}
