// Building the ODE bodies, geoms and joints of the walls, obstacles and robots (Segway: chassis
// with hull and head, two wheels on hinges; TurtleBot: base box, two casters, two wheels).
#include <Eigen/Geometry>

#include <cmath>

#include "physics_world_impl.hpp"

namespace dtpp {

using namespace ode;  // NOLINT: the ODE helpers of this module

dGeomID PhysicsWorld::Impl::addStaticBox(double cx, double cy, double lx, double ly,
                                         const GeomTag& tag) {
  const double h = params.obstacle_height;
  dGeomID g = dCreateBox(space.get(), lx, ly, h);
  dGeomSetPosition(g, cx, cy, 0.5 * h);
  dGeomSetCategoryBits(g, kCatStatic);
  dGeomSetCollideBits(g, kCatHull);
  dGeomSetData(g, newTag(tag));
  return g;
}

dGeomID PhysicsWorld::Impl::addRobotGeom(dGeomID g, dBodyID body, const Eigen::Vector3d& offset,
                                         Robot& r, Part part) {
  dGeomSetBody(g, body);
  dGeomSetOffsetPosition(g, offset.x(), offset.y(), offset.z());
  unsigned long cat = 0, col = 0;
  switch (part) {
    case Part::kHull:
      cat = kCatHull;
      col = kCatHull | kCatStatic;
      break;
    case Part::kHullAndGround:
      cat = kCatHull;
      col = kCatHull | kCatStatic | kCatGround;
      break;
    default:
      cat = kCatWheel;
      col = kCatGround;
  }
  dGeomSetCategoryBits(g, cat);
  dGeomSetCollideBits(g, col);
  GeomTag tag;
  tag.owner = Owner::kRobot;
  tag.part = part;
  tag.robot = r.id;
  tag.kind = r.kind;
  dGeomSetData(g, newTag(tag));
  return g;
}

dBodyID PhysicsWorld::Impl::makeWheel(Robot& r, const Eigen::Vector3d& pos, double yaw, double mass,
                                      double spin_inertia, double diameter_inertia, double radius) {
  dBodyID w = dBodyCreate(world.get());
  dMass m;
  dMassSetParameters(&m, mass, 0, 0, 0, diameter_inertia, spin_inertia, diameter_inertia, 0, 0, 0);
  dBodySetMass(w, &m);
  dBodySetPosition(w, pos.x(), pos.y(), pos.z());
  dMatrix3 R;
  yawPitchRotation(yaw, 0.0, R);
  dBodySetRotation(w, R);
  addRobotGeom(dCreateSphere(space.get(), radius), w, Eigen::Vector3d::Zero(), r, Part::kWheel);
  return w;
}

dJointID PhysicsWorld::Impl::makeHinge(dBodyID wheel, dBodyID chassis,
                                       const Eigen::Vector3d& anchor, const Eigen::Vector3d& axis) {
  // body1 = wheel, body2 = chassis: the hinge rate is the wheel's spin relative to the chassis
  // and dJointAddHingeTorque(+t) drives the wheel forward with the reaction on the chassis.
  dJointID j = dJointCreateHinge(world.get(), nullptr);
  dJointAttach(j, wheel, chassis);
  dJointSetHingeAnchor(j, anchor.x(), anchor.y(), anchor.z());
  dJointSetHingeAxis(j, axis.x(), axis.y(), axis.z());
  return j;
}

void PhysicsWorld::Impl::buildSegway(Robot& r, const Eigen::Vector2d& xy, double yaw,
                                     double pitch_offset) {
  const SegwayParams& p = segway.model;
  const SegwayBodyParams& b = segway.body;
  const double psi = segway_model.equilibriumPitch() + pitch_offset;
  const Eigen::Vector3d axle(xy.x(), xy.y(), p.r);
  const Eigen::Matrix3d Rc = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                              Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitY()))
                                 .toRotationMatrix();
  const Eigen::Vector3d com_body(p.a2, 0.0, p.c2);
  r.chassis = dBodyCreate(world.get());
  dMass m;
  dMassSetParameters(&m, p.m_b, 0, 0, 0, p.A2, p.B2, p.C2, 0, 0, 0);
  dBodySetMass(r.chassis, &m);
  const Eigen::Vector3d com = axle + Rc * com_body;
  dBodySetPosition(r.chassis, com.x(), com.y(), com.z());
  dMatrix3 R;
  yawPitchRotation(yaw, psi, R);
  dBodySetRotation(r.chassis, R);
  // Hull: from hull_bottom below to hull_top above the axle, centred on the axle line.
  const double hz = 0.5 * (b.hull_top - b.hull_bottom);
  addRobotGeom(dCreateBox(space.get(), b.hull_depth, b.hull_width, b.hull_top + b.hull_bottom),
               r.chassis, Eigen::Vector3d(0, 0, hz) - com_body, r, Part::kHull);
  addRobotGeom(dCreateSphere(space.get(), b.head_radius), r.chassis,
               Eigen::Vector3d(0, 0, b.hull_top) - com_body, r, Part::kHead);
  const Eigen::Vector3d lateral(-std::sin(yaw), std::cos(yaw), 0.0);
  const Eigen::Vector3d left = axle + 0.5 * p.L * lateral, right = axle - 0.5 * p.L * lateral;
  r.wheel_left = makeWheel(r, left, yaw, p.m_w, p.J_w, b.wheel_diameter_inertia, p.r);
  r.wheel_right = makeWheel(r, right, yaw, p.m_w, p.J_w, b.wheel_diameter_inertia, p.r);
  r.hinge_left = makeHinge(r.wheel_left, r.chassis, left, lateral);
  r.hinge_right = makeHinge(r.wheel_right, r.chassis, right, lateral);
  r.mpc = std::make_unique<SegwayMpc>(segway_model, segway.mpc);
  r.control_period_steps = segway_period_steps;
}

void PhysicsWorld::Impl::buildTurtlebot(Robot& r, const Eigen::Vector2d& xy, double yaw) {
  const TurtlebotParams& p = turtlebot.platform;
  const Eigen::Vector3d axle(xy.x(), xy.y(), p.wheel_radius);
  const Eigen::Matrix3d Ry = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const double box_centre_z = 0.5 * (p.ground_clearance + p.base_height);  // above the ground
  const Eigen::Vector3d com_body(p.com_offset, 0.0, box_centre_z - p.wheel_radius);
  r.chassis = dBodyCreate(world.get());
  dMass m;
  const double base_height = p.base_height - p.ground_clearance;
  dMassSetBoxTotal(&m, p.mass - 2.0 * p.wheel_mass, p.base_length, p.base_width, base_height);
  dBodySetMass(r.chassis, &m);
  const Eigen::Vector3d com = axle + Ry * com_body;
  dBodySetPosition(r.chassis, com.x(), com.y(), com.z());
  dMatrix3 R;
  yawPitchRotation(yaw, 0.0, R);
  dBodySetRotation(r.chassis, R);
  addRobotGeom(dCreateBox(space.get(), p.base_length, p.base_width, base_height), r.chassis,
               Eigen::Vector3d(-p.com_offset, 0, 0), r, Part::kHullAndGround);
  // Casters: frictionless spheres under the base; the rear one rests on the ground, the front
  // one has a small gap so that the base is a statically determinate tripod.
  const double rc = p.ground_clearance;
  addRobotGeom(dCreateSphere(space.get(), rc), r.chassis,
               Eigen::Vector3d(-p.caster_offset - p.com_offset, 0, rc - box_centre_z), r,
               Part::kCaster);
  addRobotGeom(dCreateSphere(space.get(), rc), r.chassis,
               Eigen::Vector3d(p.caster_offset - p.com_offset, 0, rc + p.caster_gap - box_centre_z),
               r, Part::kCaster);
  const Eigen::Vector3d lateral(-std::sin(yaw), std::cos(yaw), 0.0);
  const Eigen::Vector3d left = axle + 0.5 * p.wheel_separation * lateral;
  const Eigen::Vector3d right = axle - 0.5 * p.wheel_separation * lateral;
  const double mr2 = p.wheel_mass * p.wheel_radius * p.wheel_radius;
  r.wheel_left = makeWheel(r, left, yaw, p.wheel_mass, 0.5 * mr2, 0.25 * mr2, p.wheel_radius);
  r.wheel_right = makeWheel(r, right, yaw, p.wheel_mass, 0.5 * mr2, 0.25 * mr2, p.wheel_radius);
  r.hinge_left = makeHinge(r.wheel_left, r.chassis, left, lateral);
  r.hinge_right = makeHinge(r.wheel_right, r.chassis, right, lateral);
  for (dJointID j : {r.hinge_left, r.hinge_right}) {
    dJointSetHingeParam(j, dParamFMax, p.wheel_max_torque);
    dJointSetHingeParam(j, dParamVel, 0.0);
  }
  r.pid = std::make_unique<TurtlebotPid>(p, turtlebot.pid);
  r.control_period_steps = turtlebot_period_steps;
}

}  // namespace dtpp
