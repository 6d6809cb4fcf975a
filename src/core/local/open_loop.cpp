#include "open_loop.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "joint_search.hpp"
#include "prioritized_fallback.hpp"

namespace dtpp {
namespace detail {

double pathValue(const RobotTree& t, const std::vector<ActionId>& plan, int n, int i) {
  double v = 0.0;
  int nd = 0;
  for (int k = 0; k < t.lookahead; ++k) {
    const int e = nd * t.num_actions + plan[static_cast<size_t>(k) * n + i];
    v += t.reward[e];
    nd = t.child[e];
  }
  return v;
}

OpenLoopSolution solveOpenLoop(const std::vector<const RobotTree*>& trees, int lookahead,
                               const OpenLoopSettings& settings, long& steps, long budget) {
  const int n = static_cast<int>(trees.size());
  OpenLoopSolution out;

  // Fallback: from all-IDLE, robots that gain most over idling go first.
  std::vector<RobotPath> paths;
  std::vector<double> idle_values;
  for (const RobotTree* t : trees) {
    paths.push_back(idlePath(*t));
    idle_values.push_back(paths.back().value);
  }
  for (double v : idle_values) out.idle_value += v;
  std::vector<int> priority(n);
  std::iota(priority.begin(), priority.end(), 0);
  std::stable_sort(priority.begin(), priority.end(), [&](int l, int r) {
    return trees[l]->bound[0] - idle_values[l] > trees[r]->bound[0] - idle_values[r];
  });
  const double min_gain =
      settings.tie_tolerance * std::max(1.0, std::abs(out.idle_value + settings.constant));
  out.fallback_steps = improvePaths(trees, priority, settings.fallback_passes, min_gain, paths);

  out.plan.assign(static_cast<size_t>(lookahead) * n, 0);
  double heuristic = 0.0;
  for (int r = 0; r < n; ++r) {
    heuristic += paths[r].value;
    for (int k = 0; k < lookahead; ++k)
      out.plan[static_cast<size_t>(k) * n + r] = paths[r].action[k];
  }

  if (budget > steps) {
    JointSearch search(trees, lookahead);
    double best = heuristic;
    out.optimal = search.maximize(heuristic, steps, budget);
    if (search.found()) {
      out.plan = search.bestActions();
      best = search.bestValue();
      out.from_fallback = false;
    }
    if (out.optimal && settings.tie_break) {
      const double scale = std::max(1.0, std::abs(best + settings.constant));
      if (search.firstAtLeast(best - settings.tie_tolerance * scale, steps, budget) &&
          search.found()) {
        out.plan = search.bestActions();
        out.from_fallback = false;
        out.ordered = true;
      }
    }
    out.joint_nodes = search.jointNodes();
  }

  // Value in the same summation order as idle_value, so that the comparison is exact.
  out.value = 0.0;
  for (int r = 0; r < n; ++r) out.value += pathValue(*trees[r], out.plan, n, r);
  if (out.value < out.idle_value) {  // only through rounding: all-IDLE is as good
    for (int r = 0; r < n; ++r)
      for (int k = 0; k < lookahead; ++k) out.plan[static_cast<size_t>(k) * n + r] = trees[r]->idle;
    out.value = out.idle_value;
  }
  return out;
}

}  // namespace detail
}  // namespace dtpp
