// dtpp_run: the offline closed loop on a scenario; writes a JSONL trace and a JSON summary.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <ctime>
#include <fstream>
#include <iostream>

#include "dtpp/core/error.hpp"
#include "dtpp/core/loop/progress_meter.hpp"
#include "dtpp/core/loop/trace_io.hpp"
#include "dtpp/core/scenario_models.hpp"
#include "dtpp/core/synthesis_budget.hpp"
#include "dtpp/core/task_synthesis.hpp"
#include "tool_main.hpp"

namespace {

std::ofstream openOutput(const std::string& path, const char* flag) {
  std::ofstream out(path);
  if (!out) throw dtpp::InputError(path, flag, path, "cannot open the file for writing");
  return out;
}

// Wall and thread-CPU time of each step (between two records), split by whether a new policy
// entered in it; printed only (the summary file stays a function of the inputs).
struct StepTiming {
  using Clock = std::chrono::steady_clock;
  Clock::time_point last_wall = Clock::now();
  double last_cpu = threadCpuSeconds();
  int last_new = 0;
  std::vector<double> warm_wall, warm_cpu, new_wall, new_cpu;

  static double threadCpuSeconds() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
  }
  void record(int new_policies) {
    const Clock::time_point now = Clock::now();
    const double cpu = threadCpuSeconds();
    const double wall = std::chrono::duration<double>(now - last_wall).count();
    const bool warm = new_policies == last_new;
    (warm ? warm_wall : new_wall).push_back(wall);
    (warm ? warm_cpu : new_cpu).push_back(cpu - last_cpu);
    last_wall = now;
    last_cpu = cpu;
    last_new = new_policies;
  }
  static double medianMs(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return 1e3 * v[v.size() / 2];
  }
};

void printSummary(const dtpp::EpisodeSummary& summary, const dtpp::PolicyLibrary& library,
                  const StepTiming& timing) {
  const auto& sizes = summary.local.component_sizes;
  std::cout << "steps " << summary.steps << "  reward " << summary.collected_reward << "  cost "
            << summary.total_cost << "  pure reward " << summary.pure_reward << "  collisions "
            << summary.vertex_collisions << " vertex, " << summary.swap_collisions
            << " swap  tasks " << summary.tasks_paid << "/" << summary.tasks_seen << " paid\n"
            << "local resolution " << summary.local.calls << " calls, "
            << summary.local.fallback_plans << " fallback plans, " << summary.local.budget_exhausted
            << " at the node budget, largest component "
            << (sizes.empty() ? 0 : sizes.rbegin()->first) << "\n"
            << "policies " << library.synthesized() << " synthesized, "
            << library.synthesisSeconds() << " s on the step path, " << library.workerSeconds()
            << " s on the worker (" << library.fromWorker() << " prefetched), " << library.evicted()
            << " evicted, at most " << library.peakStored() << " stored\n"
            << "step ms (median, wall / CPU): " << timing.warm_wall.size()
            << " steps without a new policy " << StepTiming::medianMs(timing.warm_wall) << " / "
            << StepTiming::medianMs(timing.warm_cpu) << ", " << timing.new_wall.size() << " with "
            << StepTiming::medianMs(timing.new_wall) << " / "
            << StepTiming::medianMs(timing.new_cpu) << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Run the DTPP closed loop on a scenario (see README, 'dtpp_run')."};
  std::string scenario_path, trace_path, summary_path, allocator = "maxsum";
  int steps = -1;
  std::uint64_t seed = 1;
  bool no_local = false, quiet = false;
  std::uint64_t max_memory_mib = 4096;
  int prefetch_steps = 0;
  app.add_option("--scenario", scenario_path, "scenario YAML file")->required();
  app.add_option("--steps", steps,
                 "steps to run (default: the last tf, or 100 with a task generator)")
      ->check(CLI::Range(0, 1000000));
  app.add_option("--seed", seed, "seed of the world (flips, observations) and generated tasks")
      ->check(CLI::Validator(
          [](std::string& v) {
            // CLI11 would read "-1" into the unsigned seed as 2^64 - 1.
            return v.find('-') == std::string::npos ? std::string() : "must be >= 0";
          },
          "UINT64"));
  app.add_option("--trace", trace_path, "write the trace (JSON Lines) to this file");
  app.add_option("--summary", summary_path, "write the summary (JSON) to this file");
  app.add_option("--allocator", allocator, "maxsum, bounded, exact or greedy")
      ->check(CLI::IsMember({"maxsum", "bounded", "exact", "greedy"}));
  app.add_flag("--no-local-resolution", no_local,
               "robots follow their policies; collisions possible");
  app.add_flag("--quiet", quiet, "print nothing but errors (no progress lines on stderr)");
  app.add_option("--max-memory", max_memory_mib,
                 "MiB one policy synthesis may need (estimated before it starts)")
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1} << 30))
      ->capture_default_str();
  app.add_option("--prefetch-steps", prefetch_steps,
                 "synthesize the tasks of the next N steps on a worker thread (0: in the step); "
                 "decisions do not change")
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  if (const auto status = dtpp::tool::parseCommandLine(app, argc, argv, "dtpp_run")) return *status;
  return dtpp::tool::runGuarded("dtpp_run", [&] {
    const dtpp::Scenario sc = dtpp::loadScenario(scenario_path);
    dtpp::checkSynthesisBudget(sc, max_memory_mib << 20, "--max-memory");
    const dtpp::ScenarioModels models(sc);
    dtpp::SynthesisOptions synthesis = dtpp::synthesisOptions(sc.planner);
    synthesis.max_policy_bytes = max_memory_mib << 20;  // the estimate is a lower bound
    dtpp::PolicyLibrary library(models.planning, sc.world, synthesis);
    if (prefetch_steps > 0) library.startWorker(prefetch_steps);
    dtpp::ClosedLoopOptions options;
    options.seed = seed;
    options.planner = dtpp::plannerOptions(sc.planner);
    options.planner.allocator = *dtpp::parseAllocatorKind(allocator);
    options.planner.local_resolution = !no_local;
    std::ofstream trace;
    if (!trace_path.empty()) trace = openOutput(trace_path, "--trace");
    dtpp::ClosedLoop loop(sc, models.planning, models.execution, library, options);
    const int total = steps >= 0 ? steps : dtpp::defaultSteps(sc);
    // Long runs say how far they are on stderr every 5 s (stdout keeps the one-line result).
    dtpp::ProgressMeter progress(total, std::chrono::milliseconds(quiet ? 0 : 5000),
                                 dtpp::ProgressMeter::Clock::now());
    StepTiming timing;
    dtpp::EpisodeSummary summary;
    try {
      summary = loop.run(total, [&](const dtpp::TraceStep& r) {
        timing.record(library.newPolicies());
        if (trace) trace << dtpp::traceStepToJson(r).dump() << "\n";
        if (auto line = progress.update(r.t, dtpp::ProgressMeter::Clock::now()))
          std::cerr << "dtpp_run: " << *line << std::endl;
      });
    } catch (const dtpp::SynthesisBudgetExceeded& e) {
      throw dtpp::budgetExceededError(sc, e, "--max-memory");
    }
    nlohmann::json js = dtpp::summaryToJson(summary);
    js["policy_library"] = {{"synthesized", library.synthesized()},
                            {"evicted", library.evicted()},
                            {"peak_stored", library.peakStored()}};
    if (!summary_path.empty()) openOutput(summary_path, "--summary") << js.dump(2) << "\n";
    if (!quiet) printSummary(summary, library, timing);
    return 0;
  });
}
