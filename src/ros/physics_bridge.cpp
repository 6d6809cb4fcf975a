#include "dtpp/ros/physics_bridge.hpp"

#include "dtpp/sim/physics_world.hpp"
#include "dtpp/sim/robot_config.hpp"

namespace dtpp {

namespace {

GridDescription gridOf(const Scenario& s, const GridFrame& frame) {
  const GridWorld& w = s.world;
  GridDescription g;
  g.width = w.width();
  g.height = w.height();
  g.cell_size = frame.cell_size;
  g.origin = frame.origin;
  for (int y = 0; y < w.height(); ++y)
    for (int x = 0; x < w.width(); ++x)
      if (w.kind({x, y}) == CellKind::kObstacle) g.obstacles.push_back({x, y});
  for (int i = 0; i < w.numUncertain(); ++i) {
    g.uncertain.push_back(w.uncertainCell(i));
    g.uncertain_blocked.push_back(w.trulyBlocked(i));
  }
  return g;
}

PhysicsContactKind kindOf(ContactKind k) {
  switch (k) {
    case ContactKind::kRobotRobot:
      return PhysicsContactKind::kRobotRobot;
    case ContactKind::kRobotObstacle:
      return PhysicsContactKind::kRobotObstacle;
    case ContactKind::kRobotGround:
      break;
  }
  return PhysicsContactKind::kRobotGround;
}

ContactKind kindOf(PhysicsContactKind k) {
  switch (k) {
    case PhysicsContactKind::kRobotRobot:
      return ContactKind::kRobotRobot;
    case PhysicsContactKind::kRobotObstacle:
      return ContactKind::kRobotObstacle;
    case PhysicsContactKind::kRobotGround:
      break;
  }
  return ContactKind::kRobotGround;
}

}  // namespace

const char* physicsContactKindName(PhysicsContactKind k) {
  return contactKindName(kindOf(k));
}

PhysicsBridge::PhysicsBridge(const Scenario& scenario, const PhysicsBridgeOptions& options)
    : cell_size_(options.cell_size), origin_(scenario.frame.origin_x, scenario.frame.origin_y) {
  const SegwayConfig segway =
      options.segway_config.empty() ? SegwayConfig{} : loadSegwayConfig(options.segway_config);
  const TurtlebotConfig turtlebot = options.turtlebot_config.empty()
                                        ? TurtlebotConfig{}
                                        : loadTurtlebotConfig(options.turtlebot_config);
  PhysicsWorldParams params;
  params.dt = options.dt;
  params.quick_step = options.quick_step;
  world_ = std::make_unique<PhysicsWorld>(gridOf(scenario, GridFrame{cell_size_, origin_}), params,
                                          segway, turtlebot);
  for (const AgentSpec& a : scenario.agents) {
    const RobotKind kind = a.kind == "turtlebot" ? RobotKind::kTurtlebot : RobotKind::kSegway;
    world_->addRobot(kind, a.id, a.start, options.initial_yaw);
  }
}

PhysicsBridge::~PhysicsBridge() = default;

void PhysicsBridge::commandMove(AgentId id, const Cell& from, const Cell& to, long sequence) {
  const GridFrame frame{cell_size_, origin_};
  world_->setCommand(id, RobotCommand::forMove(from, to, frame.centre(to), frame, sequence));
}

void PhysicsBridge::setUncertainBlocked(const Cell& cell, bool blocked) {
  world_->setUncertainBlocked(cell, blocked);
}
bool PhysicsBridge::uncertainBlocked(const Cell& cell) const {
  return world_->uncertainBlocked(cell);
}
bool PhysicsBridge::obstaclePresent(const Cell& cell) const {
  return world_->obstaclePresent(cell);
}

void PhysicsBridge::step() {
  world_->step();
}
double PhysicsBridge::time() const {
  return world_->time();
}
long PhysicsBridge::stepCount() const {
  return world_->stepCount();
}
double PhysicsBridge::dt() const {
  return world_->dt();
}

PhysicsPose PhysicsBridge::pose(AgentId id) const {
  const RobotState s = world_->robotState(id);
  PhysicsPose p;
  p.position = s.position;
  p.orientation_wxyz = s.orientation_wxyz;
  p.linear_velocity_body = s.linear_velocity_body;
  p.angular_velocity_body = s.angular_velocity_body;
  p.in_terminal_box = s.in_terminal_box;
  return p;
}

PhysicsRobotStats PhysicsBridge::stats(AgentId id) const {
  const RobotStats& s = world_->robotStats(id);
  PhysicsRobotStats out;
  out.max_state_box_violation = s.max_state_box_violation;
  out.fallen = s.ever_fallen;
  out.mpc_fallbacks = s.mpc_shifted_plan + s.mpc_balance;
  out.mpc_steps = s.mpc_solved + s.mpc_shifted_plan + s.mpc_balance;
  out.mpc_seconds = s.mpc_total_solve_seconds;
  return out;
}

std::vector<PhysicsContact> PhysicsBridge::takeContactOnsets() {
  std::vector<PhysicsContact> out;
  for (const Contact& c : world_->takeContactOnsets()) {
    PhysicsContact p;
    p.time = c.time;
    p.kind = kindOf(c.kind);
    p.robot_a = c.robot_a;
    p.robot_b = c.robot_b;
    p.obstacle_cell = c.obstacle_cell;
    p.uncertain_cell = c.uncertain_cell;
    p.position = c.position;
    p.depth = c.depth;
    out.push_back(p);
  }
  return out;
}

long PhysicsBridge::contactOnsetCount(PhysicsContactKind kind) const {
  return world_->contactOnsetCount(kindOf(kind));
}

}  // namespace dtpp
