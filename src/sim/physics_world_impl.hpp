#pragma once
// The physics world's state (PhysicsWorld::Impl), shared by the files that build bodies
// (robot_bodies.cpp), detect contacts (contact_detection.cpp), step (physics_step.cpp) and the
// public API (physics_world.cpp). Private to dtpp_sim.

#include <deque>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "dtpp/sim/physics_world.hpp"
#include "dtpp/sim/turtlebot_pid.hpp"
#include "ode_support.hpp"

namespace dtpp {

using PairKey = std::tuple<int, AgentId, AgentId, int, int>;  // kind, a, b, cell.x, cell.y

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
  std::unique_ptr<dxWorld, ode::WorldDeleter> world;
  std::unique_ptr<dxSpace, ode::SpaceDeleter> space;
  std::unique_ptr<dxJointGroup, ode::JointGroupDeleter> contact_group;
  std::deque<ode::GeomTag> tags;                           // stable addresses for dGeomSetData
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

  ode::GeomTag* newTag(const ode::GeomTag& t) {
    tags.push_back(t);
    return &tags.back();
  }

  dGeomID addStaticBox(double cx, double cy, double lx, double ly, const ode::GeomTag& tag);
  dGeomID addRobotGeom(dGeomID g, dBodyID body, const Eigen::Vector3d& offset, Robot& r,
                       ode::Part part);
  dBodyID makeWheel(Robot& r, const Eigen::Vector3d& pos, double yaw, double mass,
                    double spin_inertia, double diameter_inertia, double radius);
  dJointID makeHinge(dBodyID wheel, dBodyID chassis, const Eigen::Vector3d& anchor,
                     const Eigen::Vector3d& axis);
  void buildSegway(Robot& r, const Eigen::Vector2d& xy, double yaw, double pitch_offset);
  void buildTurtlebot(Robot& r, const Eigen::Vector2d& xy, double yaw);

  Robot& robot(AgentId id) const {
    auto it = robots.find(id);
    if (it == robots.end())
      throw std::out_of_range("PhysicsWorld: unknown robot id " + std::to_string(id));
    return *it->second;
  }

  Eigen::Vector3d axleMidpoint(const Robot& r) const {
    return 0.5 *
           (ode::vec(dBodyGetPosition(r.wheel_left)) + ode::vec(dBodyGetPosition(r.wheel_right)));
  }
  Eigen::Vector3d axleVelocity(const Robot& r) const {
    return 0.5 *
           (ode::vec(dBodyGetLinearVel(r.wheel_left)) + ode::vec(dBodyGetLinearVel(r.wheel_right)));
  }

  SegwayModel::State measureSegway(const Robot& r) const;
  void runController(Robot& r);
  void applySegwayTorques(Robot& r);
  static void nearCallback(void* data, dGeomID a, dGeomID b);
  void collide(dGeomID ga, dGeomID gb);
  void step();
};

}  // namespace dtpp
