#pragma once
// What the physics world needs around ODE's C API: process-wide initialisation, RAII deleters,
// the collision categories and geom tags, and rotation/vector conversions. Private to dtpp_sim.

#include <ode/ode.h>

#include <Eigen/Core>

#include "dtpp/core/types.hpp"
#include "dtpp/sim/sim_types.hpp"

namespace dtpp::ode {

/// Initialises ODE once per process (closed at exit) and this thread's ODE data.
void ensureOde();
/// ODE informational messages counted so far (they are counted, not printed).
long messagesCounted();

struct WorldDeleter {
  void operator()(dxWorld* w) const { dWorldDestroy(w); }
};
struct SpaceDeleter {
  void operator()(dxSpace* s) const { dSpaceDestroy(s); }  // also destroys its geoms
};
struct JointGroupDeleter {
  void operator()(dxJointGroup* g) const { dJointGroupDestroy(g); }
};

// Collision categories: the broad phase skips pairs whose bits do not match, and collide()
// re-checks the same rules on the tags.
enum : unsigned long {
  kCatGround = 1u << 0,
  kCatStatic = 1u << 1,  // walls, obstacles, uncertain cells
  kCatHull = 1u << 2,    // robot hull: robots and obstacles
  kCatWheel = 1u << 3,   // wheels, casters, fall guards: ground only
};

enum class Owner { kGround, kWall, kObstacle, kUncertain, kRobot };
enum class Part { kNone, kHull, kHullAndGround, kWheel, kCaster, kHead };

/// What a geom is, stored as its ODE user data.
struct GeomTag {
  Owner owner = Owner::kGround;
  Part part = Part::kNone;
  AgentId robot = -1;
  Cell cell{-1, -1};
  RobotKind kind = RobotKind::kTurtlebot;
};

inline bool isHull(Part p) {
  return p == Part::kHull || p == Part::kHullAndGround;
}
inline bool touchesGround(Part p) {
  return p == Part::kHullAndGround || p == Part::kWheel || p == Part::kCaster || p == Part::kHead;
}

/// Rotation Rz(yaw) * Ry(pitch) in ODE's row-major 3x4 layout.
void yawPitchRotation(double yaw, double pitch, dMatrix3 R);
Eigen::Matrix3d rotationOf(dBodyID b);
inline Eigen::Vector3d vec(const dReal* v) {
  return {v[0], v[1], v[2]};
}

}  // namespace dtpp::ode
