// Policy-synthesis benchmark (issue "Package foundation"): MDP on a 64x64 grid with tf = 100, and
// PBVI on 7x5 grids with 3 and 4 uncertain cells and tf = 20 (factored and reference solver side
// by side), with the gap to the exact value where the exact belief-tree solver finishes. Usage:
// bench_policy [repetitions]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <random>
#include <string>
#include <vector>

#include "../test/core/model/exact_belief_tree.hpp"
#include "../test/core/model/model_fixtures.hpp"
#include "bench_clock.hpp"
#include "dtpp/core/synthesis.hpp"

using namespace dtpp;
using bench::median;

static double threadCpuMs() {
  return 1e3 * bench::threadCpuSeconds();
}

namespace {

// Thread CPU time of f in ms: stable on a shared machine, unlike wall time.
template <typename F>
double timeMs(F&& f) {
  const double t0 = threadCpuMs();
  f();
  return threadCpuMs() - t0;
}

GridWorld randomGrid(int w, int h, double obstacle_density, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::string> rows(h, std::string(w, '.'));
  for (auto& r : rows)
    for (char& c : r)
      if (std::uniform_real_distribution<double>(0, 1)(rng) < obstacle_density) c = '#';
  rows[h - 1][0] = '.';
  rows[h - 1 - 40][45] = '.';
  return test::gridFromRows(rows);
}

void benchMdp(int reps) {
  const GridWorld w = randomGrid(64, 64, 0.15, 1);
  const Momdp m = buildGridMomdp(w, GridModelParams{});
  const StateId goal = w.stateOf({45, 40});  // 85 moves from [0, 0] without obstacles
  std::vector<double> times;
  double reach = 0;
  for (int i = 0; i < reps; ++i)
    times.push_back(timeMs([&] {
      auto p = synthesizeMdpPolicy(m, {goal}, 100);
      reach = p->evaluate(100, w.stateOf({0, 0}), Belief::Ones(1)).reach_probability;
    }));
  std::printf("MDP 64x64 (%d states), tf=100: median %.2f ms CPU (min %.2f), V_G(start)=%.4f\n",
              m.numStates(), median(times), *std::min_element(times.begin(), times.end()), reach);
}

void benchMomdp(const std::vector<std::string>& rows, Cell start, Cell goal_cell, int horizon,
                int reps, int points, bool exact) {
  const GridWorld w = test::gridFromRows(rows);
  const Momdp m = buildGridMomdp(w, GridModelParams{});
  const StateId s0 = w.stateOf(start), goal = w.stateOf(goal_cell);
  const Belief prior = productBelief(std::vector<double>(w.numUncertain(), 0.5));
  SynthesisOptions opt;
  opt.max_belief_points = points;
  std::vector<double> times, ref_times;
  PolicyValue v, rv;
  SynthesisOptions ref = opt;
  ref.algorithm = PbviAlgorithm::kReference;
  for (int i = 0; i < reps; ++i) {
    times.push_back(timeMs([&] {
      auto p = synthesizeMomdpPolicy(m, {goal}, horizon, prior, {s0}, opt);
      v = p->evaluate(horizon, s0, prior);
    }));
    ref_times.push_back(timeMs([&] {
      auto p = synthesizeMomdpPolicy(m, {goal}, horizon, prior, {s0}, ref);
      rv = p->evaluate(horizon, s0, prior);
    }));
  }
  std::printf(
      "MOMDP 7x5, N_u=%d, tf=%d, %d belief points: median %.1f ms CPU (reference %.1f ms, %.1fx); "
      "V_G=%.6f V_J=%.6f (reference differs by %.1e / %.1e)\n",
      w.numUncertain(), horizon, points, median(times), median(ref_times),
      median(ref_times) / median(times), v.reach_probability, v.value_cost,
      v.reach_probability - rv.reach_probability, v.value_cost - rv.value_cost);
  if (!exact) return;
  test::ExactBeliefTree tree(m, goalMask(m, {goal}));
  const std::vector<double> b(prior.data(), prior.data() + prior.size());
  std::pair<double, double> ex;
  const double ms = timeMs([&] { ex = tree.value(horizon, s0, b); });
  std::printf(
      "  exact belief tree: V_G=%.6f V_J=%.6f (%.0f ms, %zu nodes); gap V_G %.2e, V_J %.2e\n",
      ex.first, ex.second, ms, tree.memoSize(), ex.first - v.reach_probability,
      ex.second - v.value_cost);
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  const int reps = argc > 1 ? std::atoi(argv[1]) : 5;
  const bool exact = argc > 2 && std::string(argv[2]) == "--exact";
  benchMdp(reps * 4);
  // A wall at x = 3 whose two gaps are uncertain; the others sit beside the ways around.
  const std::vector<std::string> three = {"...#...", "...u...", "...#.u.", "...u...", "...#..."};
  const std::vector<std::string> four = {"...#...", "...u...", ".u.#.u.", "...u...", "...#..."};
  for (int pts : {32, 64, 128}) benchMomdp(three, {0, 0}, {6, 0}, 20, reps, pts, false);
  for (int pts : {32, 64, 128}) benchMomdp(four, {0, 0}, {6, 0}, 20, reps, pts, false);
  // Gap to the exact belief-tree value where that is computable (shorter horizons).
  for (int h : {8, 10}) {
    benchMomdp(three, {0, 0}, {6, 0}, h, reps, 64, exact);
    benchMomdp(four, {0, 0}, {6, 0}, h, reps, 64, exact);
  }
  return 0;
}
