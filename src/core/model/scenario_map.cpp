#include "scenario_map.hpp"

#include "dtpp/core/input_limits.hpp"

namespace dtpp::detail {
namespace {

std::string resolve(const std::string& scenario_file, const std::string& file) {
  if (file.empty() || file[0] == '/') return file;
  const size_t slash = scenario_file.find_last_of('/');
  return slash == std::string::npos ? file : scenario_file.substr(0, slash + 1) + file;
}

OccupancyGrid loadMap(const YamlReader& map, const std::string& scenario_file, double cell_size) {
  map.expectMap({"file", "format"});
  if (!map.has("file")) map.fail("needs 'file'");
  if (!map.has("format")) map.fail("needs 'format' (movingai or map_server)");
  const std::string file = resolve(scenario_file, map.child("file").asString());
  const std::string format = map.child("format").asString();
  if (format == "movingai") {
    OccupancyGrid g = loadMovingAiMap(file);
    g.frame.resolution = cell_size;  // one map character per planning cell
    return g;
  }
  if (format == "map_server") return loadMapServerMap(file, cell_size);
  map.child("format").fail("must be movingai or map_server");
}

}  // namespace

GridWorld parseMapWorld(const YamlReader& scenario, const std::string& scenario_file,
                        double cell_size, MapFrame& frame) {
  if (scenario.has("grid")) scenario.child("grid").fail("give either 'grid' or 'map', not both");
  const OccupancyGrid g = loadMap(scenario.child("map"), scenario_file, cell_size);
  frame = g.frame;
  const size_t n = static_cast<size_t>(g.width) * g.height;
  // The same bound as a 'grid:' scenario (input_limits.hpp), checked before anything is allocated.
  if (n > static_cast<size_t>(limits::kGridCells))
    scenario.child("map").fail("gives a " + std::to_string(g.width) + "x" +
                               std::to_string(g.height) +
                               " planning grid, larger than the limit of " +
                               std::to_string(limits::kGridCells) + " cells");
  std::vector<CellKind> kinds(n, CellKind::kFree);
  std::vector<bool> truth(n, false);
  std::vector<double> prior(n, 0.5);
  for (size_t i = 0; i < n; ++i)
    if (g.blocked[i]) kinds[i] = CellKind::kObstacle;
  if (scenario.has("uncertain")) {
    const YamlReader list = scenario.child("uncertain");
    list.expectSequence();
    for (size_t k = 0; k < list.size(); ++k) {
      const YamlReader u = list.item(k);
      u.expectMap({"cell", "prior", "truth"});
      if (!u.has("cell")) u.fail("needs 'cell'");
      const YamlReader cell_r = u.child("cell");
      const Cell c = cell_r.asCell();
      if (c.x < 0 || c.y < 0 || c.x >= g.width || c.y >= g.height)
        cell_r.fail("is outside the " + std::to_string(g.width) + "x" + std::to_string(g.height) +
                    " map");
      const size_t i = static_cast<size_t>(c.y) * g.width + c.x;
      if (kinds[i] == CellKind::kObstacle) cell_r.fail("is an obstacle in the map");
      if (kinds[i] == CellKind::kUncertain) cell_r.fail("is listed twice");
      kinds[i] = CellKind::kUncertain;
      const double p = u.getDouble("prior", 0.5);
      if (p < 0.0 || p > 1.0) u.child("prior").fail("must be a probability in [0, 1]");
      prior[i] = p;
      const std::string t = u.getString("truth", "free");
      if (t != "free" && t != "blocked") u.child("truth").fail("must be free or blocked");
      truth[i] = t == "blocked";
    }
  }
  return GridWorld(g.width, g.height, std::move(kinds), std::move(truth), std::move(prior));
}

}  // namespace dtpp::detail
