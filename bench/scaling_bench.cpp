// bench_scaling (issue 16, "Scaling curves"): how synthesis and the closed-loop step grow.
//
// (1) Synthesis against map size: one task's MOMDP policy (goal and start far apart, tf = the
//     map side, N_u uncertain cells placed seeded on free cells) on random maps 10x10 .. 64x64
//     (20 % obstacles, the same recipe as scripts/make_maps.py) and on the shipped warehouse
//     (161x63, tf = 80): factored PBVI on 1 thread (thread CPU, median of --reps) and on 2
//     threads (wall and process CPU), and the reference solver once (--reference-up-to cells)
//     with the old/new CPU ratio and the largest value difference at the start.
// (2) The closed loop against fleet size: warehouse_50_robots.yaml with its first R robots and
//     min(20, R) live tasks, --steps steps: per step thread CPU split into policy synthesis
//     (PolicyLibrary) and the rest (allocation + local resolution), medians and totals.
// Message volume is not measured here (the decentralized runtime is not part of this bench).
//
//     Also the distribution of Obtain_partition component sizes (robots resolved together).
//
//   bench_scaling [--reps 3] [--steps 40] [--reference-up-to 4096] [--json FILE] [--loop-only]

#include <time.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <deque>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>

#include "bench_clock.hpp"
#include "dtpp/core/loop/closed_loop.hpp"
#include "dtpp/core/scenario_models.hpp"
#include "dtpp/core/task_synthesis.hpp"

namespace {

using namespace dtpp;

using bench::median;
using bench::processCpuSeconds;
using bench::threadCpuSeconds;
std::string sourceDir() {
  return bench::sourceDir(__FILE__);
}
double threadCpu() {
  return threadCpuSeconds();
}
double processCpu() {
  return processCpuSeconds();
}
double wall() {
  return bench::wallSeconds();
}

// BFS distances over free cells from `from` (-1 unreachable).
std::vector<int> distances(const GridWorld& w, StateId from) {
  std::vector<int> d(w.numStates(), -1);
  std::deque<StateId> q{from};
  d[from] = 0;
  while (!q.empty()) {
    const StateId s = q.front();
    q.pop_front();
    for (ActionId a = 0; a < 4; ++a) {
      const StateId n = w.stateOf(actionTarget(w.cellOf(s), a));
      if (n >= 0 && d[n] < 0) d[n] = d[s] + 1, q.push_back(n);
    }
  }
  return d;
}

// Random map (largest free component kept) with `nu` uncertain cells on free cells.
GridWorld randomWorld(int n, int nu, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<CellKind> kinds(static_cast<size_t>(n) * n, CellKind::kFree);
  for (auto& k : kinds)
    if (rng() % 5 == 0) k = CellKind::kObstacle;
  const GridWorld tmp(n, n, kinds, std::vector<bool>(kinds.size()),
                      std::vector<double>(kinds.size(), 0.5));
  StateId best = 0;
  std::vector<int> best_d;
  for (StateId s = 0; s < tmp.numStates(); s += std::max(1, tmp.numStates() / 8)) {
    const auto d = distances(tmp, s);
    if (std::count_if(d.begin(), d.end(), [](int x) { return x >= 0; }) >
        std::count_if(best_d.begin(), best_d.end(), [](int x) { return x >= 0; }))
      best = s, best_d = d;
  }
  (void)best;
  for (StateId s = 0; s < tmp.numStates(); ++s)
    if (best_d[s] < 0)
      kinds[static_cast<size_t>(tmp.cellOf(s).y) * n + tmp.cellOf(s).x] = CellKind::kObstacle;
  for (int placed = 0; placed < nu;) {
    auto& k = kinds[rng() % kinds.size()];
    if (k == CellKind::kFree) k = CellKind::kUncertain, ++placed;
  }
  return GridWorld(n, n, kinds, std::vector<bool>(kinds.size()),
                   std::vector<double>(kinds.size(), 0.5));
}

// Goal: the free cell farthest (within tf) from the start = the first free cell.
std::pair<StateId, StateId> startAndGoal(const GridWorld& w, int tf) {
  StateId start = 0;
  while (w.kind(w.cellOf(start)) != CellKind::kFree) ++start;
  const auto d = distances(w, start);
  StateId goal = start;
  for (StateId s = 0; s < w.numStates(); ++s)
    if (d[s] >= 0 && d[s] <= tf * 3 / 4 && d[s] > d[goal] && w.kind(w.cellOf(s)) == CellKind::kFree)
      goal = s;
  return {start, goal};
}

nlohmann::json synthesisCase(const std::string& label, const GridWorld& w, int tf, int reps,
                             bool reference) {
  const GridModelParams params;
  const Momdp m = buildGridMomdp(w, params);
  const auto [start, goal] = startAndGoal(w, tf);
  const Belief prior = priorBelief(w);
  SynthesisOptions one, two, ref;
  two.threads = 2;
  ref.algorithm = PbviAlgorithm::kReference;
  std::vector<double> cpu1, wall2, cpu2;
  PolicyValue v;
  for (int r = 0; r < reps; ++r) {
    double c = threadCpu();
    const auto p = synthesizeMomdpPolicy(m, {goal}, tf, prior, {}, one);
    cpu1.push_back(threadCpu() - c);
    v = p->evaluate(tf, start, prior);
    const double t = wall(), pc = processCpu();
    synthesizeMomdpPolicy(m, {goal}, tf, prior, {}, two);
    wall2.push_back(wall() - t);
    cpu2.push_back(processCpu() - pc);
  }
  nlohmann::json j = {{"case", label},
                      {"states", m.numStates()},
                      {"uncertain", w.numUncertain()},
                      {"tf", tf},
                      {"factored_cpu_s", median(cpu1)},
                      {"factored_2t_wall_s", median(wall2)},
                      {"factored_2t_cpu_s", median(cpu2)},
                      {"V_G", v.reach_probability},
                      {"V_J", v.value_cost}};
  std::printf("| %s | %d | %d | %d | %.3f | %.3f / %.3f |", label.c_str(), m.numStates(),
              w.numUncertain(), tf, median(cpu1), median(wall2), median(cpu2));
  if (reference) {
    const double c = threadCpu();
    const auto p = synthesizeMomdpPolicy(m, {goal}, tf, prior, {}, ref);
    const double rc = threadCpu() - c;
    const PolicyValue rv = p->evaluate(tf, start, prior);
    const double dv = std::max(std::abs(rv.reach_probability - v.reach_probability),
                               std::abs(rv.value_cost - v.value_cost));
    j["reference_cpu_s"] = rc;
    j["max_value_difference"] = dv;
    std::printf(" %.2f | %.0fx | %.1e |", rc, rc / median(cpu1), dv);
  } else {
    std::printf(" - | - | - |");
  }
  std::printf(" %.6f / %.4f |\n", v.reach_probability, v.value_cost);
  return j;
}

nlohmann::json loopCase(const Scenario& full, int robots, int steps) {
  Scenario s = full;
  s.agents.resize(robots);
  s.task_generator->tasks_alive = std::min(20, robots);
  s.task_generator->candidates.clear();
  const ScenarioModels models(s);
  PolicyLibrary lib(models.planning, s.world, synthesisOptions(s.planner));
  ClosedLoopOptions o;
  o.planner = plannerOptions(s.planner);
  ClosedLoop loop(s, models.planning, models.execution, lib, o);
  std::vector<double> warm, synth_steps, all;
  double synth_total = 0.0;
  int collisions = 0;
  std::map<size_t, long> cluster_sizes;  // Obtain_partition component size -> count over steps
  double c0 = threadCpu(), s0 = lib.synthesisSeconds();
  loop.start();
  for (int t = 0; t < steps; ++t) {
    const double c = threadCpu(), sy = lib.synthesisSeconds();
    const TraceStep rec = loop.step();
    const double dc = threadCpu() - c, ds = lib.synthesisSeconds() - sy;
    collisions += rec.vertex_collisions + rec.swap_collisions;
    for (const auto& c : loop.currentPlan().components) ++cluster_sizes[c.size()];
    all.push_back(dc);
    if (ds > 0.0)
      synth_steps.push_back(ds);
    else
      warm.push_back(dc);
  }
  synth_total = lib.synthesisSeconds() - s0;
  const double total = threadCpu() - c0;
  std::printf("| %d | %d | %.1f | %.1f | %d | %.2f | %.2f | %.2f | %d | %d |\n", robots,
              std::min(20, robots), 1e3 * median(warm), 1e3 * median(all), lib.synthesized(),
              lib.synthesized() ? synth_total / lib.synthesized() : 0.0, synth_total, total,
              loop.summary().tasks_paid, collisions);
  std::string hist;
  nlohmann::json jh = nlohmann::json::object();
  for (const auto& [size, count] : cluster_sizes) {
    hist += (hist.empty() ? "" : ", ") + std::to_string(size) + ": " + std::to_string(count);
    jh[std::to_string(size)] = count;
  }
  std::printf("  cluster sizes (robots per local-resolution component: count over %d steps): %s\n",
              steps, hist.c_str());
  return {{"robots", robots},
          {"cluster_sizes", jh},
          {"tasks_alive", std::min(20, robots)},
          {"warm_step_ms_median", 1e3 * median(warm)},
          {"step_ms_median", 1e3 * median(all)},
          {"policies", lib.synthesized()},
          {"synthesis_s_total", synth_total},
          {"cpu_s_total", total},
          {"collisions", collisions},
          {"tasks_paid", loop.summary().tasks_paid},
          {"steps", steps}};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Synthesis and closed-loop step against map and fleet size (issue 16)."};
  int reps = 3, steps = 40, reference_up_to = 4096;
  bool loop_only = false;
  std::string json_path;
  app.add_option("--reps", reps, "repetitions of each synthesis");
  app.add_option("--steps", steps, "closed-loop steps per fleet size");
  app.add_option("--reference-up-to", reference_up_to,
                 "run the reference solver up to this many states");
  app.add_option("--json", json_path, "write the results as JSON");
  app.add_flag("--loop-only", loop_only, "skip the synthesis part");
  CLI11_PARSE(app, argc, argv);
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  nlohmann::json out = {{"synthesis", nlohmann::json::array()}, {"loop", nlohmann::json::array()}};
  std::printf(
      "## Synthesis against map size\n\n| map | states | N_u | tf | factored CPU s (1 thread) | "
      "2 threads wall / CPU s | reference CPU s | old/new | max dV | V_G / V_J "
      "|\n|---|---|---|---|---|---|---|---|---|---|\n");
  for (int n : {10, 16, 32, 48, 64}) {
    if (loop_only) break;
    const GridWorld w = randomWorld(n, 4, 100 + n);
    out["synthesis"].push_back(
        synthesisCase("random " + std::to_string(n) + "x" + std::to_string(n), w, n, reps,
                      w.numStates() <= reference_up_to));
  }
  const Scenario wh = loadScenario(sourceDir() + "/scenarios/warehouse_50_robots.yaml");
  if (!loop_only) {
    const GridWorld w6 = randomWorld(64, 6, 164);
    out["synthesis"].push_back(synthesisCase("random 64x64", w6, 64, reps, false));
    out["synthesis"].push_back(synthesisCase("warehouse 161x63", wh.world, 80, reps, false));
  }
  std::printf(
      "\n## Closed loop against fleet size (warehouse 161x63, %d steps)\n\n| robots | live tasks | "
      "warm step ms (median) | step ms (median) | policies | s / policy | synthesis s | CPU s | "
      "tasks paid | collisions |\n"
      "|---|---|---|---|---|---|---|---|---|---|\n",
      steps);
  for (int r : {2, 5, 10, 20, 50}) out["loop"].push_back(loopCase(wh, r, steps));
  if (!json_path.empty()) std::ofstream(json_path) << out.dump(1) << "\n";
  return 0;
}
