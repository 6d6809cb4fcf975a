// PhysicsWorld's public API: construction of the static world (ground, walls, obstacles,
// uncertain cells), robots in and out, commands, queries and overrides.
#include "dtpp/sim/physics_world.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "physics_world_impl.hpp"

namespace dtpp {

using namespace ode;  // NOLINT: the ODE helpers of this module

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
  ode::ensureOde();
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
  const double t = params.wall_thickness, ox = grid.origin.x(), oy = grid.origin.y();
  const GridFrame frame = grid.frame();
  GeomTag wall;
  wall.owner = Owner::kWall;
  m.addStaticBox(ox + 0.5 * W, oy - 0.5 * t, W + 2 * t, t, wall);
  m.addStaticBox(ox + 0.5 * W, oy + H + 0.5 * t, W + 2 * t, t, wall);
  m.addStaticBox(ox - 0.5 * t, oy + 0.5 * H, t, H, wall);
  m.addStaticBox(ox + W + 0.5 * t, oy + 0.5 * H, t, H, wall);
  for (const Cell& cell : grid.obstacles) {
    if (!inside(cell)) throw std::invalid_argument("PhysicsWorld: obstacle outside the grid");
    GeomTag tag;
    tag.owner = Owner::kObstacle;
    tag.cell = cell;
    const Eigen::Vector2d ctr = frame.centre(cell);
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
    const Eigen::Vector2d ctr = frame.centre(cell);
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
  const Eigen::Vector2d xy = m.grid.frame().centre(cell);
  if (kind == RobotKind::kSegway) {
    m.buildSegway(*r, xy, yaw, pitch_offset);
  } else {
    m.buildTurtlebot(*r, xy, yaw);
  }
  RobotCommand hold = RobotCommand::forMove(cell, cell, xy, m.grid.frame(), -1);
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
  return ode::messagesCounted();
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
