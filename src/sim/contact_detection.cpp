// Narrow-phase collision: which geom pairs touch, the ODE contact joints they get, and the
// contact events (robot-robot, robot-obstacle, hull-ground) kept once per pair per step.
#include <algorithm>

#include "physics_world_impl.hpp"

namespace dtpp {

using namespace ode;  // NOLINT: the ODE helpers of this module

void PhysicsWorld::Impl::nearCallback(void* data, dGeomID a, dGeomID b) {
  static_cast<Impl*>(data)->collide(a, b);
}

void PhysicsWorld::Impl::collide(dGeomID ga, dGeomID gb) {
  const GeomTag* ta = static_cast<const GeomTag*>(dGeomGetData(ga));
  const GeomTag* tb = static_cast<const GeomTag*>(dGeomGetData(gb));
  if (!ta || !tb) return;
  if (ta->owner != Owner::kRobot) {
    std::swap(ta, tb);
    std::swap(ga, gb);
  }
  if (ta->owner != Owner::kRobot) return;  // static-static
  ContactKind kind;
  double mu = params.obstacle_friction;
  if (tb->owner == Owner::kRobot) {
    if (ta->robot == tb->robot || !isHull(ta->part) || !isHull(tb->part)) return;
    kind = ContactKind::kRobotRobot;
  } else if (tb->owner == Owner::kGround) {
    if (!touchesGround(ta->part)) return;
    kind = ContactKind::kRobotGround;
    if (ta->part == Part::kWheel) {
      mu = ta->kind == RobotKind::kSegway ? segway.body.wheel_friction
                                          : turtlebot.platform.wheel_friction;
    } else if (ta->part == Part::kCaster) {
      mu = 0.0;
    }
  } else {
    if (!isHull(ta->part)) return;
    kind = ContactKind::kRobotObstacle;
  }
  const int max_c = std::max(1, params.max_contacts_per_pair);
  dContact contacts[16];
  const int n = dCollide(ga, gb, std::min(max_c, 16), &contacts[0].geom, sizeof(dContact));
  if (n <= 0) return;
  dBodyID ba = dGeomGetBody(ga), bb = dGeomGetBody(gb);
  double depth = 0.0;
  for (int i = 0; i < n; ++i) {
    dContact& c = contacts[i];
    c.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
    c.surface.mu = mu;
    c.surface.soft_erp = params.contact_erp;
    c.surface.soft_cfm = params.contact_cfm;
    dJointID j = dJointCreateContact(world.get(), contact_group.get(), &c);
    dJointAttach(j, ba, bb);
    depth = std::max(depth, static_cast<double>(c.geom.depth));
  }
  // Wheel and caster contacts with the ground are how robots stand, not events.
  if (kind == ContactKind::kRobotGround &&
      (ta->part == Part::kWheel || ta->part == Part::kCaster)) {
    return;
  }
  Contact ev;
  ev.kind = kind;
  ev.robot_a = ta->robot;
  if (kind == ContactKind::kRobotRobot) {
    ev.robot_a = std::min(ta->robot, tb->robot);
    ev.robot_b = std::max(ta->robot, tb->robot);
  }
  if (kind == ContactKind::kRobotObstacle) {
    ev.obstacle_cell = tb->cell;
    ev.uncertain_cell = tb->owner == Owner::kUncertain;
  }
  ev.position = vec(contacts[0].geom.pos);
  ev.depth = depth;
  const PairKey key{static_cast<int>(kind), ev.robot_a, ev.robot_b, ev.obstacle_cell.x,
                    ev.obstacle_cell.y};
  auto it = step_contacts.find(key);
  if (it == step_contacts.end()) {
    step_contacts.emplace(key, ev);
  } else if (depth > it->second.depth) {
    it->second.depth = depth;
    it->second.position = ev.position;
  }
}

}  // namespace dtpp
