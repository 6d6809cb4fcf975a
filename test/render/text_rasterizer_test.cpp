#include "dtpp/render/text_rasterizer.hpp"

#include <gtest/gtest.h>

#include "dtpp/core/error.hpp"

namespace dtpp {
namespace {

// Bounding box of pixels that differ from the background.
struct Ink {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1, count = 0;
};
Ink inkOf(const Image& img, const Pixel& bg) {
  Ink k;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x)
      if (!(img.at(x, y) == bg)) {
        k.x0 = std::min(k.x0, x);
        k.y0 = std::min(k.y0, y);
        k.x1 = std::max(k.x1, x);
        k.y1 = std::max(k.y1, y);
        ++k.count;
      }
  return k;
}

TEST(TextRasterizer, MeasuresRealGlyphMetrics) {
  TextRasterizer t(kDefaultFontPath);
  const TextExtent one = t.measure("8", 40), three = t.measure("888", 40);
  EXPECT_GT(one.width, 10);
  // Digits are tabular in DejaVu Sans: three are three times as wide, up to rounding.
  EXPECT_NEAR(three.width, 3 * one.width, 2);
  EXPECT_GT(t.measure("W", 40).width, t.measure("i", 40).width);
  EXPECT_NEAR(t.measure("8", 80).width, 2 * one.width, 2);
  EXPECT_GT(one.ascent, 25);
  EXPECT_GT(one.descent, 0);
}

TEST(TextRasterizer, DrawsInkInsideTheAlignedBox) {
  TextRasterizer t(kDefaultFontPath);
  const Pixel bg{0, 0, 0, 255};
  Image img(200, 100, bg);
  t.draw(img, "42", 100, 50, 32, rgba8(255, 255, 255), TextAlign::kCenter, TextAlign::kCenter);
  const Ink ink = inkOf(img, bg);
  ASSERT_GT(ink.count, 50);
  const TextExtent e = t.measure("42", 32);
  EXPECT_NEAR(0.5 * (ink.x0 + ink.x1), 100.0, 3.0);
  EXPECT_LE(ink.x1 - ink.x0 + 1, e.width + 1);
  EXPECT_GE(ink.x1 - ink.x0 + 1, e.width - 6);
  // Digits are centred vertically on the anchor, and as tall as about 0.73 em (DejaVu's cap
  // height).
  EXPECT_NEAR(0.5 * (ink.y0 + ink.y1 + 1), 50.0, 1.5);
  EXPECT_NEAR(ink.y1 - ink.y0 + 1, 0.73 * 32, 2.0);
  // Top-aligned text starts at the ascent line: its ink begins below y.
  Image top(200, 100, bg);
  t.draw(top, "42", 10, 20, 32, rgba8(255, 255, 255));
  const Ink k = inkOf(top, bg);
  EXPECT_NEAR(k.y1 + 1, 20 + e.ascent, 1.5);  // digits end on the baseline
  // Some pixels are fully covered: white.
  bool saturated = false;
  for (int y = ink.y0; y <= ink.y1; ++y)
    for (int x = ink.x0; x <= ink.x1; ++x) saturated |= img.at(x, y).r == 255;
  EXPECT_TRUE(saturated);
}

TEST(TextRasterizer, HaloWidensTheInk) {
  TextRasterizer t(kDefaultFontPath);
  const Pixel bg{128, 128, 128, 255};
  Image plain(120, 60, bg), halo(120, 60, bg);
  t.draw(plain, "R1", 10, 10, 24, rgba8(255, 255, 255));
  t.draw(halo, "R1", 10, 10, 24, rgba8(255, 255, 255), TextAlign::kStart, TextAlign::kStart, 2,
         rgba8(0, 0, 0));
  const Ink a = inkOf(plain, bg), b = inkOf(halo, bg);
  EXPECT_GT(b.count, a.count);
  EXPECT_LE(b.x0, a.x0 - 2);
  EXPECT_GE(b.x1, a.x1 + 2);
}

TEST(TextRasterizer, MissingFontIsAnInputError) {
  try {
    TextRasterizer t("/nonexistent/font.ttf");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "font");
    EXPECT_EQ(e.value(), "/nonexistent/font.ttf");
  }
}

TEST(TextRasterizer, DecodesUtf8) {
  EXPECT_EQ(decodeUtf8("a\xE2\x86\x92"
                       "b"),
            (std::u32string{U'a', U'\u2192', U'b'}));
  EXPECT_EQ(decodeUtf8("\xC2\xB7"), std::u32string{U'\u00b7'});
  EXPECT_EQ(decodeUtf8("\xFF"
                       "x"),
            (std::u32string{U'\uFFFD', U'x'}));
  EXPECT_EQ(decodeUtf8("\xE2\x86"), (std::u32string{U'\uFFFD', U'\uFFFD'}));
}

}  // namespace
}  // namespace dtpp
