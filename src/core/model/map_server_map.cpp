// ROS map_server maps (see grid_map.hpp for the conventions).

#include <yaml-cpp/yaml.h>

#include <cmath>

#include "dtpp/core/error.hpp"
#include "dtpp/core/grid_map.hpp"
#include "map_image.hpp"
#include "yaml_reader.hpp"

namespace dtpp {
namespace {

struct MapYaml {
  std::string image;
  double resolution = 0.0, occupied_thresh = 0.65, free_thresh = 0.196;
  std::vector<double> origin = {0.0, 0.0, 0.0};
  int negate = 0;
};

std::string directoryOf(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? "" : path.substr(0, slash + 1);
}

MapYaml readMapYaml(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw InputError(path, "(file)", path, "cannot open the map YAML");
  } catch (const YAML::Exception& e) {
    throw InputError(path, "(document)", "", std::string("not valid YAML: ") + e.what());
  }
  const detail::YamlReader r(root, path, "");
  r.expectMap(
      {"image", "resolution", "origin", "occupied_thresh", "free_thresh", "negate", "mode"});
  MapYaml m;
  if (!r.has("image")) throw InputError(path, "image", "", "the map YAML needs an image file");
  if (!r.has("resolution"))
    throw InputError(path, "resolution", "", "the map YAML needs the metres per pixel");
  m.image = r.child("image").asString();
  if (m.image.empty()) r.child("image").fail("must name an image file");
  if (m.image[0] != '/') m.image = directoryOf(path) + m.image;
  m.resolution = r.child("resolution").asDouble();
  if (!(m.resolution > 0.0) || !std::isfinite(m.resolution))
    r.child("resolution").fail("must be > 0 (metres per pixel)");
  if (r.has("origin")) {
    m.origin = r.child("origin").asDoubles();
    if (m.origin.size() != 3) r.child("origin").fail("must be [x, y, yaw]");
    for (double v : m.origin)
      if (!std::isfinite(v)) r.child("origin").fail("must be finite");
  }
  m.occupied_thresh = r.getDouble("occupied_thresh", m.occupied_thresh);
  m.free_thresh = r.getDouble("free_thresh", m.free_thresh);
  if (!(m.occupied_thresh >= 0.0 && m.occupied_thresh <= 1.0))
    r.child("occupied_thresh").fail("must be in [0, 1]");
  if (!(m.free_thresh >= 0.0 && m.free_thresh <= m.occupied_thresh))
    r.child("free_thresh").fail("must be in [0, occupied_thresh]");
  m.negate = r.getInt("negate", 0);
  if (m.negate != 0 && m.negate != 1) r.child("negate").fail("must be 0 or 1");
  if (r.has("mode") && r.child("mode").asString() != "trinary")
    r.child("mode").fail("only 'trinary' is supported");
  return m;
}

}  // namespace

OccupancyGrid loadMapServerMap(const std::string& yaml_path, double cell_size) {
  const MapYaml m = readMapYaml(yaml_path);
  const double ratio = cell_size / m.resolution;
  const long k = std::lround(ratio);
  if (!(cell_size > 0.0) || k < 1 || std::abs(ratio - k) > 1e-6 * ratio)
    throw InputError(yaml_path, "resolution", std::to_string(m.resolution),
                     "the planning cell_size " + std::to_string(cell_size) +
                         " m must be a whole multiple of the map resolution");
  const detail::GrayImage img = detail::readGrayImage(m.image);
  OccupancyGrid g;
  g.width = img.width / static_cast<int>(k);
  g.height = img.height / static_cast<int>(k);
  if (g.width < 1 || g.height < 1)
    throw InputError(yaml_path, "resolution", std::to_string(m.resolution),
                     "the image is smaller than one planning cell");
  g.blocked.assign(static_cast<size_t>(g.width) * g.height, false);
  // Image rows count from the top, cells from the origin at the bottom-left pixel; the partial
  // cells dropped are those at the top and the right, away from the origin.
  for (int py = 0; py < img.height; ++py) {
    const int y = (img.height - 1 - py) / static_cast<int>(k);
    if (y >= g.height) continue;
    for (int px = 0; px < g.width * k; ++px) {
      const double v = img.value[static_cast<size_t>(py) * img.width + px];
      const double occ = m.negate ? v / 255.0 : (255.0 - v) / 255.0;
      if (occ < m.free_thresh) continue;  // free; occupied and unknown pixels block
      g.blocked[static_cast<size_t>(y) * g.width + px / k] = true;
    }
  }
  g.frame.resolution = cell_size;
  g.frame.origin_x = m.origin[0];
  g.frame.origin_y = m.origin[1];
  g.frame.origin_yaw = m.origin[2];
  return g;
}

}  // namespace dtpp
