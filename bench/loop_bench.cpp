// bench_loop: the closed loop over many seeded episodes.
//
// (1) Monte Carlo: per setting (turtlebot experiment; the dense setting with --dense) and per
//     allocator (maxsum, exact, greedy), the same seeds 1..N: mean pure reward with a 95 %
//     confidence interval (normal approximation, mean +- 1.96 sd / sqrt(N)), and paired
//     differences to the exact allocator per seed with their intervals. Along the max-sum
//     episodes, every step's allocation is also solved exactly: how often max-sum's assignment
//     is below the optimum of the same problem, and by how much.
// (2) Speed: whole 100-step episodes, median over episodes, wall and thread-CPU time, with the
//     policy synthesis reported separately (PolicyLibrary::synthesisSeconds): "warm" shares a
//     library synthesized beforehand for every free cell at the longest horizon, "cold" builds
//     a fresh library per episode (lazy synthesis inside the episode).
//
//   bench_loop [--episodes 500] [--steps 100] [--dense] [--json FILE] [--speed-only|--mc-only]
//
// Results and the reproducing command: bench/results_loop.md.

#include <time.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench_clock.hpp"
#include "dtpp/core/allocation/exact_solver.hpp"
#include "dtpp/core/loop/closed_loop.hpp"
#include "dtpp/core/scenario_models.hpp"
#include "dtpp/core/task_synthesis.hpp"

namespace {

using namespace dtpp;

using bench::median;
std::string sourceDir() {
  return bench::sourceDir(__FILE__);
}
double cpuNow() {
  return bench::threadCpuSeconds();
}
double wallNow() {
  return bench::wallSeconds();
}

struct MeanCi {
  double mean = 0.0, sd = 0.0, lo = 0.0, hi = 0.0;
};

MeanCi meanCi(const std::vector<double>& x) {
  MeanCi m;
  const double n = static_cast<double>(x.size());
  for (double v : x) m.mean += v / n;
  double ss = 0.0;
  for (double v : x) ss += (v - m.mean) * (v - m.mean);
  m.sd = x.size() > 1 ? std::sqrt(ss / (n - 1)) : 0.0;
  const double half = 1.96 * m.sd / std::sqrt(n);
  m.lo = m.mean - half;
  m.hi = m.mean + half;
  return m;
}

nlohmann::json ciJson(const MeanCi& m) {
  return {{"mean", m.mean}, {"sd", m.sd}, {"ci95", {m.lo, m.hi}}};
}

/// A scenario with its models, built like dtpp_run.
struct Setting {
  explicit Setting(const std::string& path)
      : scenario(loadScenario(path)),
        planning(buildGridMomdp(scenario.world, scenario.model)),
        execution(buildGridMomdp(scenario.world, executionParams(scenario.model))) {}
  std::unique_ptr<PolicyLibrary> newLibrary() const {
    return std::make_unique<PolicyLibrary>(planning, scenario.world,
                                           synthesisOptions(scenario.planner));
  }
  /// Every free cell at the generator's longest horizon: later episodes never synthesize.
  void warm(PolicyLibrary& lib) const {
    const int h = scenario.task_generator ? scenario.task_generator->horizon_max : 1;
    lib.keepAll(true);  // a warm library keeps every policy
    for (StateId s = 0; s < scenario.world.numStates(); ++s)
      if (scenario.world.kind(scenario.world.cellOf(s)) == CellKind::kFree)
        lib.policy({scenario.world.cellOf(s)}, h);
  }
  ClosedLoopOptions options(std::uint64_t seed, AllocatorKind k) const {
    ClosedLoopOptions o;
    o.seed = seed;
    o.planner = plannerOptions(scenario.planner);
    o.planner.allocator = k;
    return o;
  }
  Scenario scenario;
  Momdp planning;
  Momdp execution;
};

struct AllocStats {
  std::string name;
  std::vector<double> pure, collected, cost, seconds;
  long collisions = 0;
  long tasks_paid = 0;
};

nlohmann::json monteCarlo(const std::string& label, const std::string& path, int episodes,
                          int steps) {
  Setting s(path);
  std::unique_ptr<PolicyLibrary> lib = s.newLibrary();
  const double t_warm = wallNow();
  s.warm(*lib);
  std::printf("\n## Monte Carlo: %s (%d episodes x %d steps, seeds 1..%d)\n\n", label.c_str(),
              episodes, steps, episodes);
  std::printf("library: %d policies synthesized in %.2f s (wall %.2f s)\n\n", lib->synthesized(),
              lib->synthesisSeconds(), wallNow() - t_warm);

  const ExactSolver exact;
  long gap_steps = 0, gap_suboptimal = 0;
  double gap_sum = 0.0, gap_max = 0.0;
  std::vector<AllocStats> all;
  for (AllocatorKind k : {AllocatorKind::kMaxSum, AllocatorKind::kExact, AllocatorKind::kGreedy}) {
    AllocStats st;
    st.name = toString(k);
    for (int e = 1; e <= episodes; ++e) {
      ClosedLoop loop(s.scenario, s.planning, s.execution, *lib, s.options(e, k));
      const double t0 = cpuNow();
      std::function<void(const TraceStep&)> on_step;
      if (k == AllocatorKind::kMaxSum)
        on_step = [&](const TraceStep&) {
          const StepPlan& plan = loop.currentPlan();
          if (plan.problem.tasks.empty()) return;
          const AllocationResult best = exact.solve(plan.problem);
          const double gap = best.objective - plan.allocation.objective;
          ++gap_steps;
          if (gap > 1e-9 * problemScale(plan.problem)) {
            ++gap_suboptimal;
            gap_sum += gap;
            gap_max = std::max(gap_max, gap);
          }
        };
      const EpisodeSummary sum = loop.run(steps, on_step);
      st.seconds.push_back(cpuNow() - t0);
      st.pure.push_back(sum.pure_reward);
      st.collected.push_back(sum.collected_reward);
      st.cost.push_back(sum.total_cost);
      st.collisions += sum.vertex_collisions + sum.swap_collisions;
      st.tasks_paid += sum.tasks_paid;
    }
    all.push_back(std::move(st));
  }

  nlohmann::json out = {{"scenario", label},
                        {"file", path},
                        {"episodes", episodes},
                        {"steps", steps},
                        {"allocators", nlohmann::json::array()},
                        {"paired", nlohmann::json::array()}};
  std::printf(
      "| allocator | mean pure reward | 95%% CI | sd | mean collected | mean cost | "
      "tasks paid / episode | collisions |\n|---|---|---|---|---|---|---|---|\n");
  for (const AllocStats& st : all) {
    const MeanCi p = meanCi(st.pure), c = meanCi(st.collected), k = meanCi(st.cost);
    std::printf("| %s | %.2f | [%.2f, %.2f] | %.2f | %.2f | %.2f | %.2f | %ld |\n", st.name.c_str(),
                p.mean, p.lo, p.hi, p.sd, c.mean, k.mean, double(st.tasks_paid) / episodes,
                st.collisions);
    nlohmann::json a = {{"name", st.name},
                        {"pure_reward", ciJson(p)},
                        {"collected_reward", ciJson(c)},
                        {"cost", ciJson(k)},
                        {"tasks_paid_per_episode", double(st.tasks_paid) / episodes},
                        {"collisions", st.collisions},
                        {"median_cpu_seconds_per_episode", median(st.seconds)}};
    out["allocators"].push_back(a);
  }
  std::printf(
      "\nPaired differences of pure reward, per seed (A - B):\n\n"
      "| A - B | mean | 95%% CI | sd | seeds A > B | seeds A < B |\n|---|---|---|---|---|---|\n");
  const AllocStats& ex = all[1];
  for (size_t i : {size_t(0), size_t(2)}) {
    std::vector<double> d;
    int better = 0, worse = 0;
    for (int e = 0; e < episodes; ++e) {
      d.push_back(all[i].pure[e] - ex.pure[e]);
      better += d.back() > 1e-9;
      worse += d.back() < -1e-9;
    }
    const MeanCi m = meanCi(d);
    std::printf("| %s - exact | %+.3f | [%+.3f, %+.3f] | %.2f | %d | %d |\n", all[i].name.c_str(),
                m.mean, m.lo, m.hi, m.sd, better, worse);
    nlohmann::json pj = ciJson(m);
    pj["a"] = all[i].name;
    pj["b"] = "exact";
    pj["seeds_a_better"] = better;
    pj["seeds_a_worse"] = worse;
    out["paired"].push_back(pj);
  }
  std::printf(
      "\nPer-step allocation gap along the max-sum episodes (same problem solved "
      "exactly): %ld of %ld steps below the optimum (%.3f %%), mean gap when below "
      "%.4f, max %.4f reward units\n",
      gap_suboptimal, gap_steps, 100.0 * gap_suboptimal / std::max(1L, gap_steps),
      gap_suboptimal ? gap_sum / gap_suboptimal : 0.0, gap_max);
  out["allocation_gap"] = {{"steps", gap_steps},
                           {"steps_below_optimum", gap_suboptimal},
                           {"mean_gap_when_below", gap_suboptimal ? gap_sum / gap_suboptimal : 0.0},
                           {"max_gap", gap_max}};
  return out;
}

struct SpeedRow {
  std::vector<double> wall, cpu, synth;
};

SpeedRow timeEpisodes(const Setting& s, int episodes, int steps, bool cold, PolicyLibrary* shared) {
  SpeedRow r;
  for (int e = 1; e <= episodes; ++e) {
    std::unique_ptr<PolicyLibrary> own;
    PolicyLibrary* lib = shared;
    if (cold) {
      own = s.newLibrary();
      lib = own.get();
    }
    const double synth0 = lib->synthesisSeconds();
    const double w0 = wallNow(), c0 = cpuNow();
    ClosedLoop loop(s.scenario, s.planning, s.execution, *lib,
                    s.options(e, AllocatorKind::kMaxSum));
    loop.run(steps);
    r.wall.push_back(wallNow() - w0);
    r.cpu.push_back(cpuNow() - c0);
    r.synth.push_back(lib->synthesisSeconds() - synth0);
  }
  return r;
}

nlohmann::json speed(const std::string& label, const std::string& path, int steps, int warm_eps,
                     int cold_eps, double target) {
  Setting s(path);
  std::unique_ptr<PolicyLibrary> lib = s.newLibrary();
  const double w0 = wallNow();
  s.warm(*lib);
  const double warm_wall = wallNow() - w0;
  const SpeedRow warm = timeEpisodes(s, warm_eps, steps, false, lib.get());
  const SpeedRow cold = timeEpisodes(s, cold_eps, steps, true, nullptr);
  // synthesisSeconds is wall time, so the rest of a cold episode is wall minus synthesis.
  std::vector<double> cold_rest;
  for (size_t i = 0; i < cold.wall.size(); ++i) cold_rest.push_back(cold.wall[i] - cold.synth[i]);
  std::printf("| %s | warm | %d | %.1f | %.1f | 0 | %.1f | %s |\n", label.c_str(), warm_eps,
              1e3 * median(warm.wall), 1e3 * median(warm.cpu), 1e3 * target,
              median(warm.wall) < target ? "met" : "missed");
  std::printf("| %s | cold | %d | %.1f | %.1f | %.1f (rest %.1f) | %.1f | %s |\n", label.c_str(),
              cold_eps, 1e3 * median(cold.wall), 1e3 * median(cold.cpu), 1e3 * median(cold.synth),
              1e3 * median(cold_rest), 1e3 * target, median(cold.wall) < target ? "met" : "missed");
  std::printf("|   (%s: library warm-up, %d policies) | | | %.1f wall | %.1f synthesis | | | |\n",
              label.c_str(), lib->synthesized(), 1e3 * warm_wall, 1e3 * lib->synthesisSeconds());
  return {{"scenario", label},
          {"steps", steps},
          {"target_seconds", target},
          {"warm",
           {{"episodes", warm_eps},
            {"median_wall", median(warm.wall)},
            {"median_cpu", median(warm.cpu)},
            {"max_wall", *std::max_element(warm.wall.begin(), warm.wall.end())}}},
          {"cold",
           {{"episodes", cold_eps},
            {"median_wall", median(cold.wall)},
            {"median_cpu", median(cold.cpu)},
            {"median_synthesis", median(cold.synth)},
            {"median_wall_without_synthesis", median(cold_rest)}}},
          {"warmup",
           {{"policies", lib->synthesized()},
            {"synthesis_seconds", lib->synthesisSeconds()},
            {"wall_seconds", warm_wall}}}};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Closed-loop Monte Carlo and speed benchmark (bench/results_loop.md)."};
  int episodes = 500, steps = 100, speed_warm = 200, speed_cold = 10;
  bool dense = false, speed_only = false, mc_only = false;
  std::string json_path, scenarios = sourceDir() + "/scenarios";
  app.add_option("--episodes", episodes, "Monte Carlo episodes per allocator")
      ->check(CLI::Range(2, 1000000));
  app.add_option("--steps", steps, "steps per Monte Carlo episode")->check(CLI::Range(1, 100000));
  app.add_option("--speed-warm", speed_warm, "warm episodes timed per setting")
      ->check(CLI::Range(1, 100000));
  app.add_option("--speed-cold", speed_cold, "cold episodes timed per setting")
      ->check(CLI::Range(1, 100000));
  app.add_flag("--dense", dense, "also run the Monte Carlo table on the dense setting");
  app.add_flag("--speed-only", speed_only, "only the speed part");
  app.add_flag("--mc-only", mc_only, "only the Monte Carlo part");
  app.add_option("--scenarios", scenarios, "directory with the scenario files");
  app.add_option("--json", json_path, "write the results as JSON (scripts/plot_montecarlo.py)");
  CLI11_PARSE(app, argc, argv);

  const std::string tb = scenarios + "/turtlebot_experiment.yaml";
  const std::string dn = scenarios + "/dense_8_robots.yaml";
  nlohmann::json out = {{"benchmark", "bench_loop"},
                        {"confidence", 0.95},
                        {"interval", "normal approximation: mean +- 1.96 sd / sqrt(n)"},
                        {"settings", nlohmann::json::array()},
                        {"speed", nlohmann::json::array()}};
  try {
    if (!speed_only) {
      out["settings"].push_back(monteCarlo("turtlebot_experiment", tb, episodes, steps));
      if (dense) out["settings"].push_back(monteCarlo("dense_8_robots", dn, episodes, steps));
    }
    if (!mc_only) {
      std::printf(
          "\n## Speed: whole 100-step episodes, max-sum (median over episodes)\n\n"
          "| setting | library | episodes | median wall ms | median CPU ms | median "
          "synthesis ms (wall) | target ms | |\n|---|---|---|---|---|---|---|---|\n");
      out["speed"].push_back(speed("turtlebot_experiment", tb, 100, speed_warm, speed_cold, 0.1));
      out["speed"].push_back(speed("dense_8_robots", dn, 100, std::max(1, speed_warm / 4),
                                   std::max(1, speed_cold / 2), 2.0));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_loop: %s\n", e.what());
    return 1;
  }
  if (!json_path.empty()) {
    std::ofstream f(json_path);
    if (!f) {
      std::fprintf(stderr, "bench_loop: cannot write %s\n", json_path.c_str());
      return 1;
    }
    f << out.dump(2) << "\n";
  }
  return 0;
}
