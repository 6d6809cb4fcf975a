#pragma once
// Occupancy maps from the files users already have, turned into planning grids:
// - MovingAI benchmark maps (.map: "type octile", "height H", "width W", "map", then H rows;
//   '.' and 'G' free, '@', 'O', 'T', 'W' blocked; any other character is an error). One map
//   character is one planning cell; the first row is the top of the map (largest y).
// - ROS map_server maps (YAML with image, resolution, origin, occupied_thresh, free_thresh,
//   negate; image PGM P5/P2 or PNG). A pixel's occupancy is p = (255 - v) / 255 (v / 255 when
//   negate is 1); it is free when p < free_thresh and blocked otherwise (unknown pixels block, as
//   a planner must not enter them). The planning grid has cells of cell_size metres, a whole
//   number k >= 1 of pixels wide: a cell is blocked if ANY of its k x k pixels is blocked, and the
//   pixels of a last partial row or column of cells are dropped.
// Cell [x, y] covers the square of side frame.resolution whose lower-left corner is
// origin + (x, y) * resolution in the map frame (rotated by origin yaw), as in map_server.

#include <array>
#include <string>
#include <vector>

#include "dtpp/core/grid_world.hpp"

namespace dtpp {

/// Where the planning grid sits in the map frame (metres, radians).
struct MapFrame {
  double resolution = 1.0;  ///< Metres per planning cell.
  double origin_x = 0.0;    ///< Map-frame position of the lower-left corner of cell [0, 0].
  double origin_y = 0.0;
  double origin_yaw = 0.0;  ///< Rotation of the grid about that corner.

  /// Map-frame [x, y] of the centre of cell c.
  std::array<double, 2> cellCentre(const Cell& c) const;
  /// The cell containing map-frame point (x, y) (may lie outside the grid).
  Cell cellAt(double x, double y) const;
};

/// A planning-resolution occupancy grid.
struct OccupancyGrid {
  int width = 0, height = 0;
  std::vector<bool> blocked;  ///< Indexed by y * width + x, y from the bottom.
  MapFrame frame;
  bool isBlocked(const Cell& c) const { return blocked[static_cast<size_t>(c.y) * width + c.x]; }
};

/// Largest side (cells or pixels) the loaders accept.
constexpr int kMaxMapSide = 8192;

/// Loads a MovingAI .map file (frame: resolution 1 m, origin 0). Throws InputError naming the
/// file, the line and the offending text.
OccupancyGrid loadMovingAiMap(const std::string& path);

/// Loads a map_server YAML and its image, downsampled to cells of `cell_size` metres (a whole
/// multiple of the map resolution, within 1e-6). Throws InputError naming the file, the field
/// (or image line/byte) and the value.
OccupancyGrid loadMapServerMap(const std::string& yaml_path, double cell_size);

}  // namespace dtpp
