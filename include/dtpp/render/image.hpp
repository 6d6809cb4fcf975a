#pragma once
// An 8-bit RGBA raster (rows top to bottom), its PNG encoding through libpng, and the few pixel
// operations the renderer needs (box-filter downsampling, pasting, filled rectangles).

#include <cstdint>
#include <string>
#include <vector>

#include "dtpp/render/color.hpp"

namespace dtpp {

/// One pixel, 8 bits per channel.
struct Pixel {
  std::uint8_t r = 0, g = 0, b = 0, a = 0;
  bool operator==(const Pixel& o) const { return r == o.r && g == o.g && b == o.b && a == o.a; }
};

class Image {
 public:
  Image() = default;
  /// A width x height image filled with `fill`. Throws std::invalid_argument for negative sizes.
  Image(int width, int height, Pixel fill = {});

  int width() const { return width_; }
  int height() const { return height_; }
  bool empty() const { return width_ == 0 || height_ == 0; }
  /// Pixel at column x (from the left) and row y (from the top); no bounds check.
  const Pixel& at(int x, int y) const { return data_[static_cast<size_t>(y) * width_ + x]; }
  Pixel& at(int x, int y) { return data_[static_cast<size_t>(y) * width_ + x]; }
  bool inside(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
  /// Tightly packed RGBA bytes, row-major from the top row.
  const std::uint8_t* bytes() const { return reinterpret_cast<const std::uint8_t*>(data_.data()); }
  std::uint8_t* bytes() { return reinterpret_cast<std::uint8_t*>(data_.data()); }
  bool operator==(const Image& o) const {
    return width_ == o.width_ && height_ == o.height_ && data_ == o.data_;
  }

  /// Source-over blend of `color` (straight alpha, additionally scaled by `coverage` in [0, 1])
  /// onto pixel (x, y); ignores pixels outside the image.
  void blend(int x, int y, const Rgba& color, float coverage = 1.0f);
  /// Blends a filled axis-aligned rectangle [x0, x1) x [y0, y1), clipped to the image.
  void fillRect(int x0, int y0, int x1, int y1, const Rgba& color);
  /// Copies `src` with its top-left corner at (x, y), clipped to this image (no blending).
  void paste(const Image& src, int x, int y);

 private:
  int width_ = 0, height_ = 0;
  std::vector<Pixel> data_;
};

static_assert(sizeof(Pixel) == 4, "Pixel must be tightly packed RGBA");

/// Converts a colour to 8-bit channels (rounding, clamped to [0, 255]).
Pixel toPixel(const Rgba& c);
Rgba toRgba(const Pixel& p);

/// Averages factor x factor blocks (a box filter): the anti-aliasing step after supersampled
/// rendering. The size must be a multiple of `factor`; throws std::invalid_argument otherwise.
Image downsample(const Image& src, int factor);

/// Writes an 8-bit RGBA PNG. Throws std::runtime_error naming the path if libpng fails (for
/// instance a missing directory). The output depends only on the pixels (no time stamps).
void writePng(const std::string& path, const Image& image);
/// Reads any PNG libpng understands, converted to 8-bit RGBA. Throws std::runtime_error naming
/// the path on failure.
Image readPng(const std::string& path);

}  // namespace dtpp
