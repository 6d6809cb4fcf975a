#include "dtpp/render/scene.hpp"

namespace dtpp {

Eigen::AlignedBox3d markerBounds(const std::vector<SceneMarker>& markers) {
  Eigen::AlignedBox3d box;  // Empty.
  for (const SceneMarker& m : markers) {
    if (m.type == MarkerType::kTextViewFacing) {
      box.extend(m.position);
      continue;
    }
    // Half the largest extent bounds any rotation of the primitive about its centre.
    const double r = 0.5 * m.scale.cwiseAbs().maxCoeff();
    if (m.points.empty()) {
      box.extend(m.position + Eigen::Vector3d::Constant(r));
      box.extend(m.position - Eigen::Vector3d::Constant(r));
      continue;
    }
    const bool scaled_points = m.type == MarkerType::kTriangleList;
    for (const Eigen::Vector3d& p : m.points) {
      const Eigen::Vector3d q =
          m.position +
          m.orientation * (scaled_points ? Eigen::Vector3d(p.cwiseProduct(m.scale)) : p);
      const double pad = scaled_points ? 0.0 : r;
      box.extend(q + Eigen::Vector3d::Constant(pad));
      box.extend(q - Eigen::Vector3d::Constant(pad));
    }
  }
  return box;
}

}  // namespace dtpp
