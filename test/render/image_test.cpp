#include "dtpp/render/image.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <stdexcept>

#include "dtpp/render/contact_sheet.hpp"

namespace dtpp {
namespace {

std::string tempPath(const std::string& name) {
  return "/tmp/dtpp_image_test_" + std::to_string(getpid()) + "_" + name;
}

TEST(Image, PngRoundTripIsExact) {
  Image img(7, 5);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 7; ++x)
      img.at(x, y) = {static_cast<std::uint8_t>(x * 30), static_cast<std::uint8_t>(y * 50),
                      static_cast<std::uint8_t>(x * y), static_cast<std::uint8_t>(255 - x)};
  const std::string path = tempPath("roundtrip.png");
  writePng(path, img);
  const Image back = readPng(path);
  std::remove(path.c_str());
  EXPECT_EQ(back.width(), 7);
  EXPECT_EQ(back.height(), 5);
  EXPECT_TRUE(back == img);
}

TEST(Image, PngOutputIsDeterministic) {
  Image img(16, 16, {10, 200, 30, 255});
  const std::string a = tempPath("a.png"), b = tempPath("b.png");
  writePng(a, img);
  writePng(b, img);
  auto slurp = [](const std::string& p) {
    std::FILE* f = std::fopen(p.c_str(), "rb");
    std::string s;
    for (int c; (c = std::fgetc(f)) != EOF;) s.push_back(static_cast<char>(c));
    std::fclose(f);
    return s;
  };
  EXPECT_EQ(slurp(a), slurp(b));
  std::remove(a.c_str());
  std::remove(b.c_str());
}

TEST(Image, WritingIntoMissingDirectoryThrowsNamingThePath) {
  try {
    writePng("/nonexistent_dir_dtpp/x.png", Image(2, 2));
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent_dir_dtpp/x.png"), std::string::npos);
  }
  EXPECT_THROW(readPng("/nonexistent_dir_dtpp/x.png"), std::runtime_error);
}

TEST(Image, DownsampleAveragesBlocks) {
  Image img(4, 2);
  // Left block: 0, 10, 20, 30 -> 15; right block: all 255 -> 255.
  img.at(0, 0) = {0, 0, 0, 255};
  img.at(1, 0) = {10, 10, 10, 255};
  img.at(0, 1) = {20, 20, 20, 255};
  img.at(1, 1) = {30, 30, 30, 255};
  for (int y = 0; y < 2; ++y)
    for (int x = 2; x < 4; ++x) img.at(x, y) = {255, 255, 255, 255};
  const Image d = downsample(img, 2);
  ASSERT_EQ(d.width(), 2);
  ASSERT_EQ(d.height(), 1);
  EXPECT_EQ(d.at(0, 0).r, 15);
  EXPECT_EQ(d.at(1, 0).g, 255);
  EXPECT_THROW(downsample(Image(3, 2), 2), std::invalid_argument);
}

TEST(Image, BlendIsSourceOver) {
  Image img(1, 1, {0, 0, 200, 255});
  img.blend(0, 0, rgba8(255, 0, 0), 0.25f);
  // 0.25 * 255 + 0.75 * 0 = 63.75 -> 64; blue 0.75 * 200 = 150.
  EXPECT_EQ(img.at(0, 0).r, 64);
  EXPECT_EQ(img.at(0, 0).b, 150);
  img.blend(5, 5, rgba8(255, 0, 0));  // outside: ignored
}

TEST(ContactSheet, PlacesFramesInRowsWithGaps) {
  std::vector<Image> frames;
  for (int i = 0; i < 5; ++i)
    frames.emplace_back(10, 6, Pixel{static_cast<std::uint8_t>(40 * (i + 1)), 0, 0, 255});
  const Image sheet = composeContactSheet(frames, 3, 2, rgba8(0, 0, 255));
  EXPECT_EQ(sheet.width(), 3 * 10 + 4 * 2);
  EXPECT_EQ(sheet.height(), 2 * 6 + 3 * 2);
  EXPECT_EQ(sheet.at(2, 2).r, 40);                        // frame 0
  EXPECT_EQ(sheet.at(2 + 2 * 12, 2).r, 120);              // frame 2
  EXPECT_EQ(sheet.at(2 + 12, 2 + 8).r, 200);              // frame 4, second row
  EXPECT_EQ(sheet.at(2 + 2 * 12 + 1, 2 + 8 + 1).b, 255);  // empty sixth slot: background
  EXPECT_EQ(sheet.at(0, 0).b, 255);                       // gap
  EXPECT_EQ(automaticSheetColumns(3), 3);
  EXPECT_EQ(automaticSheetColumns(6), 3);
  EXPECT_EQ(automaticSheetColumns(10), 4);
  frames.emplace_back(11, 6);
  EXPECT_THROW(composeContactSheet(frames, 0, 0, {}), std::invalid_argument);
  EXPECT_THROW(composeContactSheet({}, 0, 0, {}), std::invalid_argument);
}

}  // namespace
}  // namespace dtpp
