#pragma once
// Unit primitives drawn in the current GL modelview (lit, with normals). Each returns the number
// of triangles it emitted. Private to dtpp_render; the caller has a current OSMesa context.

// clang-format off
#include <GL/gl.h>
// clang-format on

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "dtpp/render/color.hpp"

namespace dtpp::gl {

void color(const Rgba& c);
/// Cube of side 1 centred at the origin.
int unitCube();
/// Cylinder of diameter 1 and height 1 about z, centred at the origin.
int unitCylinder();
/// Sphere of diameter 1 centred at the origin.
int unitSphere();
/// Cone with base diameter 1 at z = 0 and apex at z = 1.
int unitCone();
void multMatrix(const Eigen::Matrix4d& m);
Eigen::Matrix4d poseMatrix(const Eigen::Vector3d& p, const Eigen::Quaterniond& q);
/// Rotation taking +z to `dir`.
Eigen::Matrix3d alignZ(const Eigen::Vector3d& dir);
/// An arrow from a to b: shaft diameter, head diameter and head length in metres.
int arrowBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double shaft_d, double head_d,
                 double head_len);

}  // namespace dtpp::gl
