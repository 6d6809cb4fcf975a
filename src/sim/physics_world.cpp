#include "dtpp/sim/physics_world.hpp"

#include <ode/ode.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdarg>
#include <deque>
#include <map>
#include <stdexcept>
#include <string>
#include <tuple>

#include "dtpp/sim/turtlebot_pid.hpp"

namespace dtpp {

const char* contactKindName(ContactKind kind) {
  switch (kind) {
    case ContactKind::kRobotRobot:
      return "robot_robot";
    case ContactKind::kRobotObstacle:
      return "robot_obstacle";
    case ContactKind::kRobotGround:
      return "robot_ground";
  }
  return "?";
}

namespace {

// ODE's informational messages (e.g. "LCP internal error" when two boxes are pushed into each
// other, which ODE recovers from) would go to stderr; library code does not print, so they are
// only counted. ODE's debug and error handlers (fatal) are left as they are.
std::atomic<long> g_ode_messages{0};
void countOdeMessage(int, const char*, va_list) {
  ++g_ode_messages;
}

// ODE is initialised once per process and closed at exit.
struct OdeLibrary {
  OdeLibrary() {
    dInitODE2(0);
    dSetMessageHandler(&countOdeMessage);
  }
  ~OdeLibrary() { dCloseODE(); }
};
void ensureOde() {
  static OdeLibrary lib;
  dAllocateODEDataForThread(dAllocateMaskAll);
}

// RAII around ODE's C handles.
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

struct GeomTag {
  Owner owner = Owner::kGround;
  Part part = Part::kNone;
  AgentId robot = -1;
  Cell cell{-1, -1};
  RobotKind kind = RobotKind::kTurtlebot;
};

bool isHull(Part p) {
  return p == Part::kHull || p == Part::kHullAndGround;
}
bool touchesGround(Part p) {
  return p == Part::kHullAndGround || p == Part::kWheel || p == Part::kCaster || p == Part::kHead;
}

// Rotation Rz(yaw) * Ry(pitch) in ODE's row-major 3x4 layout.
void yawPitchRotation(double yaw, double pitch, dMatrix3 R) {
  const double cy = std::cos(yaw), sy = std::sin(yaw), cp = std::cos(pitch), sp = std::sin(pitch);
  const double m[3][3] = {{cy * cp, -sy, cy * sp}, {sy * cp, cy, sy * sp}, {-sp, 0.0, cp}};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) R[4 * i + j] = m[i][j];
    R[4 * i + 3] = 0.0;
  }
}

Eigen::Matrix3d rotationOf(dBodyID b) {
  const dReal* R = dBodyGetRotation(b);
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = R[4 * i + j];
  return m;
}
Eigen::Vector3d vec(const dReal* v) {
  return {v[0], v[1], v[2]};
}

using PairKey = std::tuple<int, AgentId, AgentId, int, int>;  // kind, a, b, cell.x, cell.y

}  // namespace

struct PhysicsWorld::Impl {
  struct Robot {
    RobotKind kind = RobotKind::kTurtlebot;
    AgentId id = 0;
    dBodyID chassis = nullptr, wheel_left = nullptr, wheel_right = nullptr;
    dJointID hinge_left = nullptr, hinge_right = nullptr;
    RobotCommand command;
    std::unique_ptr<SegwayMpc> mpc;
    std::unique_ptr<TurtlebotPid> pid;
    SegwayModel::Input u = SegwayModel::Input::Zero();  // Segway wheel commands held
    WheelRates wheel_cmd;                               // Turtlebot wheel rates held
    bool override_twist = false;
    Eigen::Vector2d override_vw = Eigen::Vector2d::Zero();
    bool override_input = false;
    SegwayModel::Input override_u = SegwayModel::Input::Zero();
    long control_period_steps = 1;
    MpcStepResult last_mpc;
    RobotStats stats;
  };

  GridDescription grid;
  PhysicsWorldParams params;
  SegwayConfig segway;
  TurtlebotConfig turtlebot;
  SegwayModel segway_model;
  long segway_period_steps = 1, turtlebot_period_steps = 1;

  // Declaration order = reverse destruction order: contacts, then space (geoms), then world.
  std::unique_ptr<dxWorld, WorldDeleter> world;
  std::unique_ptr<dxSpace, SpaceDeleter> space;
  std::unique_ptr<dxJointGroup, JointGroupDeleter> contact_group;
  std::deque<GeomTag> tags;                                // stable addresses for dGeomSetData
  std::map<std::pair<int, int>, dGeomID> obstacle_geoms;   // known obstacles
  std::map<std::pair<int, int>, dGeomID> uncertain_geoms;  // uncertain cells
  std::map<std::pair<int, int>, bool> uncertain_state;
  std::map<AgentId, std::unique_ptr<Robot>> robots;
  long steps = 0;

  std::map<PairKey, Contact> step_contacts;  // filled by the collision callback
  std::vector<Contact> last_contacts;
  std::map<PairKey, bool> previous_pairs;
  std::vector<Contact> onsets;
  long onset_counts[3] = {0, 0, 0};

  Impl(const GridDescription& g, const PhysicsWorldParams& p, const SegwayConfig& s,
       const TurtlebotConfig& t)
      : grid(g), params(p), segway(s), turtlebot(t), segway_model(s.model) {}

  double now() const { return steps * params.dt; }

  GeomTag* newTag(const GeomTag& t) {
    tags.push_back(t);
    return &tags.back();
  }

  dGeomID addStaticBox(double cx, double cy, double lx, double ly, const GeomTag& tag) {
    const double h = params.obstacle_height;
    dGeomID g = dCreateBox(space.get(), lx, ly, h);
    dGeomSetPosition(g, cx, cy, 0.5 * h);
    dGeomSetCategoryBits(g, kCatStatic);
    dGeomSetCollideBits(g, kCatHull);
    dGeomSetData(g, newTag(tag));
    return g;
  }

  dGeomID addRobotGeom(dGeomID g, dBodyID body, const Eigen::Vector3d& offset, Robot& r,
                       Part part) {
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

  dBodyID makeWheel(Robot& r, const Eigen::Vector3d& pos, double yaw, double mass,
                    double spin_inertia, double diameter_inertia, double radius) {
    dBodyID w = dBodyCreate(world.get());
    dMass m;
    dMassSetParameters(&m, mass, 0, 0, 0, diameter_inertia, spin_inertia, diameter_inertia, 0, 0,
                       0);
    dBodySetMass(w, &m);
    dBodySetPosition(w, pos.x(), pos.y(), pos.z());
    dMatrix3 R;
    yawPitchRotation(yaw, 0.0, R);
    dBodySetRotation(w, R);
    addRobotGeom(dCreateSphere(space.get(), radius), w, Eigen::Vector3d::Zero(), r, Part::kWheel);
    return w;
  }

  dJointID makeHinge(dBodyID wheel, dBodyID chassis, const Eigen::Vector3d& anchor,
                     const Eigen::Vector3d& axis) {
    // body1 = wheel, body2 = chassis: the hinge rate is the wheel's spin relative to the chassis
    // and dJointAddHingeTorque(+t) drives the wheel forward with the reaction on the chassis.
    dJointID j = dJointCreateHinge(world.get(), nullptr);
    dJointAttach(j, wheel, chassis);
    dJointSetHingeAnchor(j, anchor.x(), anchor.y(), anchor.z());
    dJointSetHingeAxis(j, axis.x(), axis.y(), axis.z());
    return j;
  }

  void buildSegway(Robot& r, const Eigen::Vector2d& xy, double yaw, double pitch_offset) {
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

  void buildTurtlebot(Robot& r, const Eigen::Vector2d& xy, double yaw) {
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
    addRobotGeom(
        dCreateSphere(space.get(), rc), r.chassis,
        Eigen::Vector3d(p.caster_offset - p.com_offset, 0, rc + p.caster_gap - box_centre_z), r,
        Part::kCaster);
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

  Robot& robot(AgentId id) const {
    auto it = robots.find(id);
    if (it == robots.end())
      throw std::out_of_range("PhysicsWorld: unknown robot id " + std::to_string(id));
    return *it->second;
  }

  Eigen::Vector3d axleMidpoint(const Robot& r) const {
    return 0.5 * (vec(dBodyGetPosition(r.wheel_left)) + vec(dBodyGetPosition(r.wheel_right)));
  }
  Eigen::Vector3d axleVelocity(const Robot& r) const {
    return 0.5 * (vec(dBodyGetLinearVel(r.wheel_left)) + vec(dBodyGetLinearVel(r.wheel_right)));
  }

  SegwayModel::State measureSegway(const Robot& r) const {
    using M = SegwayModel;
    const Eigen::Matrix3d R = rotationOf(r.chassis);
    const double yaw = std::atan2(R(1, 0), R(0, 0));
    const double pitch = std::atan2(-R(2, 0), std::hypot(R(0, 0), R(1, 0)));
    const Eigen::Vector3d w = vec(dBodyGetAngularVel(r.chassis));
    const Eigen::Vector3d p = axleMidpoint(r), v = axleVelocity(r);
    M::State x;
    x[M::kX] = p.x();
    x[M::kY] = p.y();
    x[M::kTheta] = yaw;
    x[M::kV] = v.x() * std::cos(yaw) + v.y() * std::sin(yaw);
    x[M::kThetaDot] = w.z();
    x[M::kPsi] = pitch;
    x[M::kPsiDot] = -w.x() * std::sin(yaw) + w.y() * std::cos(yaw);
    return x;
  }

  void runController(Robot& r) {
    ++r.stats.control_steps;
    if (r.kind == RobotKind::kSegway) {
      const double lim = segway.body.motor_input_limit;
      if (r.override_input) {
        for (int i = 0; i < 2; ++i) r.u[i] = std::clamp(r.override_u[i], -lim, lim);
        return;
      }
      r.last_mpc = r.mpc->step(measureSegway(r));
      for (int i = 0; i < 2; ++i) r.u[i] = std::clamp(r.last_mpc.u[i], -lim, lim);
      RobotStats& s = r.stats;
      if (r.last_mpc.status == MpcStatus::kSolved) ++s.mpc_solved;
      if (r.last_mpc.status == MpcStatus::kShiftedPlan) ++s.mpc_shifted_plan;
      if (r.last_mpc.status == MpcStatus::kBalance) ++s.mpc_balance;
      s.mpc_max_qp_iterations = std::max(s.mpc_max_qp_iterations, r.last_mpc.qp_iterations);
      s.mpc_max_solve_seconds = std::max(s.mpc_max_solve_seconds, r.last_mpc.solve_seconds);
      s.mpc_total_solve_seconds += r.last_mpc.solve_seconds;
    } else {
      const Eigen::Matrix3d R = rotationOf(r.chassis);
      const Eigen::Vector3d p = axleMidpoint(r);
      const Eigen::Vector3d pose(p.x(), p.y(), std::atan2(R(1, 0), R(0, 0)));
      const Eigen::Vector2d vw =
          r.override_twist ? saturateTwist(turtlebot.platform, r.override_vw.x(), r.override_vw.y())
                           : r.pid->step(pose);
      r.wheel_cmd = wheelRatesFromTwist(turtlebot.platform, vw.x(), vw.y());
      dJointSetHingeParam(r.hinge_left, dParamVel, r.wheel_cmd.left);
      dJointSetHingeParam(r.hinge_right, dParamVel, r.wheel_cmd.right);
    }
  }

  void applySegwayTorques(Robot& r) {
    // Motor torque K u_i minus the joint friction F of the reduced model, with F computed from
    // the mean wheel spin relative to the body, (v - r psi_dot) / r, exactly as in the model.
    const SegwayParams& p = segway.model;
    const double rel =
        0.5 * (dJointGetHingeAngleRate(r.hinge_left) + dJointGetHingeAngleRate(r.hinge_right));
    const double slip = p.r * rel;
    const double F =
        p.friction_coulomb * std::tanh(slip / p.friction_eps) + p.friction_viscous * slip;
    dJointAddHingeTorque(r.hinge_left, p.K * r.u[0] - F);
    dJointAddHingeTorque(r.hinge_right, p.K * r.u[1] - F);
  }

  static void nearCallback(void* data, dGeomID a, dGeomID b) {
    static_cast<Impl*>(data)->collide(a, b);
  }

  void collide(dGeomID ga, dGeomID gb) {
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

  void step() {
    for (auto& [id, r] : robots) {
      if (steps % r->control_period_steps == 0) runController(*r);
    }
    for (auto& [id, r] : robots) {
      if (r->kind == RobotKind::kSegway) applySegwayTorques(*r);
    }
    step_contacts.clear();
    dSpaceCollide(space.get(), this, &Impl::nearCallback);
    if (params.quick_step) {
      dWorldQuickStep(world.get(), params.dt);
    } else {
      dWorldStep(world.get(), params.dt);
    }
    dJointGroupEmpty(contact_group.get());
    ++steps;

    last_contacts.clear();
    std::map<PairKey, bool> pairs;
    for (auto& [key, c] : step_contacts) {
      c.time = now();
      last_contacts.push_back(c);
      pairs[key] = true;
      if (!previous_pairs.count(key)) {
        onsets.push_back(c);
        ++onset_counts[static_cast<int>(c.kind)];
      }
    }
    previous_pairs.swap(pairs);

    for (auto& [id, r] : robots) {
      const Eigen::Vector2d p = axleMidpoint(*r).head<2>();
      r->stats.max_state_box_violation =
          std::max(r->stats.max_state_box_violation, r->command.state_box.violation(p));
      if (r->kind == RobotKind::kSegway) {
        const double pitch = measureSegway(*r)[SegwayModel::kPsi];
        if (std::abs(pitch - segway_model.equilibriumPitch()) > segway.body.fall_pitch) {
          r->stats.ever_fallen = true;
        }
      }
    }
  }
};

namespace {
long periodSteps(double period, double dt, const char* what) {
  const double ratio = period / dt;
  const long n = std::lround(ratio);
  if (n < 1 || std::abs(ratio - n) > 1e-6 * std::max(1.0, ratio)) {
    throw std::invalid_argument(std::string("PhysicsWorld: ") + what + " (" +
                                std::to_string(period) + " s) is not a multiple of dt (" +
                                std::to_string(dt) + " s)");
  }
  return n;
}
}  // namespace

PhysicsWorld::PhysicsWorld(const GridDescription& grid, const PhysicsWorldParams& params,
                           const SegwayConfig& segway, const TurtlebotConfig& turtlebot)
    : impl_(std::make_unique<Impl>(grid, params, segway, turtlebot)) {
  if (grid.width <= 0 || grid.height <= 0) throw std::invalid_argument("PhysicsWorld: empty grid");
  if (!(grid.cell_size > 0.0)) throw std::invalid_argument("PhysicsWorld: cell_size must be > 0");
  if (!(params.dt > 0.0)) throw std::invalid_argument("PhysicsWorld: dt must be > 0");
  if (grid.uncertain_blocked.size() != grid.uncertain.size()) {
    throw std::invalid_argument("PhysicsWorld: uncertain_blocked must match uncertain");
  }
  auto inside = [&](const Cell& c) {
    return c.x >= 0 && c.y >= 0 && c.x < grid.width && c.y < grid.height;
  };
  Impl& m = *impl_;
  m.segway_period_steps = periodSteps(segway.mpc.dt, params.dt, "the Segway MPC period");
  m.turtlebot_period_steps =
      periodSteps(turtlebot.pid.control_period, params.dt, "the turtlebot PID period");
  ensureOde();
  m.world.reset(dWorldCreate());
  m.space.reset(dHashSpaceCreate(nullptr));
  m.contact_group.reset(dJointGroupCreate(0));
  dWorldSetGravity(m.world.get(), 0, 0, -params.gravity);
  dWorldSetContactSurfaceLayer(m.world.get(), 1e-4);
  dWorldSetAutoDisableFlag(m.world.get(), 0);

  dGeomID ground = dCreatePlane(m.space.get(), 0, 0, 1, 0);
  dGeomSetCategoryBits(ground, kCatGround);
  dGeomSetCollideBits(ground, kCatWheel | kCatHull);
  GeomTag gt;
  gt.owner = Owner::kGround;
  dGeomSetData(ground, m.newTag(gt));

  const double c = grid.cell_size, W = grid.width * c, H = grid.height * c;
  const double t = params.wall_thickness;
  GeomTag wall;
  wall.owner = Owner::kWall;
  m.addStaticBox(0.5 * W, -0.5 * t, W + 2 * t, t, wall);
  m.addStaticBox(0.5 * W, H + 0.5 * t, W + 2 * t, t, wall);
  m.addStaticBox(-0.5 * t, 0.5 * H, t, H, wall);
  m.addStaticBox(W + 0.5 * t, 0.5 * H, t, H, wall);
  for (const Cell& cell : grid.obstacles) {
    if (!inside(cell)) throw std::invalid_argument("PhysicsWorld: obstacle outside the grid");
    GeomTag tag;
    tag.owner = Owner::kObstacle;
    tag.cell = cell;
    const Eigen::Vector2d ctr = cellCentre(cell, c);
    m.obstacle_geoms[{cell.x, cell.y}] = m.addStaticBox(ctr.x(), ctr.y(), c, c, tag);
  }
  for (size_t i = 0; i < grid.uncertain.size(); ++i) {
    const Cell& cell = grid.uncertain[i];
    if (!inside(cell)) throw std::invalid_argument("PhysicsWorld: uncertain cell outside the grid");
    if (m.obstacle_geoms.count({cell.x, cell.y})) {
      throw std::invalid_argument("PhysicsWorld: a cell is both an obstacle and uncertain");
    }
    GeomTag tag;
    tag.owner = Owner::kUncertain;
    tag.cell = cell;
    const Eigen::Vector2d ctr = cellCentre(cell, c);
    dGeomID g = m.addStaticBox(ctr.x(), ctr.y(), c, c, tag);
    m.uncertain_geoms[{cell.x, cell.y}] = g;
    m.uncertain_state[{cell.x, cell.y}] = grid.uncertain_blocked[i];
    if (grid.uncertain_blocked[i]) {
      dGeomEnable(g);
    } else {
      dGeomDisable(g);
    }
  }
}

PhysicsWorld::~PhysicsWorld() = default;

void PhysicsWorld::addRobot(RobotKind kind, AgentId id, const Cell& cell, double yaw,
                            double pitch_offset) {
  Impl& m = *impl_;
  if (m.robots.count(id))
    throw std::invalid_argument("PhysicsWorld: duplicate robot id " + std::to_string(id));
  if (cell.x < 0 || cell.y < 0 || cell.x >= m.grid.width || cell.y >= m.grid.height) {
    throw std::invalid_argument("PhysicsWorld: robot cell outside the grid");
  }
  if (m.obstacle_geoms.count({cell.x, cell.y})) {
    throw std::invalid_argument("PhysicsWorld: robot placed on a known obstacle");
  }
  auto r = std::make_unique<Impl::Robot>();
  r->kind = kind;
  r->id = id;
  const Eigen::Vector2d xy = cellCentre(cell, m.grid.cell_size);
  if (kind == RobotKind::kSegway) {
    m.buildSegway(*r, xy, yaw, pitch_offset);
  } else {
    m.buildTurtlebot(*r, xy, yaw);
  }
  RobotCommand hold = RobotCommand::forMove(cell, cell, xy, m.grid.cell_size, -1);
  r->command = hold;
  if (r->mpc) r->mpc->setCommand(hold);
  if (r->pid) r->pid->setCommand(hold);
  m.robots.emplace(id, std::move(r));
}

void PhysicsWorld::setCommand(AgentId id, const RobotCommand& command) {
  Impl::Robot& r = impl_->robot(id);
  r.command = command;
  if (r.mpc) r.mpc->setCommand(command);
  if (r.pid) r.pid->setCommand(command);
}

const RobotCommand& PhysicsWorld::command(AgentId id) const {
  return impl_->robot(id).command;
}

void PhysicsWorld::setUncertainBlocked(const Cell& cell, bool blocked) {
  auto it = impl_->uncertain_geoms.find({cell.x, cell.y});
  if (it == impl_->uncertain_geoms.end()) {
    throw std::invalid_argument("PhysicsWorld: [" + std::to_string(cell.x) + ", " +
                                std::to_string(cell.y) + "] is not an uncertain cell");
  }
  impl_->uncertain_state[{cell.x, cell.y}] = blocked;
  if (blocked) {
    dGeomEnable(it->second);
  } else {
    dGeomDisable(it->second);
  }
}

bool PhysicsWorld::uncertainBlocked(const Cell& cell) const {
  auto it = impl_->uncertain_state.find({cell.x, cell.y});
  if (it == impl_->uncertain_state.end()) {
    throw std::invalid_argument("PhysicsWorld: not an uncertain cell");
  }
  return it->second;
}

bool PhysicsWorld::obstaclePresent(const Cell& cell) const {
  if (impl_->obstacle_geoms.count({cell.x, cell.y})) return true;
  auto it = impl_->uncertain_geoms.find({cell.x, cell.y});
  return it != impl_->uncertain_geoms.end() && dGeomIsEnabled(it->second);
}

void PhysicsWorld::step() {
  impl_->step();
}

void PhysicsWorld::advance(double seconds) {
  const long n = std::lround(seconds / impl_->params.dt);
  for (long i = 0; i < n; ++i) impl_->step();
}

double PhysicsWorld::time() const {
  return impl_->now();
}
long PhysicsWorld::stepCount() const {
  return impl_->steps;
}
double PhysicsWorld::dt() const {
  return impl_->params.dt;
}

std::vector<AgentId> PhysicsWorld::robotIds() const {
  std::vector<AgentId> ids;
  for (const auto& kv : impl_->robots) ids.push_back(kv.first);
  return ids;
}

RobotState PhysicsWorld::robotState(AgentId id) const {
  const Impl& m = *impl_;
  const Impl::Robot& r = m.robot(id);
  RobotState s;
  s.id = id;
  s.kind = r.kind;
  s.position = m.axleMidpoint(r);
  const dReal* q = dBodyGetQuaternion(r.chassis);
  s.orientation_wxyz = Eigen::Vector4d(q[0], q[1], q[2], q[3]);
  const Eigen::Matrix3d R = rotationOf(r.chassis);
  const Eigen::Vector3d v = m.axleVelocity(r), w = vec(dBodyGetAngularVel(r.chassis));
  s.linear_velocity_body = R.transpose() * v;
  s.angular_velocity_body = R.transpose() * w;
  s.yaw = std::atan2(R(1, 0), R(0, 0));
  s.pitch = std::atan2(-R(2, 0), std::hypot(R(0, 0), R(1, 0)));
  s.forward_speed = v.x() * std::cos(s.yaw) + v.y() * std::sin(s.yaw);
  s.yaw_rate = w.z();
  s.pitch_rate = -w.x() * std::sin(s.yaw) + w.y() * std::cos(s.yaw);
  const Eigen::Vector2d p = s.position.head<2>();
  s.in_terminal_box = r.command.terminal_box.contains(p);
  s.in_state_box = r.command.state_box.contains(p);
  s.fallen = r.kind == RobotKind::kSegway &&
             std::abs(s.pitch - m.segway_model.equilibriumPitch()) > m.segway.body.fall_pitch;
  return s;
}

const RobotStats& PhysicsWorld::robotStats(AgentId id) const {
  return impl_->robot(id).stats;
}

SegwayModel::State PhysicsWorld::segwayState(AgentId id) const {
  const Impl::Robot& r = impl_->robot(id);
  if (r.kind != RobotKind::kSegway) throw std::invalid_argument("PhysicsWorld: not a Segway");
  return impl_->measureSegway(r);
}

const MpcStepResult& PhysicsWorld::lastMpcResult(AgentId id) const {
  const Impl::Robot& r = impl_->robot(id);
  if (r.kind != RobotKind::kSegway) throw std::invalid_argument("PhysicsWorld: not a Segway");
  return r.last_mpc;
}

const std::vector<Contact>& PhysicsWorld::contacts() const {
  return impl_->last_contacts;
}

std::vector<Contact> PhysicsWorld::takeContactOnsets() {
  std::vector<Contact> out;
  out.swap(impl_->onsets);
  return out;
}

long PhysicsWorld::odeMessageCount() {
  return g_ode_messages.load();
}

long PhysicsWorld::contactOnsetCount(ContactKind kind) const {
  return impl_->onset_counts[static_cast<int>(kind)];
}

void PhysicsWorld::setTwistOverride(AgentId id, double v, double omega) {
  Impl::Robot& r = impl_->robot(id);
  if (r.kind != RobotKind::kTurtlebot) throw std::invalid_argument("PhysicsWorld: not a turtlebot");
  r.override_twist = true;
  r.override_vw = {v, omega};
}

void PhysicsWorld::clearTwistOverride(AgentId id) {
  impl_->robot(id).override_twist = false;
}

void PhysicsWorld::setInputOverride(AgentId id, const SegwayModel::Input& u) {
  Impl::Robot& r = impl_->robot(id);
  if (r.kind != RobotKind::kSegway) throw std::invalid_argument("PhysicsWorld: not a Segway");
  r.override_input = true;
  r.override_u = u;
  // Applied from the next physics step on, not only at the next control instant.
  const double lim = impl_->segway.body.motor_input_limit;
  for (int i = 0; i < 2; ++i) r.u[i] = std::clamp(u[i], -lim, lim);
}

void PhysicsWorld::clearInputOverride(AgentId id) {
  Impl::Robot& r = impl_->robot(id);
  r.override_input = false;
  if (r.mpc) r.mpc->reset();
}

}  // namespace dtpp
