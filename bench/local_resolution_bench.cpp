// Local-resolution benchmark (issue 4): time per LocalResolver::resolve call against component
// size (2..6 robots) and lookahead T (1..4) on dense random configurations of an 8 x 8 grid with
// obstacles (the paper's grid MOMDP, 10 % move failure), policies from exact MDP synthesis.
// Targets: median < 1 ms for 3 robots with T = 3, < 20 ms for 4 robots with T = 4.
// optimal%: status proven optimal for the configured objective; open_opt%: the open-loop
// (paper) problem solved exactly; mean_steps: search steps per call (node_budget counts these).
// Wall time and thread CPU time are both reported: the machine may be shared.
// Usage: bench_local_resolution [--configs N] [--momdp] [--recourse|--no-recourse] [--budget N]
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "bench_clock.hpp"
#include "dtpp/core/grid_world.hpp"
#include "dtpp/core/local/local_resolver.hpp"
#include "dtpp/core/synthesis.hpp"

using namespace dtpp;
using bench::quantile;

static double threadCpuMs() {
  return 1e3 * bench::threadCpuSeconds();
}
using Clock = std::chrono::steady_clock;

namespace {

GridWorld makeWorld(bool uncertain) {
  // Row 0 is the top. '#' obstacle, '?' uncertain.
  const std::vector<std::string> rows = {"........", ".##..#..", "........", "..#.?#..",
                                         "..#.....", "....##..", ".#..?...", "........"};
  const int h = static_cast<int>(rows.size()), w = static_cast<int>(rows[0].size());
  std::vector<CellKind> kinds(static_cast<size_t>(w) * h, CellKind::kFree);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const char c = rows[h - 1 - y][x];
      kinds[static_cast<size_t>(y) * w + x] =
          c == '#'   ? CellKind::kObstacle
          : c == '?' ? (uncertain ? CellKind::kUncertain : CellKind::kFree)
                     : CellKind::kFree;
    }
  return GridWorld(w, h, kinds, std::vector<bool>(kinds.size(), false),
                   std::vector<double>(kinds.size(), 0.5));
}

struct Cellstats {
  std::vector<double> ms, cpu_ms;
  int optimal = 0, open_optimal = 0;
  double steps = 0.0;
};

}  // namespace

int main(int argc, char** argv) {
  int configs = 200;
  bool momdp = false, recourse = LocalResolutionOptions{}.first_step_recourse;
  long budget = LocalResolutionOptions{}.node_budget;
  CLI::App app{"Local resolution benchmark: time per resolve() call"};
  app.add_option("--configs", configs, "random configurations per (n, T) cell")
      ->check(CLI::PositiveNumber);
  app.add_flag("--momdp", momdp, "two uncertain cells (|E| = 4) instead of an MDP");
  app.add_flag("--recourse,!--no-recourse", recourse,
               "first_step_recourse on or off (default: the library default)");
  app.add_option("--budget", budget, "node_budget")->check(CLI::NonNegativeNumber);
  CLI11_PARSE(app, argc, argv);
  const GridWorld world = makeWorld(momdp);
  const Momdp m = buildGridMomdp(world, GridModelParams{});
  const Belief belief = productBelief(std::vector<double>(world.numUncertain(), 0.5));
  const LocalResolver solver(m);
  constexpr int kPolicyHorizon = 14;

  std::map<StateId, TaskPolicyPtr> policies;
  auto policyFor = [&](StateId goal) {
    auto it = policies.find(goal);
    if (it == policies.end())
      it = policies.emplace(goal, synthesizePolicy(m, {goal}, kPolicyHorizon, belief, {})).first;
    return it->second;
  };

  std::printf(
      "local resolution: %s, %d states, |E| = %d, %d configurations per cell, "
      "recourse %s, node_budget %ld\n",
      momdp ? "MOMDP (2 uncertain cells, b = 0.5 each)" : "MDP", m.numStates(), m.numEnvs(),
      configs, recourse ? "on" : "off", budget);
  std::printf("%-3s %-2s %10s %10s %10s %10s %9s %9s %11s\n", "n", "T", "median_ms", "cpu_med_ms",
              "p90_ms", "max_ms", "optimal%", "open_opt%", "mean_steps");
  std::mt19937_64 rng(2024);
  for (int n = 2; n <= 6; ++n)
    for (int horizon = 1; horizon <= 4; ++horizon) {
      Cellstats st;
      LocalResolutionOptions opt;
      opt.lookahead = horizon;
      opt.first_step_recourse = recourse;
      opt.node_budget = budget;
      const int window = n <= 4 ? 3 : 4;
      for (int c = 0; c < configs; ++c) {
        // A dense cluster that forms one component, goals anywhere.
        std::vector<LocalRobot> robots;
        for (int attempt = 0; attempt < 1000; ++attempt) {
          robots.clear();
          std::uniform_int_distribution<int> ox(0, world.width() - window),
              oy(0, world.height() - window), dx(0, window - 1);
          const int x0 = ox(rng), y0 = oy(rng);
          std::vector<StateId> used;
          for (int tries = 0; tries < 100 && static_cast<int>(robots.size()) < n; ++tries) {
            const StateId s = world.stateOf({x0 + dx(rng), y0 + dx(rng)});
            if (s < 0 || std::find(used.begin(), used.end(), s) != used.end()) continue;
            used.push_back(s);
            LocalRobot r;
            r.id = static_cast<int>(robots.size());
            r.state = s;
            robots.push_back(r);
          }
          if (static_cast<int>(robots.size()) < n) continue;
          if (solver.partition(used).size() == 1) break;
        }
        std::uniform_int_distribution<int> goal(0, m.numStates() - 1), togo(horizon, 12);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        for (LocalRobot& r : robots) {
          if (u(rng) < 0.2) continue;  // uncommitted
          r.policy = policyFor(goal(rng));
          r.steps_to_go = togo(rng);
          r.delta_reward = 1.0 + 19.0 * u(rng);
        }
        const double c0 = threadCpuMs();
        const auto t0 = Clock::now();
        const LocalResolutionResult res = solver.resolve(robots, belief, opt);
        st.ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
        st.cpu_ms.push_back(threadCpuMs() - c0);
        st.optimal += res.status != LocalResolutionStatus::kBudgetExhausted;
        st.open_optimal += res.stats.open_loop_optimal;
        st.steps += static_cast<double>(res.stats.search_steps);
      }
      std::printf("%-3d %-2d %10.4f %10.4f %10.4f %10.3f %9.1f %9.1f %11.0f\n", n, horizon,
                  quantile(st.ms, 0.5), quantile(st.cpu_ms, 0.5), quantile(st.ms, 0.9),
                  quantile(st.ms, 1.0), 100.0 * st.optimal / configs,
                  100.0 * st.open_optimal / configs, st.steps / configs);
    }
  return 0;
}
