#pragma once
// Shared setup of the closed-loop tests: a scenario with its planning model (move failure 0.1),
// its execution model (no move failure, as dtpp_run builds them) and a policy library, plus
// helpers that run seeded episodes and read the documented trace format.

#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "dtpp/core/loop/closed_loop.hpp"
#include "dtpp/core/loop/trace_io.hpp"
#include "dtpp/core/scenario_models.hpp"
#include "dtpp/core/task_synthesis.hpp"

namespace dtpp {
namespace test {

inline std::string scenarioPath(const std::string& file) {
  return std::string(DTPP_SOURCE_DIR) + "/scenarios/" + file;
}

inline std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

using dtpp::executionParams;  // the core's, from scenario_models.hpp

/// Everything a ClosedLoop needs, built the way dtpp_run builds it. Not movable: the library
/// and the models refer to the members.
struct LoopSetup {
  explicit LoopSetup(Scenario s, int max_belief_points = 0)
      : scenario(std::move(s)),
        planning(buildGridMomdp(scenario.world, scenario.model)),
        execution(buildGridMomdp(scenario.world, executionParams(scenario.model))),
        library(planning, scenario.world, synthesisOptionsFor(scenario, max_belief_points)) {}
  LoopSetup(const LoopSetup&) = delete;
  LoopSetup& operator=(const LoopSetup&) = delete;

  static SynthesisOptions synthesisOptionsFor(const Scenario& s, int max_belief_points) {
    SynthesisOptions o = synthesisOptions(s.planner);
    if (max_belief_points > 0) o.max_belief_points = max_belief_points;
    return o;
  }

  ClosedLoopOptions options(std::uint64_t seed, AllocatorKind allocator = AllocatorKind::kMaxSum,
                            bool local_resolution = true) const {
    ClosedLoopOptions o;
    o.seed = seed;
    o.planner = plannerOptions(scenario.planner);
    o.planner.allocator = allocator;
    o.planner.local_resolution = local_resolution;
    return o;
  }

  /// Synthesizes the policy of every free cell at the generator's longest horizon, so that no
  /// episode re-synthesizes (a longer horizon request would).
  void warmLibrary() {
    const int h = scenario.task_generator ? scenario.task_generator->horizon_max : 1;
    library.keepAll(true);  // a warm library keeps every policy
    for (StateId s = 0; s < scenario.world.numStates(); ++s)
      if (scenario.world.kind(scenario.world.cellOf(s)) == CellKind::kFree)
        library.policy({scenario.world.cellOf(s)}, h);
  }

  Scenario scenario;
  Momdp planning;
  Momdp execution;
  PolicyLibrary library;
};

/// One episode: its records and summary.
struct Episode {
  std::vector<TraceStep> steps;
  EpisodeSummary summary;
};

inline Episode runEpisode(LoopSetup& setup, const ClosedLoopOptions& options, int steps) {
  Episode e;
  ClosedLoop loop(setup.scenario, setup.planning, setup.execution, setup.library, options);
  e.summary = loop.run(steps, [&](const TraceStep& r) { e.steps.push_back(r); });
  return e;
}

/// The trace as dtpp_run writes it: one JSON object per record.
inline std::vector<nlohmann::json> traceJson(const Episode& e) {
  std::vector<nlohmann::json> out;
  for (const TraceStep& r : e.steps) out.push_back(traceStepToJson(r));
  return out;
}

/// The trace as text, one record per line (to compare two runs); with the summary if asked.
inline std::string traceText(const Episode& e, bool with_summary = false) {
  std::string out;
  for (const nlohmann::json& j : traceJson(e)) out += j.dump() + "\n";
  return with_summary ? out + summaryToJson(e.summary).dump() : out;
}

/// The robot record with `id` in a JSON trace step.
inline const nlohmann::json& robotJson(const nlohmann::json& step, AgentId id) {
  for (const nlohmann::json& r : step.at("robots"))
    if (r.at("id").get<int>() == id) return r;
  throw std::out_of_range("robot " + std::to_string(id) + " not in the trace step");
}

/// Commitment of robot `id` at a trace record (nullopt when idle).
inline std::optional<TaskId> commitment(const TraceStep& r, AgentId id) {
  for (const TraceRobot& x : r.robots)
    if (x.id == id) return x.commitment;
  throw std::out_of_range("robot " + std::to_string(id) + " not in the trace step");
}

inline const TraceRobot& robot(const TraceStep& r, AgentId id) {
  for (const TraceRobot& x : r.robots)
    if (x.id == id) return x;
  throw std::out_of_range("robot " + std::to_string(id) + " not in the trace step");
}

/// The candidate entry of `agent` for `task` in an allocation problem, or nullptr.
inline const AllocationCandidate* candidate(const AllocationProblem& p, TaskId task,
                                            AgentId agent) {
  for (const AllocationTask& k : p.tasks)
    if (k.id == task)
      for (const AllocationCandidate& c : k.candidates)
        if (c.agent == agent) return &c;
  return nullptr;
}

}  // namespace test
}  // namespace dtpp
