#pragma once
// Small models shared by the model tests.

#include <string>
#include <vector>

#include "dtpp/core/belief.hpp"
#include "dtpp/core/grid_world.hpp"

namespace dtpp::test {

/// A belief's entries, for element-wise comparisons in EXPECT_EQ messages.
inline std::vector<double> asVector(const Belief& b) {
  return {b.data(), b.data() + b.size()};
}

/// Grid world from rows (top row first, '.', '#', 'u' free, 'U' blocked) with a uniform prior.
inline GridWorld gridFromRows(const std::vector<std::string>& rows, double prior = 0.5) {
  const int h = static_cast<int>(rows.size()), w = static_cast<int>(rows[0].size());
  std::vector<CellKind> kinds(static_cast<size_t>(w) * h, CellKind::kFree);
  std::vector<bool> blocked(kinds.size(), false);
  for (int r = 0; r < h; ++r)
    for (int x = 0; x < w; ++x) {
      const size_t i = static_cast<size_t>(h - 1 - r) * w + x;
      const char c = rows[r][x];
      if (c == '#') kinds[i] = CellKind::kObstacle;
      if (c == 'u' || c == 'U') kinds[i] = CellKind::kUncertain;
      blocked[i] = c == 'U';
    }
  return GridWorld(w, h, kinds, blocked, std::vector<double>(kinds.size(), prior));
}

}  // namespace dtpp::test
