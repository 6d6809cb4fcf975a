#pragma once
// The `map:` alternative to `grid:` in scenario files (README "Large maps and fleets"):
//   map: {file: warehouse.map, format: movingai}      # or format: map_server (a map YAML)
//   uncertain: [{cell: [x, y], prior: 0.5, truth: free}]   # truth: free | blocked
// The file is relative to the scenario file. Uncertain cells must be free in the map.

#include <string>

#include "dtpp/core/grid_map.hpp"
#include "yaml_reader.hpp"

namespace dtpp::detail {

/// The grid world of a scenario with `map:`; `frame` receives the cell-to-metre mapping.
/// `cell_size` is the planning cell size in metres (map_server maps are downsampled to it).
GridWorld parseMapWorld(const YamlReader& scenario, const std::string& scenario_file,
                        double cell_size, MapFrame& frame);

}  // namespace dtpp::detail
