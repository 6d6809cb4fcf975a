// MovingAI and map_server loaders on files with known content, and malformed files: each must
// fail with an InputError naming the file and the field or line.

#include <gtest/gtest.h>
#include <png.h>

#include <unistd.h>
#include <cstdio>
#include <fstream>
#include <string>

#include "dtpp/core/error.hpp"
#include "dtpp/core/grid_map.hpp"
#include "dtpp/core/scenario.hpp"

namespace dtpp {
namespace {

class TempDir {
 public:
  TempDir() {
    char tmpl[] = "/tmp/dtpp_map_test_XXXXXX";
    dir_ = mkdtemp(tmpl);
  }
  ~TempDir() { std::system(("rm -rf " + dir_).c_str()); }
  std::string write(const std::string& name, const std::string& text) const {
    const std::string path = dir_ + "/" + name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }

 private:
  std::string dir_;
};

const char* kMap =
    "type octile\nheight 3\nwidth 4\nmap\n"
    "..@.\n"
    "G.T.\n"
    "O..W\n";

TEST(MovingAiMap, LoadsKnownContentWithTheTopRowLast) {
  TempDir d;
  const OccupancyGrid g = loadMovingAiMap(d.write("a.map", kMap));
  ASSERT_EQ(g.width, 4);
  ASSERT_EQ(g.height, 3);
  // Bottom row (y = 0) is the last file row "O..W".
  EXPECT_TRUE(g.isBlocked({0, 0}));
  EXPECT_FALSE(g.isBlocked({1, 0}));
  EXPECT_TRUE(g.isBlocked({3, 0}));
  EXPECT_FALSE(g.isBlocked({0, 1}));  // G is free
  EXPECT_TRUE(g.isBlocked({2, 1}));   // T
  EXPECT_TRUE(g.isBlocked({2, 2}));   // @
  int blocked = 0;
  for (bool b : g.blocked) blocked += b;
  EXPECT_EQ(blocked, 4);
}

TEST(MovingAiMap, CrLfLinesAreAccepted) {
  TempDir d;
  const OccupancyGrid g =
      loadMovingAiMap(d.write("a.map", "type octile\r\nheight 1\r\nwidth 2\r\nmap\r\n.@\r\n"));
  EXPECT_EQ(g.width, 2);
  EXPECT_TRUE(g.isBlocked({1, 0}));
}

// (file content, the field or line the message must name, the value it must quote)
struct Bad {
  std::string content, field, value;
};

TEST(MovingAiMap, MalformedFilesNameFileLineAndValue) {
  const std::vector<Bad> bad = {
      {"", "line 0", ""},
      {"type grid\nheight 1\nwidth 1\nmap\n.\n", "line 1", "type grid"},
      {"type octile\nwidth 1\nheight 1\nmap\n.\n", "line 2", "width 1"},
      {"type octile\nheight x\nwidth 1\nmap\n.\n", "line 2", "height x"},
      {"type octile\nheight 0\nwidth 1\nmap\n", "line 2", "height 0"},
      {"type octile\nheight 99999\nwidth 1\nmap\n", "line 2", "height 99999"},
      {"type octile\nheight 1\nwidth 2 3\nmap\n..\n", "line 3", "width 2 3"},
      {"type octile\nheight 1\nwidth 2\nrows\n..\n", "line 4", "rows"},
      {"type octile\nheight 2\nwidth 2\nmap\n..\n", "line 6", "(end of file)"},
      {"type octile\nheight 1\nwidth 3\nmap\n..\n", "line 5", ".."},
      {"type octile\nheight 1\nwidth 2\nmap\n.x\n", "line 5, column 2", "x"},
      {"type octile\nheight 1\nwidth 2\nmap\n..\n@@\n", "line 6", "@@"},
  };
  TempDir d;
  for (size_t i = 0; i < bad.size(); ++i) {
    const std::string path = d.write("bad" + std::to_string(i) + ".map", bad[i].content);
    try {
      loadMovingAiMap(path);
      ADD_FAILURE() << "case " << i << " loaded";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), path) << i;
      EXPECT_EQ(e.field(), bad[i].field) << i << ": " << e.what();
      EXPECT_EQ(e.value(), bad[i].value) << i << ": " << e.what();
    }
  }
  EXPECT_THROW(loadMovingAiMap(d.write("missing/none.map", "")), InputError);
}

// 4 x 4 pixels at 0.5 m, P2: the top-left pixel occupied (0), one unknown (128) pixel bottom right.
const char* kPgm =
    "P2\n# comment\n4 4\n255\n0 254 254 254\n254 254 254 254\n254 254 254 254\n254 254 254 128\n";

std::string mapYaml(const std::string& image, const std::string& extra = "") {
  return "image: " + image + "\nresolution: 0.5\norigin: [-1.0, 2.0, 0.0]\n" + extra;
}

TEST(MapServerMap, DownsamplesAnyOccupiedOrUnknownPixelBlocksTheCell) {
  TempDir d;
  d.write("m.pgm", kPgm);
  const std::string yaml = d.write("m.yaml", mapYaml("m.pgm"));
  const OccupancyGrid full = loadMapServerMap(yaml, 0.5);
  ASSERT_EQ(full.width, 4);
  EXPECT_TRUE(full.isBlocked({0, 3}));  // top-left pixel is the top row
  EXPECT_TRUE(full.isBlocked({3, 0}));  // unknown blocks
  EXPECT_FALSE(full.isBlocked({1, 1}));
  const OccupancyGrid half = loadMapServerMap(yaml, 1.0);
  ASSERT_EQ(half.width, 2);
  ASSERT_EQ(half.height, 2);
  EXPECT_TRUE(half.isBlocked({0, 1}));
  EXPECT_TRUE(half.isBlocked({1, 0}));
  EXPECT_FALSE(half.isBlocked({1, 1}));
  EXPECT_FALSE(half.isBlocked({0, 0}));
  // Cell [0, 0] of 1 m starts at the origin: its centre is origin + 0.5 m.
  const auto c = half.frame.cellCentre({0, 0});
  EXPECT_DOUBLE_EQ(c[0], -0.5);
  EXPECT_DOUBLE_EQ(c[1], 2.5);
  EXPECT_EQ(half.frame.cellAt(0.9, 3.9), (Cell{1, 1}));
}

TEST(MapServerMap, NegateAndBinaryPgm) {
  TempDir d;
  const std::string bytes = std::string("P5\n2 1\n255\n") + char(0) + char(255);
  d.write("b.pgm", bytes);
  const OccupancyGrid g = loadMapServerMap(d.write("b.yaml", mapYaml("b.pgm", "negate: 1\n")), 0.5);
  EXPECT_FALSE(g.isBlocked({0, 0}));  // negate: black is free
  EXPECT_TRUE(g.isBlocked({1, 0}));
}

TEST(MapServerMap, PngImage) {
  TempDir d;
  const std::string png = d.write("p.png", "");
  const unsigned char pixels[] = {255, 0,   255,   // top row: the middle pixel occupied
                                  255, 255, 100};  // bottom row: 100 is occupancy 0.61: unknown
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = 3;
  image.height = 2;
  image.format = PNG_FORMAT_GRAY;
  ASSERT_TRUE(png_image_write_to_file(&image, png.c_str(), 0, pixels, 0, nullptr));
  const OccupancyGrid g = loadMapServerMap(d.write("p.yaml", mapYaml("p.png")), 0.5);
  ASSERT_EQ(g.width, 3);
  ASSERT_EQ(g.height, 2);
  EXPECT_FALSE(g.isBlocked({0, 1}));
  EXPECT_TRUE(g.isBlocked({1, 1}));
  EXPECT_FALSE(g.isBlocked({0, 0}));
  EXPECT_TRUE(g.isBlocked({2, 0}));
}

TEST(MapServerMap, MalformedFilesNameFileFieldAndValue) {
  TempDir d;
  d.write("ok.pgm", kPgm);
  struct Case {
    std::string yaml, image_name, image, field;
  };
  const std::vector<Case> bad = {
      {"resolution: 0.5\n", "", "", "image"},
      {"image: ok.pgm\n", "", "", "resolution"},
      {mapYaml("ok.pgm").replace(mapYaml("ok.pgm").find("0.5"), 3, "-1"), "", "", "resolution"},
      {mapYaml("ok.pgm", "occupied_thresh: 1.5\n"), "", "", "occupied_thresh"},
      {mapYaml("ok.pgm", "free_thresh: 0.9\n"), "", "", "free_thresh"},
      {mapYaml("ok.pgm", "negate: 2\n"), "", "", "negate"},
      {"image: ok.pgm\nresolution: 0.5\norigin: [1, 2]\n", "", "", "origin"},
      {mapYaml("ok.pgm", "colour: red\n"), "", "", "colour"},
      {mapYaml("ok.pgm", "mode: scale\n"), "", "", "mode"},
      {mapYaml("x.bmp"), "", "", "image"},
      {mapYaml("none.pgm"), "", "", "(file)"},
      {mapYaml("p1.pgm"), "p1.pgm", "P1\n1 1\n1\n", "magic"},
      {mapYaml("p2.pgm"), "p2.pgm", "P5\n-3 1\n255\n", "width"},
      {mapYaml("p3.pgm"), "p3.pgm", "P5\n2 2\n0\n", "maxval"},
      {mapYaml("p4.pgm"), "p4.pgm", "P5\n4 4\n255\nab", "data"},
      {mapYaml("p5.pgm"), "p5.pgm", "P2\n2 1\n255\n0 300\n", "sample 1"},
      {mapYaml("p6.png"), "p6.png", "not a png", "(png)"},
      {"image: [\n", "", "", "(document)"},
  };
  for (size_t i = 0; i < bad.size(); ++i) {
    if (!bad[i].image_name.empty()) d.write(bad[i].image_name, bad[i].image);
    const std::string yaml = d.write("bad" + std::to_string(i) + ".yaml", bad[i].yaml);
    try {
      loadMapServerMap(yaml, 0.5);
      ADD_FAILURE() << "case " << i << " loaded";
    } catch (const InputError& e) {
      EXPECT_NE(e.field().find(bad[i].field), std::string::npos) << i << ": " << e.what();
      EXPECT_EQ(e.file().rfind("/tmp/dtpp_map_test_", 0), 0u) << i << ": names the file";
      EXPECT_NE(std::string(e.what()).find(e.file()), std::string::npos) << e.what();
    }
  }
  // The planning cell must be a whole number of pixels.
  EXPECT_THROW(loadMapServerMap(d.write("ok.yaml", mapYaml("ok.pgm")), 0.75), InputError);
}

TEST(ScenarioMap, MapScenarioWithUncertainCellsAndFrame) {
  TempDir d;
  d.write("a.map", kMap);
  const Scenario s = parseScenario(
      "map: {file: a.map, format: movingai}\n"
      "uncertain: [{cell: [1, 0], prior: 0.3, truth: blocked}]\n"
      "agents: [{id: 1, start: [0, 1]}]\n",
      d.write("s.yaml", ""));
  EXPECT_EQ(s.world.width(), 4);
  ASSERT_EQ(s.world.numUncertain(), 1);
  EXPECT_EQ(s.world.uncertainCell(0), (Cell{1, 0}));
  EXPECT_DOUBLE_EQ(s.world.priorBlocked(0), 0.3);
  EXPECT_TRUE(s.world.trulyBlocked(0));
  EXPECT_EQ(s.world.kind({2, 1}), CellKind::kObstacle);
  EXPECT_DOUBLE_EQ(s.frame.cellCentre({1, 1})[0], 1.5);
}

TEST(ScenarioMap, BadMapSectionsNameTheField) {
  TempDir d;
  d.write("a.map", kMap);
  const std::string agents = "agents: [{id: 1, start: [0, 1]}]\n";
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"map: {file: a.map, format: png}\n", "map.format"},
      {"map: {format: movingai}\n", "map"},
      {"map: {file: a.map, format: movingai}\ngrid: [\"..\"]\n", "grid"},
      {"map: {file: a.map, format: movingai}\nuncertain: [{cell: [2, 1]}]\n", "uncertain[0].cell"},
      {"map: {file: a.map, format: movingai}\nuncertain: [{cell: [9, 0]}]\n", "uncertain[0].cell"},
      {"map: {file: a.map, format: movingai}\nuncertain: [{cell: [1, 0], truth: maybe}]\n",
       "uncertain[0].truth"},
      {"map: {file: a.map, format: movingai}\nuncertain: [{cell: [1, 0], prior: 2}]\n",
       "uncertain[0].prior"},
  };
  for (const auto& [text, field] : bad) {
    try {
      parseScenario(text + agents, d.write("s.yaml", ""));
      ADD_FAILURE() << text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), field) << e.what();
    }
  }
}

}  // namespace
}  // namespace dtpp
