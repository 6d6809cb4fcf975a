#include "marker_drawer.hpp"

#include <algorithm>
#include <array>

#include "gl_primitives.hpp"

namespace dtpp {

using gl::color;
using gl::multMatrix;

namespace {

Rgba pointColor(const SceneMarker& mk, size_t i) {
  return i < mk.colors.size() ? mk.colors[i] : mk.color;
}
Eigen::Vector3d world(const SceneMarker& mk, const Eigen::Vector3d& p) {
  return mk.position + mk.orientation.normalized() * p;
}
void lit(bool on) {
  if (on)
    glEnable(GL_LIGHTING);
  else
    glDisable(GL_LIGHTING);
}

}  // namespace

MarkerDrawer::MarkerDrawer(const CameraMatrices& m, int ss) : m_(m), ss_(ss) {
  right_ = m.view.block<1, 3>(0, 0).transpose();
  up_ = m.view.block<1, 3>(1, 0).transpose();
}

bool MarkerDrawer::draw(const SceneMarker& mk) {
  switch (mk.type) {
    case MarkerType::kCube:
    case MarkerType::kSphere:
    case MarkerType::kCylinder:
      drawShape(mk);
      return true;
    case MarkerType::kCubeList:
    case MarkerType::kSphereList:
      drawShapeList(mk);
      return true;
    case MarkerType::kArrow:
      drawArrow(mk);
      return true;
    case MarkerType::kLineStrip:
    case MarkerType::kLineList:
      drawLines(mk);
      return true;
    case MarkerType::kPoints:
      drawPoints(mk);
      return true;
    case MarkerType::kTriangleList:
      drawTriangles(mk);
      return true;
    case MarkerType::kTextViewFacing:
    case MarkerType::kMeshResource:
      return false;
  }
  return false;
}

void MarkerDrawer::drawShape(const SceneMarker& mk) {
  const Eigen::Vector3d& s = mk.scale;
  lit(true);
  color(mk.color);
  glPushMatrix();
  multMatrix(gl::poseMatrix(mk.position, mk.orientation));
  glScaled(s.x(), s.y(), s.z());
  triangles += shape(mk.type);
  glPopMatrix();
}

void MarkerDrawer::drawShapeList(const SceneMarker& mk) {
  const Eigen::Matrix4d pose = gl::poseMatrix(mk.position, mk.orientation);
  const Eigen::Vector3d& s = mk.scale;
  lit(true);
  const MarkerType t = mk.type == MarkerType::kCubeList ? MarkerType::kCube : MarkerType::kSphere;
  for (size_t i = 0; i < mk.points.size(); ++i) {
    color(pointColor(mk, i));
    glPushMatrix();
    multMatrix(pose);
    glTranslated(mk.points[i].x(), mk.points[i].y(), mk.points[i].z());
    glScaled(s.x(), s.y(), s.z());
    triangles += shape(t);
    glPopMatrix();
  }
}

void MarkerDrawer::drawArrow(const SceneMarker& mk) {
  const Eigen::Vector3d& s = mk.scale;
  lit(true);
  color(mk.color);
  if (mk.points.size() >= 2) {
    triangles +=
        gl::arrowBetween(world(mk, mk.points[0]), world(mk, mk.points[1]), s.x(), s.y(), s.z());
  } else {
    // Pose-based arrow along local +x: length scale.x, width scale.y, height scale.z.
    glPushMatrix();
    multMatrix(gl::poseMatrix(mk.position, mk.orientation));
    glScaled(s.x(), s.y(), s.z());
    triangles +=
        gl::arrowBetween(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), 0.5, 1.0, 0.23);
    glPopMatrix();
  }
}

void MarkerDrawer::drawLines(const SceneMarker& mk) {
  lit(false);
  const size_t step = mk.type == MarkerType::kLineStrip ? 1 : 2;
  for (size_t i = 0; i + 1 < mk.points.size(); i += step)
    ribbon(world(mk, mk.points[i]), world(mk, mk.points[i + 1]), pointColor(mk, i),
           pointColor(mk, i + 1), mk.scale.x());
}

void MarkerDrawer::drawPoints(const SceneMarker& mk) {
  const Eigen::Vector3d& s = mk.scale;
  lit(false);
  glBegin(GL_QUADS);
  for (size_t i = 0; i < mk.points.size(); ++i) {
    const Eigen::Vector3d c = world(mk, mk.points[i]);
    const Eigen::Vector3d dx = 0.5 * s.x() * right_, dy = 0.5 * s.y() * up_;
    color(pointColor(mk, i));
    const std::array<Eigen::Vector3d, 4> quad = {c - dx - dy, c + dx - dy, c + dx + dy,
                                                 c - dx + dy};
    for (const Eigen::Vector3d& v : quad) glVertex3d(v.x(), v.y(), v.z());
    triangles += 2;
  }
  glEnd();
}

void MarkerDrawer::drawTriangles(const SceneMarker& mk) {
  const Eigen::Vector3d& s = mk.scale;
  lit(true);
  glBegin(GL_TRIANGLES);
  for (size_t i = 0; i + 2 < mk.points.size(); i += 3) {
    std::array<Eigen::Vector3d, 3> v;
    for (int k = 0; k < 3; ++k)
      v[k] = mk.position + mk.orientation.normalized() * mk.points[i + k].cwiseProduct(s);
    Eigen::Vector3d n = (v[1] - v[0]).cross(v[2] - v[0]);
    if (n.norm() < 1e-12) continue;
    n.normalize();
    glNormal3d(n.x(), n.y(), n.z());
    for (int k = 0; k < 3; ++k) {
      color(pointColor(mk, i + k));
      glVertex3d(v[k].x(), v[k].y(), v[k].z());
    }
    ++triangles;
  }
  glEnd();
}

void MarkerDrawer::groundGrid(const GroundGrid& g) {
  if (!g.enabled || g.cell_count_x <= 0 || g.cell_count_y <= 0 || !(g.cell_size > 0)) return;
  lit(false);
  glLineWidth(static_cast<float>(std::max(1.0, g.line_width_px * ss_)));
  color(g.color);
  const double hx = 0.5 * g.cell_count_x * g.cell_size, hy = 0.5 * g.cell_count_y * g.cell_size;
  const Eigen::Vector3d& c = g.center;
  glBegin(GL_LINES);
  for (int i = 0; i <= g.cell_count_x; ++i) {
    const double x = c.x() - hx + i * g.cell_size;
    glVertex3d(x, c.y() - hy, c.z());
    glVertex3d(x, c.y() + hy, c.z());
  }
  for (int j = 0; j <= g.cell_count_y; ++j) {
    const double y = c.y() - hy + j * g.cell_size;
    glVertex3d(c.x() - hx, y, c.z());
    glVertex3d(c.x() + hx, y, c.z());
  }
  glEnd();
  glLineWidth(1.0f);
}

double MarkerDrawer::depthOf(const SceneMarker& mk) const {
  Eigen::Vector3d c = mk.position;
  if (!mk.points.empty()) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const auto& p : mk.points) sum += p;
    c = world(mk, sum / static_cast<double>(mk.points.size()));
  }
  return -(m_.view * c.homogeneous()).z();
}

int MarkerDrawer::shape(MarkerType t) {
  switch (t) {
    case MarkerType::kCube:
      return gl::unitCube();
    case MarkerType::kSphere:
      return gl::unitSphere();
    default:
      return gl::unitCylinder();
  }
}

// A camera-facing band of width w (metres) from a to b, extended by w / 2 at both ends so that
// the corners of strips close.
void MarkerDrawer::ribbon(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Rgba& ca,
                          const Rgba& cb, double w) {
  Eigen::Vector3d d = b - a;
  const double len = d.norm();
  if (len < 1e-12) return;
  d /= len;
  const Eigen::Vector3d to_eye = (m_.eye - 0.5 * (a + b)).normalized();
  Eigen::Vector3d side = d.cross(to_eye);
  if (side.norm() < 1e-9) side = d.unitOrthogonal();
  side = side.normalized() * (0.5 * w);
  const Eigen::Vector3d a2 = a - d * (0.5 * w), b2 = b + d * (0.5 * w);
  glBegin(GL_QUADS);
  color(ca);
  glVertex3d((a2 - side).x(), (a2 - side).y(), (a2 - side).z());
  glVertex3d((a2 + side).x(), (a2 + side).y(), (a2 + side).z());
  color(cb);
  glVertex3d((b2 + side).x(), (b2 + side).y(), (b2 + side).z());
  glVertex3d((b2 - side).x(), (b2 - side).y(), (b2 - side).z());
  glEnd();
  triangles += 2;
}

}  // namespace dtpp
