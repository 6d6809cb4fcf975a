// Lit unit primitives and arrows in the current GL modelview, with normals.
#include "gl_primitives.hpp"

#include <cmath>

namespace dtpp::gl {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr int kCircleSegments = 40;
}  // namespace

void color(const Rgba& c) {
  glColor4f(c.r, c.g, c.b, c.a);
}

int unitCube() {
  static const float n[6][3] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
  static const float v[6][4][3] = {
      {{.5f, -.5f, -.5f}, {.5f, .5f, -.5f}, {.5f, .5f, .5f}, {.5f, -.5f, .5f}},
      {{-.5f, -.5f, -.5f}, {-.5f, -.5f, .5f}, {-.5f, .5f, .5f}, {-.5f, .5f, -.5f}},
      {{-.5f, .5f, -.5f}, {-.5f, .5f, .5f}, {.5f, .5f, .5f}, {.5f, .5f, -.5f}},
      {{-.5f, -.5f, -.5f}, {.5f, -.5f, -.5f}, {.5f, -.5f, .5f}, {-.5f, -.5f, .5f}},
      {{-.5f, -.5f, .5f}, {.5f, -.5f, .5f}, {.5f, .5f, .5f}, {-.5f, .5f, .5f}},
      {{-.5f, -.5f, -.5f}, {-.5f, .5f, -.5f}, {.5f, .5f, -.5f}, {.5f, -.5f, -.5f}}};
  glBegin(GL_QUADS);
  for (int f = 0; f < 6; ++f) {
    glNormal3fv(n[f]);
    for (int k = 0; k < 4; ++k) glVertex3fv(v[f][k]);
  }
  glEnd();
  return 12;
}

// Cylinder of diameter 1 and height 1 about z, centred at the origin.
int unitCylinder() {
  glBegin(GL_QUAD_STRIP);
  for (int i = 0; i <= kCircleSegments; ++i) {
    const double a = 2.0 * kPi * i / kCircleSegments;
    const double c = std::cos(a), s = std::sin(a);
    glNormal3d(c, s, 0);
    glVertex3d(0.5 * c, 0.5 * s, 0.5);
    glVertex3d(0.5 * c, 0.5 * s, -0.5);
  }
  glEnd();
  for (int side = -1; side <= 1; side += 2) {
    glBegin(GL_TRIANGLE_FAN);
    glNormal3d(0, 0, side);
    glVertex3d(0, 0, 0.5 * side);
    for (int i = 0; i <= kCircleSegments; ++i) {
      const double a = 2.0 * kPi * (side > 0 ? i : kCircleSegments - i) / kCircleSegments;
      glVertex3d(0.5 * std::cos(a), 0.5 * std::sin(a), 0.5 * side);
    }
    glEnd();
  }
  return 4 * kCircleSegments;
}

// Sphere of diameter 1.
int unitSphere() {
  const int stacks = 14, slices = 28;
  for (int i = 0; i < stacks; ++i) {
    const double p0 = kPi * (-0.5 + static_cast<double>(i) / stacks);
    const double p1 = kPi * (-0.5 + static_cast<double>(i + 1) / stacks);
    glBegin(GL_QUAD_STRIP);
    for (int j = 0; j <= slices; ++j) {
      const double a = 2.0 * kPi * j / slices;
      for (double p : {p1, p0}) {
        const double x = std::cos(p) * std::cos(a), y = std::cos(p) * std::sin(a), z = std::sin(p);
        glNormal3d(x, y, z);
        glVertex3d(0.5 * x, 0.5 * y, 0.5 * z);
      }
    }
    glEnd();
  }
  return 2 * stacks * slices;
}

// Cone with base diameter 1 at z = 0 and apex at z = 1.
int unitCone() {
  glBegin(GL_TRIANGLES);
  const double slope = 0.5;  // radius / height
  for (int i = 0; i < kCircleSegments; ++i) {
    const double a0 = 2.0 * kPi * i / kCircleSegments, a1 = 2.0 * kPi * (i + 1) / kCircleSegments;
    const double am = 0.5 * (a0 + a1);
    glNormal3d(std::cos(am), std::sin(am), slope);
    glVertex3d(0, 0, 1);
    glNormal3d(std::cos(a0), std::sin(a0), slope);
    glVertex3d(0.5 * std::cos(a0), 0.5 * std::sin(a0), 0);
    glNormal3d(std::cos(a1), std::sin(a1), slope);
    glVertex3d(0.5 * std::cos(a1), 0.5 * std::sin(a1), 0);
  }
  glEnd();
  glBegin(GL_TRIANGLE_FAN);
  glNormal3d(0, 0, -1);
  glVertex3d(0, 0, 0);
  for (int i = kCircleSegments; i >= 0; --i) {
    const double a = 2.0 * kPi * i / kCircleSegments;
    glVertex3d(0.5 * std::cos(a), 0.5 * std::sin(a), 0);
  }
  glEnd();
  return 2 * kCircleSegments;
}

void multMatrix(const Eigen::Matrix4d& m) {
  glMultMatrixd(m.data());
}

Eigen::Matrix4d poseMatrix(const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 3>(0, 0) = q.normalized().toRotationMatrix();
  m.block<3, 1>(0, 3) = p;
  return m;
}

// Rotation taking +z onto `dir` (unit).
Eigen::Matrix3d alignZ(const Eigen::Vector3d& dir) {
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), dir).toRotationMatrix();
}

// Arrow from a to b, drawn in world coordinates (current modelview = view).
int arrowBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double shaft_d, double head_d,
                 double head_len) {
  const Eigen::Vector3d d = b - a;
  const double len = d.norm();
  if (len < 1e-9) return 0;
  const Eigen::Vector3d dir = d / len;
  head_len = std::min(head_len > 0 ? head_len : 0.23 * len, len);
  const double shaft_len = len - head_len;
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<3, 3>(0, 0) = alignZ(dir);
  int tris = 0;
  if (shaft_len > 1e-9) {
    m.block<3, 1>(0, 3) = a + 0.5 * shaft_len * dir;
    glPushMatrix();
    multMatrix(m);
    glScaled(shaft_d, shaft_d, shaft_len);
    tris += unitCylinder();
    glPopMatrix();
  }
  m.block<3, 1>(0, 3) = a + shaft_len * dir;
  glPushMatrix();
  multMatrix(m);
  glScaled(head_d, head_d, head_len);
  tris += unitCone();
  glPopMatrix();
  return tris;
}

}  // namespace dtpp::gl
