#include "dtpp/render/image.hpp"

#include <png.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace dtpp {

Image::Image(int width, int height, Pixel fill) {
  if (width < 0 || height < 0) throw std::invalid_argument("Image: negative size");
  width_ = width;
  height_ = height;
  data_.assign(static_cast<size_t>(width) * height, fill);
}

void Image::blend(int x, int y, const Rgba& color, float coverage) {
  if (!inside(x, y)) return;
  const float a = std::clamp(color.a * coverage, 0.0f, 1.0f);
  if (a <= 0.0f) return;
  Pixel& p = at(x, y);
  auto channel = [a](std::uint8_t dst, float src) {
    const float v = src * 255.0f * a + dst * (1.0f - a);
    return static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
  };
  p.r = channel(p.r, color.r);
  p.g = channel(p.g, color.g);
  p.b = channel(p.b, color.b);
  const float out_a = a + (p.a / 255.0f) * (1.0f - a);
  p.a = static_cast<std::uint8_t>(std::clamp(std::lround(out_a * 255.0f), 0L, 255L));
}

void Image::fillRect(int x0, int y0, int x1, int y1, const Rgba& color) {
  x0 = std::max(x0, 0);
  y0 = std::max(y0, 0);
  x1 = std::min(x1, width_);
  y1 = std::min(y1, height_);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) blend(x, y, color);
}

void Image::paste(const Image& src, int x, int y) {
  for (int sy = 0; sy < src.height(); ++sy) {
    const int dy = y + sy;
    if (dy < 0 || dy >= height_) continue;
    for (int sx = 0; sx < src.width(); ++sx) {
      const int dx = x + sx;
      if (dx >= 0 && dx < width_) at(dx, dy) = src.at(sx, sy);
    }
  }
}

Pixel toPixel(const Rgba& c) {
  auto q = [](float v) {
    return static_cast<std::uint8_t>(std::clamp(std::lround(v * 255.0f), 0L, 255L));
  };
  return {q(c.r), q(c.g), q(c.b), q(c.a)};
}

Rgba toRgba(const Pixel& p) {
  return rgba8(p.r, p.g, p.b, p.a);
}

Image downsample(const Image& src, int factor) {
  if (factor < 1 || src.width() % factor != 0 || src.height() % factor != 0)
    throw std::invalid_argument("downsample: size is not a multiple of the factor");
  if (factor == 1) return src;
  const int w = src.width() / factor, h = src.height() / factor;
  const unsigned n = static_cast<unsigned>(factor * factor);
  Image out(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      unsigned r = 0, g = 0, b = 0, a = 0;
      for (int dy = 0; dy < factor; ++dy) {
        const Pixel* row = &src.at(x * factor, y * factor + dy);
        for (int dx = 0; dx < factor; ++dx) {
          r += row[dx].r;
          g += row[dx].g;
          b += row[dx].b;
          a += row[dx].a;
        }
      }
      // Integer rounding keeps the filter exactly reproducible.
      out.at(x, y) = {
          static_cast<std::uint8_t>((r + n / 2) / n), static_cast<std::uint8_t>((g + n / 2) / n),
          static_cast<std::uint8_t>((b + n / 2) / n), static_cast<std::uint8_t>((a + n / 2) / n)};
    }
  }
  return out;
}

namespace {

// libpng reports errors through longjmp; this C-style helper keeps C++ objects out of the jump's
// way and returns the message (empty on success).
std::string writePngFile(const char* path, const Image& image) {
  std::FILE* file = std::fopen(path, "wb");
  if (!file) return std::strerror(errno);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_write_struct(&png, nullptr);
    std::fclose(file);
    return "out of memory";
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(file);
    return "libpng error";
  }
  png_init_io(png, file);
  // Rendered pictures are mostly flat colour: the SUB/UP filters with a fast zlib level
  // compress them nearly as well as the defaults at a fraction of the time.
  png_set_compression_level(png, 3);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB | PNG_FILTER_UP);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width()),
               static_cast<png_uint_32>(image.height()), 8, PNG_COLOR_TYPE_RGB_ALPHA,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_BASE, PNG_FILTER_TYPE_BASE);
  png_write_info(png, info);
  for (int y = 0; y < image.height(); ++y)
    png_write_row(
        png, const_cast<png_bytep>(image.bytes() + static_cast<size_t>(y) * image.width() * 4));
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return std::fclose(file) == 0 ? "" : std::strerror(errno);
}

}  // namespace

void writePng(const std::string& path, const Image& image) {
  if (image.empty()) throw std::runtime_error(path + ": cannot write an empty image as PNG");
  const std::string error = writePngFile(path.c_str(), image);
  if (!error.empty()) throw std::runtime_error(path + ": cannot write PNG: " + error);
}

Image readPng(const std::string& path) {
  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str()))
    throw std::runtime_error(path + ": cannot read PNG: " + png.message);
  png.format = PNG_FORMAT_RGBA;
  Image image(static_cast<int>(png.width), static_cast<int>(png.height));
  if (!png_image_finish_read(&png, nullptr, image.bytes(), 0, nullptr)) {
    const std::string msg = png.message;
    png_image_free(&png);
    throw std::runtime_error(path + ": cannot decode PNG: " + msg);
  }
  return image;
}

}  // namespace dtpp
