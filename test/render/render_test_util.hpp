#pragma once
// Shared helpers of the renderer tests: small worlds built in code and pixel predicates.

#include <cstdlib>
#include <string>
#include <vector>

#include "dtpp/core/grid_world.hpp"
#include "dtpp/render/grid_scene.hpp"
#include "dtpp/render/image.hpp"

namespace dtpp::test {

inline std::string renderDataPath(const std::string& name) {
  return std::string(DTPP_SOURCE_DIR) + "/test/data/render/" + name;
}

/// Grid from rows written top row first ('.', '#', 'u'); y counts from the bottom.
inline GridWorld gridFromRows(const std::vector<std::string>& rows) {
  const int h = static_cast<int>(rows.size()), w = static_cast<int>(rows.front().size());
  std::vector<CellKind> kinds(static_cast<size_t>(w) * h, CellKind::kFree);
  for (int r = 0; r < h; ++r)
    for (int x = 0; x < w; ++x) {
      const char c = rows[r][x];
      kinds[static_cast<size_t>(h - 1 - r) * w + x] = c == '#'   ? CellKind::kObstacle
                                                      : c == 'u' ? CellKind::kUncertain
                                                                 : CellKind::kFree;
    }
  return GridWorld(w, h, kinds, std::vector<bool>(kinds.size(), false),
                   std::vector<double>(kinds.size(), 0.5));
}

/// 5 x 3 world: obstacle at [1, 1], uncertain cells at [3, 1] and [3, 2] (indices 0 and 1).
inline GridSceneState smallState(double belief0 = 0.5, double belief1 = 0.5) {
  GridSceneState st;
  st.world = gridFromRows({"...u.", ".#.u.", "....."});
  st.cell_size = 1.0;
  st.belief = {belief0, belief1};
  st.name = "test";
  return st;
}

inline bool isRed(const Pixel& p) {
  return p.r > 150 && p.g < 90 && p.b < 90;
}

inline int channelDistance(const Pixel& a, const Pixel& b) {
  return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
}

/// Sets DISPLAY aside so every test proves that rendering needs no display.
inline void unsetDisplay() {
  unsetenv("DISPLAY");
}

}  // namespace dtpp::test
