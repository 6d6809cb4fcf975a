#pragma once
// Colours of the renderer: straight (not premultiplied) RGBA in [0, 1], the layout of
// std_msgs/ColorRGBA so that live markers convert field by field.

#include <cstdint>

namespace dtpp {

struct Rgba {
  float r = 0.0f;
  float g = 0.0f;
  float b = 0.0f;
  float a = 1.0f;

  /// Same colour with another opacity.
  Rgba withAlpha(float alpha) const { return {r, g, b, alpha}; }
  bool operator==(const Rgba& o) const { return r == o.r && g == o.g && b == o.b && a == o.a; }
  bool operator!=(const Rgba& o) const { return !(*this == o); }
};

/// From 8-bit channels (0..255).
inline Rgba rgba8(int r, int g, int b, int a = 255) {
  return {r / 255.0f, g / 255.0f, b / 255.0f, a / 255.0f};
}

/// Linear interpolation a + (b - a) t, per channel, t in [0, 1].
inline Rgba mix(const Rgba& a, const Rgba& b, float t) {
  return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t,
          a.a + (b.a - a.a) * t};
}

/// Distinct robot colours that stay clear of the scene's semantic colours (red obstacles, green
/// uncertain cells, yellow goals). `index` may be any non-negative number; the palette repeats.
Rgba robotColor(int index);

}  // namespace dtpp
