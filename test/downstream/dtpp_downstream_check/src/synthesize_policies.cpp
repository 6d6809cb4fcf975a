// Synthesizes every task's policy of a scenario with dtpp_model, as a downstream package would,
// and prints "task agent reach_probability expected_cost" per candidate at its start cell
// (the numbers dtpp_policy prints). Usage: synthesize_policies SCENARIO.yaml
#include <cstdio>
#include <exception>

#include "dtpp/core/error.hpp"
#include "dtpp/core/scenario_models.hpp"
#include "dtpp/core/task_synthesis.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: synthesize_policies SCENARIO.yaml\n");
    return 2;
  }
  try {
    const dtpp::Scenario sc = dtpp::loadScenario(argv[1]);  // yaml-cpp, through dtpp_model
    const dtpp::ScenarioModels models(sc);
    const dtpp::Belief prior = dtpp::priorBelief(sc.world);
    for (const dtpp::TaskSpec& task : sc.tasks) {
      std::vector<dtpp::StateId> starts;
      for (const auto& a : sc.agents)
        if (task.isCandidate(a.id)) starts.push_back(sc.world.stateOf(a.start));
      const auto policy = dtpp::synthesizeTaskPolicy(models.planning, sc.world, task, prior, starts,
                                                     dtpp::synthesisOptions(sc.planner));
      for (const auto& a : sc.agents) {
        if (!task.isCandidate(a.id)) continue;
        const auto v = policy->evaluate(task.horizon(), sc.world.stateOf(a.start), prior);
        std::printf("%d %d %.6f %.6f\n", task.id, a.id, v.reach_probability, -v.value_cost);
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "synthesize_policies: %s\n", e.what());
    return 1;
  }
  return 0;
}
