#include "dtpp/core/allocation/dual_bound.hpp"

#include <algorithm>
#include <cmath>

namespace dtpp {

namespace {

// U(lambda); `uses[a]` receives how many factors put agent a in their maximizing subset.
double evaluate(const FactorGraph& graph, const std::vector<double>& lambda, std::vector<int>& uses,
                std::vector<double>& scratch) {
  double total = 0.0;
  for (double l : lambda) total += l;
  std::fill(uses.begin(), uses.end(), 0);
  for (int k = 0; k < graph.numTasks(); ++k) {
    const FactorTable& table = graph.table(k);
    const auto& candidates = graph.candidatesOf(k);
    const std::size_t subsets = std::size_t{1} << table.size();
    scratch.resize(subsets);
    scratch[0] = 0.0;
    double best = table.value(0);
    std::uint32_t best_mask = 0;
    for (std::uint32_t mask = 1; mask < subsets; ++mask) {
      scratch[mask] = scratch[mask & (mask - 1)] + lambda[candidates[__builtin_ctz(mask)]];
      const double v = table.value(mask) - scratch[mask];
      if (v > best) {
        best = v;
        best_mask = mask;
      }
    }
    total += best;
    for (int b = 0; b < table.size(); ++b)
      if (best_mask & (1u << b)) ++uses[candidates[b]];
  }
  return total;
}

}  // namespace

DualBound lagrangianUpperBound(const FactorGraph& graph, double lower_bound, int iterations) {
  const int n = graph.numAgents();
  std::vector<double> lambda(n, 0.0), scratch;
  std::vector<int> uses(n, 0);
  DualBound out;
  out.multipliers = lambda;
  out.value = evaluate(graph, lambda, uses, scratch);
  double scale = 1.0;  // Polyak step factor, halved when the bound stalls
  int stalled = 0;
  for (int it = 0; it < iterations; ++it) {
    const double value = evaluate(graph, lambda, uses, scratch);
    if (value < out.value) {
      out.value = value;
      out.multipliers = lambda;
      stalled = 0;
    } else if (++stalled >= 10) {
      scale *= 0.5;
      stalled = 0;
    }
    // Subgradient of U at lambda: 1 - uses (projected: no step down from lambda_i = 0).
    double norm = 0.0;
    for (int a = 0; a < n; ++a) {
      const double g = 1.0 - uses[a];
      if (!(lambda[a] <= 0.0 && g > 0.0)) norm += g * g;
    }
    const double gap = value - lower_bound;
    if (norm == 0.0 || !(gap > 1e-12 * std::max(1.0, std::abs(value)))) break;  // optimal dual
    const double step = scale * gap / norm;
    for (int a = 0; a < n; ++a) lambda[a] = std::max(0.0, lambda[a] - step * (1.0 - uses[a]));
  }
  return out;
}

}  // namespace dtpp
