#include <cmath>
#include <fstream>
#include <sstream>

#include "dtpp/core/error.hpp"
#include "dtpp/core/grid_map.hpp"

namespace dtpp {

std::array<double, 2> MapFrame::cellCentre(const Cell& c) const {
  const double u = (c.x + 0.5) * resolution, v = (c.y + 0.5) * resolution;
  const double cs = std::cos(origin_yaw), sn = std::sin(origin_yaw);
  return {origin_x + cs * u - sn * v, origin_y + sn * u + cs * v};
}

Cell MapFrame::cellAt(double x, double y) const {
  const double dx = x - origin_x, dy = y - origin_y;
  const double cs = std::cos(origin_yaw), sn = std::sin(origin_yaw);
  const double u = cs * dx + sn * dy, v = -sn * dx + cs * dy;
  return {static_cast<int>(std::floor(u / resolution)),
          static_cast<int>(std::floor(v / resolution))};
}

namespace {

std::string lineField(int line) {
  return "line " + std::to_string(line);
}

// "KEY VALUE" header line with a positive integer value.
int headerInt(const std::string& path, int line_no, const std::string& line,
              const std::string& key) {
  std::istringstream in(line);
  std::string k, rest;
  long v = 0;
  if (!(in >> k) || k != key)
    throw InputError(path, lineField(line_no), line, "expected '" + key + " N'");
  if (!(in >> v) || (in >> rest))
    throw InputError(path, lineField(line_no), line, "'" + key + "' needs one integer");
  if (v < 1 || v > kMaxMapSide)
    throw InputError(path, lineField(line_no), line,
                     key + " must be in [1, " + std::to_string(kMaxMapSide) + "]");
  return static_cast<int>(v);
}

bool nextLine(std::istream& in, std::string& line, int& line_no) {
  if (!std::getline(in, line)) return false;
  ++line_no;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return true;
}

}  // namespace

OccupancyGrid loadMovingAiMap(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "(file)", path, "cannot open the map file");
  std::string line;
  int line_no = 0;
  if (!nextLine(in, line, line_no) || line != "type octile")
    throw InputError(path, lineField(line_no), line, "a MovingAI map starts with 'type octile'");
  OccupancyGrid g;
  if (!nextLine(in, line, line_no))
    throw InputError(path, lineField(line_no + 1), "", "missing 'height'");
  g.height = headerInt(path, line_no, line, "height");
  if (!nextLine(in, line, line_no))
    throw InputError(path, lineField(line_no + 1), "", "missing 'width'");
  g.width = headerInt(path, line_no, line, "width");
  if (!nextLine(in, line, line_no) || line != "map")
    throw InputError(path, lineField(line_no), line, "expected 'map' before the rows");
  g.blocked.assign(static_cast<size_t>(g.width) * g.height, false);
  for (int r = 0; r < g.height; ++r) {
    if (!nextLine(in, line, line_no))
      throw InputError(
          path, lineField(line_no + 1), "(end of file)",
          "expected " + std::to_string(g.height) + " rows, found " + std::to_string(r));
    if (static_cast<int>(line.size()) != g.width)
      throw InputError(path, lineField(line_no), line,
                       "row has " + std::to_string(line.size()) + " characters; width is " +
                           std::to_string(g.width));
    const int y = g.height - 1 - r;
    for (int x = 0; x < g.width; ++x) {
      const char c = line[x];
      if (c == '.' || c == 'G') continue;
      if (c != '@' && c != 'O' && c != 'T' && c != 'W')
        throw InputError(path, lineField(line_no) + ", column " + std::to_string(x + 1),
                         std::string(1, c),
                         "unknown map character (use . G free, @ O T W blocked)");
      g.blocked[static_cast<size_t>(y) * g.width + x] = true;
    }
  }
  while (nextLine(in, line, line_no))
    if (!line.empty())
      throw InputError(path, lineField(line_no), line, "text after the last map row");
  return g;
}

}  // namespace dtpp
