#include "dtpp/render/color.hpp"

#include <array>

namespace dtpp {

Rgba robotColor(int index) {
  // Blue, orange, purple, cyan, magenta, brown, light blue, white: none reads as the red, green
  // or yellow of obstacles, uncertain cells and goals.
  static const std::array<Rgba, 8> kPalette = {
      rgba8(40, 110, 230), rgba8(255, 140, 20), rgba8(150, 90, 220),  rgba8(20, 200, 220),
      rgba8(230, 60, 200), rgba8(150, 100, 70), rgba8(120, 170, 255), rgba8(235, 235, 235)};
  const int n = static_cast<int>(kPalette.size());
  return kPalette[((index % n) + n) % n];
}

}  // namespace dtpp
