#include "dtpp/ros/physics_simulator_node.hpp"

#include <dtpp/Contact.h>
#include <dtpp/ContactSummary.h>
#include <dtpp/Observation.h>
#include <dtpp/RobotCommand.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/callback_queue.h>
#include <rosgraph_msgs/Clock.h>
#include <tf2_ros/static_transform_broadcaster.h>
#include <tf2_ros/transform_broadcaster.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "dtpp/core/scenario.hpp"
#include "dtpp/ros/conversions.hpp"
#include "dtpp/ros/param_loader.hpp"
#include "dtpp/ros/physics_bridge.hpp"
#include "dtpp/ros/ros_names.hpp"
#include "dtpp/runtime/kinematic_world.hpp"

namespace dtpp {

namespace {

// Whole physics steps in `period` seconds (at least one).
long stepsIn(double period, double dt) {
  return std::max(1L, std::lround(period / dt));
}

std::uint8_t toMsgKind(PhysicsContactKind k) {
  switch (k) {
    case PhysicsContactKind::kRobotRobot:
      return dtpp::Contact::ROBOT_ROBOT;
    case PhysicsContactKind::kRobotObstacle:
      return dtpp::Contact::ROBOT_OBSTACLE;
    case PhysicsContactKind::kRobotGround:
      break;
  }
  return dtpp::Contact::ROBOT_GROUND;
}

std::string cellText(const Cell& c) {
  return "[" + std::to_string(c.x) + ", " + std::to_string(c.y) + "]";
}

// CPU time of the calling thread (statistics only: the physics never reads a clock).
double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// "robots 1 and 2", "robot 1 and obstacle [2, 3]", ...
std::string describe(const PhysicsContact& c) {
  const std::string a = std::to_string(c.robot_a);
  switch (c.kind) {
    case PhysicsContactKind::kRobotRobot:
      return "robots " + a + " and " + std::to_string(c.robot_b);
    case PhysicsContactKind::kRobotObstacle:
      if (c.obstacle_cell.x < 0) return "robot " + a + " and the border wall";
      return "robot " + a + (c.uncertain_cell ? " and uncertain cell " : " and obstacle ") +
             cellText(c.obstacle_cell);
    case PhysicsContactKind::kRobotGround:
      break;
  }
  return "robot " + a + " and the ground (fall)";
}

}  // namespace

struct PhysicsSimulatorNode::Impl {
  struct Robot {
    AgentId id = 0;
    Cell cell;  // logical cell s_t of the step being executed (s_{t+1} once it completed)
    std::string odom_frame, base_frame;
    ros::Publisher observation_pub, odom_pub;
  };

  Scenario scenario;
  double cell_size = 1.0;
  std::unique_ptr<KinematicWorld> world;
  std::unique_ptr<PhysicsBridge> physics;
  std::map<AgentId, Robot> robots;
  std::vector<ros::Subscriber> command_subs;
  ros::Publisher clock_pub, contact_pub, summary_pub, grid_pub;
  tf2_ros::TransformBroadcaster tf;
  tf2_ros::StaticTransformBroadcaster static_tf;

  // Parameters.
  bool sim_time = false;
  bool pause_while_planning = true;
  double real_time_factor = 1.0;
  double step_timeout = 0.0;      // wall s; 0 = off
  double arrival_timeout = 30.0;  // sim s
  long odom_every = 50;           // physics steps between odometry / tf publications
  long clock_every = 10;          // physics steps between /clock publications (= loop period)

  // Progress of the physical execution.
  Time executed = 0;  // the step the bodies execute (or, when idle, the next one to execute)
  bool executing = false;
  double step_started = 0.0;  // sim s
  bool waiting = false;       // some command of the current logical step is in
  ros::WallTime first_command;
  int steps_completed = 0, late_steps = 0;
  double max_step_time = 0.0;
  ros::WallTime wall_start;
  double physics_wall = 0.0, physics_cpu = 0.0;
  ros::Time last_pose_stamp;
  bool poses_published = false;
  ros::WallTime last_clock_wall;

  Impl(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
    const ParamLoader p(pnh);
    scenario = loadScenario(p.requiredString("scenario"));
    ros_conv::requireAxisAligned(scenario.frame, scenario.source_file);
    const int seed = p.get<int>("seed", 1);
    cell_size = p.getInRange("cell_size", scenario.cell_size, 1e-3, 1e3);
    PhysicsBridgeOptions pw;
    pw.cell_size = cell_size;
    pw.segway_config = p.get<std::string>("segway_config", "");
    pw.turtlebot_config = p.get<std::string>("turtlebot_config", "");
    pw.dt = p.getInRange("physics_dt", pw.dt, 1e-5, 0.05);
    pw.quick_step = p.get<bool>("quick_step", pw.quick_step);
    const double publish_rate = p.getInRange("publish_rate", 20.0, 0.1, 1e4);
    const double clock_rate = p.getInRange("clock_rate", 100.0, 0.1, 1e5);
    real_time_factor = p.getInRange("real_time_factor", 1.0, 1e-3, 1e3);
    pause_while_planning = p.get<bool>("pause_while_planning", true);
    step_timeout = p.getInRange("step_timeout", 0.0, 0.0, 3600.0);
    arrival_timeout = p.getInRange("arrival_timeout", 30.0, 0.01, 1e5);
    pw.initial_yaw = p.getInRange("initial_yaw", 0.0, -M_PI, M_PI);
    nh.param<bool>("/use_sim_time", sim_time, false);
    odom_every = stepsIn(1.0 / publish_rate, pw.dt);
    clock_every = stepsIn(1.0 / clock_rate, pw.dt);

    world = std::make_unique<KinematicWorld>(scenario, static_cast<std::uint64_t>(seed));
    try {
      physics = std::make_unique<PhysicsBridge>(scenario, pw);
    } catch (const std::invalid_argument& e) {
      p.fail("physics_dt", std::to_string(pw.dt), e.what());
    }
    const std::string prefix = ros_names::framePrefix();
    std::vector<geometry_msgs::TransformStamped> map_to_odom;
    for (const AgentSpec& a : scenario.agents) {
      using namespace ros_names;
      Robot r;
      r.id = a.id;
      r.cell = a.start;
      r.odom_frame = odomFrame(prefix, a.id);
      r.base_frame = baseFrame(prefix, a.id);
      r.observation_pub =
          nh.advertise<dtpp::Observation>(robotTopic(a.id, kObservationLeaf), 50, true);
      // Latched: with the clock held, a late subscriber still gets the current pose.
      r.odom_pub = nh.advertise<nav_msgs::Odometry>(robotTopic(a.id, kOdomLeaf), 50, true);
      robots[a.id] = r;
      command_subs.push_back(
          nh.subscribe(robotTopic(a.id, kCommandLeaf), 50, &Impl::onCommand, this));
      map_to_odom.push_back(ros_conv::mapToOdom(r.odom_frame));
    }
    static_tf.sendTransform(map_to_odom);
    if (sim_time) clock_pub = nh.advertise<rosgraph_msgs::Clock>(ros_names::kClockTopic, 10);
    contact_pub = nh.advertise<dtpp::Contact>(ros_names::kContactsTopic, 1000);
    summary_pub = nh.advertise<dtpp::ContactSummary>(ros_names::kContactSummaryTopic, 10, true);
    grid_pub = nh.advertise<nav_msgs::OccupancyGrid>(ros_names::kGridTopic, 1, true);
    MapFrame grid_frame = scenario.frame;  // ~cell_size may differ from the scenario's
    grid_frame.resolution = cell_size;
    grid_pub.publish(ros_conv::occupancyGrid(scenario.world, grid_frame));
    ROS_INFO("simulator_node: %s, %zu robots, cell %.3f m, physics dt %.4f s, %s",
             scenario.name.c_str(), robots.size(), cell_size, pw.dt,
             sim_time ? (pause_while_planning ? "sim time, clock held while planning"
                                              : "sim time, free running")
                      : "paced at real time");
  }

  ros::Time stamp() const { return sim_time ? ros::Time(physics->time()) : ros::Time::now(); }

  void onCommand(const dtpp::RobotCommand::ConstPtr& msg) {
    const Time current = world->step();
    const ActionId a = parseGridAction(msg->action);
    if (a < 0 || msg->step != current || !robots.count(msg->robot_id)) return;
    if (!waiting) {
      waiting = true;
      first_command = ros::WallTime::now();
    }
    world->submit(msg->robot_id, msg->step, a);
  }

  // A robot silent for step_timeout: the logical step completes with it standing still.
  void checkTimeout() {
    if (step_timeout <= 0.0 || !waiting || executing || world->step() > executed) return;
    if ((ros::WallTime::now() - first_command).toSec() < step_timeout) return;
    ROS_WARN("simulator_node: step %d timed out, missing robots stay in place", world->step());
    world->forceStep();
  }

  // The KinematicWorld has decided step `executed`: drive every body to its decided cell.
  void startStep() {
    if (executing || world->step() <= executed) return;
    waiting = false;
    for (auto& [id, r] : robots) {
      const auto arrival = world->arrival(id, executed);
      if (!arrival) throw std::logic_error("simulator_node: no arrival for a completed step");
      physics->commandMove(id, r.cell, arrival->cell, executed);
    }
    syncUncertainCells();
    executing = true;
    step_started = physics->time();
  }

  // Obstacle boxes of uncertain cells exist exactly while the logical truth says blocked.
  void syncUncertainCells() {
    const EnvId env = world->trueEnv();
    const GridWorld& w = scenario.world;
    for (int i = 0; i < w.numUncertain(); ++i) {
      const bool blocked = envBlocked(env, i);
      if (physics->uncertainBlocked(w.uncertainCell(i)) == blocked) continue;
      physics->setUncertainBlocked(w.uncertainCell(i), blocked);
      ROS_INFO("simulator_node: uncertain cell %s is now %s", cellText(w.uncertainCell(i)).c_str(),
               blocked ? "blocked" : "free");
    }
  }

  void checkArrival() {
    std::string outside;
    for (const auto& [id, r] : robots)
      if (!physics->pose(id).in_terminal_box) outside += " " + std::to_string(id);
    const double elapsed = physics->time() - step_started;
    const bool late = elapsed > arrival_timeout;
    if (!outside.empty() && !late) return;
    if (late) {
      ++late_steps;
      ROS_ERROR(
          "simulator_node: step %d: robots%s not in their terminal box after %.1f s; "
          "publishing the observations anyway",
          executed, outside.c_str(), elapsed);
    }
    completeStep(elapsed);
  }

  void completeStep(double elapsed) {
    const ros::Time now = stamp();
    for (auto& [id, r] : robots) {
      const auto arrival = world->arrival(id, executed);
      dtpp::Observation m;
      m.header.stamp = now;
      m.header.frame_id = ros_names::kMapFrame;
      m.robot_id = id;
      m.step = executed;
      m.cell = ros_conv::toMsg(arrival->cell);
      m.observation = static_cast<std::uint32_t>(arrival->observation);
      for (int i = 0; i < scenario.world.numUncertain(); ++i)
        m.blocked.push_back(((arrival->observation >> i) & 1) != 0);
      r.observation_pub.publish(m);
      r.cell = arrival->cell;
    }
    executing = false;
    ++executed;
    ++steps_completed;
    max_step_time = std::max(max_step_time, elapsed);
    ROS_DEBUG("simulator_node: step %d done after %.2f s", executed - 1, elapsed);
    publishPoses();
    publishSummary();
  }

  void handleContacts() {
    const std::vector<PhysicsContact> onsets = physics->takeContactOnsets();
    if (onsets.empty()) return;
    const Time step = executing ? executed : executed - 1;
    for (const PhysicsContact& c : onsets) {
      dtpp::Contact m;
      m.header.stamp = stamp();
      m.header.frame_id = ros_names::kMapFrame;
      m.kind = toMsgKind(c.kind);
      m.robot_a = c.robot_a;
      m.robot_b = c.robot_b;
      m.obstacle_cell = ros_conv::toMsg(c.obstacle_cell);
      m.uncertain_cell = c.uncertain_cell;
      m.position.x = c.position.x();
      m.position.y = c.position.y();
      m.position.z = c.position.z();
      m.depth = c.depth;
      m.step = step;
      contact_pub.publish(m);
      const std::string what = describe(c);
      ROS_WARN(
          "simulator_node: %s contact at t = %.3f s (step %d): %s at (%.2f, %.2f, %.2f) m, "
          "depth %.3f m",
          physicsContactKindName(c.kind), c.time, step, what.c_str(), c.position.x(),
          c.position.y(), c.position.z(), c.depth);
    }
    publishSummary();
  }

  void publishPoses() {
    const ros::Time now = stamp();
    if (poses_published && now == last_pose_stamp) return;  // tf2 rejects repeated stamps
    poses_published = true;
    last_pose_stamp = now;
    for (const auto& [id, r] : robots) {
      const PhysicsPose s = physics->pose(id);
      nav_msgs::Odometry odom;
      odom.header.stamp = now;
      odom.header.frame_id = r.odom_frame;
      odom.child_frame_id = r.base_frame;
      odom.pose.pose.position.x = s.position.x();
      odom.pose.pose.position.y = s.position.y();
      odom.pose.pose.position.z = s.position.z();
      odom.pose.pose.orientation.w = s.orientation_wxyz[0];
      odom.pose.pose.orientation.x = s.orientation_wxyz[1];
      odom.pose.pose.orientation.y = s.orientation_wxyz[2];
      odom.pose.pose.orientation.z = s.orientation_wxyz[3];
      odom.twist.twist.linear.x = s.linear_velocity_body.x();
      odom.twist.twist.linear.y = s.linear_velocity_body.y();
      odom.twist.twist.linear.z = s.linear_velocity_body.z();
      odom.twist.twist.angular.x = s.angular_velocity_body.x();
      odom.twist.twist.angular.y = s.angular_velocity_body.y();
      odom.twist.twist.angular.z = s.angular_velocity_body.z();
      r.odom_pub.publish(odom);
      geometry_msgs::TransformStamped t;
      t.header = odom.header;
      t.child_frame_id = r.base_frame;
      t.transform.translation.x = s.position.x();
      t.transform.translation.y = s.position.y();
      t.transform.translation.z = s.position.z();
      t.transform.rotation = odom.pose.pose.orientation;
      tf.sendTransform(t);
    }
  }

  void publishClock() {
    if (!sim_time) return;
    rosgraph_msgs::Clock c;
    c.clock = ros::Time(physics->time());
    clock_pub.publish(c);
    last_clock_wall = ros::WallTime::now();
  }

  dtpp::ContactSummary summary() const {
    dtpp::ContactSummary m;
    m.header.stamp = stamp();
    m.header.frame_id = ros_names::kMapFrame;
    m.robot_robot =
        static_cast<std::uint32_t>(physics->contactOnsetCount(PhysicsContactKind::kRobotRobot));
    m.robot_obstacle =
        static_cast<std::uint32_t>(physics->contactOnsetCount(PhysicsContactKind::kRobotObstacle));
    m.robot_ground =
        static_cast<std::uint32_t>(physics->contactOnsetCount(PhysicsContactKind::kRobotGround));
    m.steps_completed = steps_completed;
    m.late_steps = late_steps;
    m.sim_time = physics->time();
    m.wall_time = (ros::WallTime::now() - wall_start).toSec();
    m.physics_wall_time = physics_wall;
    m.physics_real_time_factor = physics_wall > 0.0 ? m.sim_time / physics_wall : 0.0;
    m.physics_cpu_time = physics_cpu;
    m.max_step_sim_time = max_step_time;
    for (const auto& [id, r] : robots) {
      const PhysicsRobotStats st = physics->stats(id);
      m.robot_ids.push_back(id);
      m.state_box_violation.push_back(st.max_state_box_violation);
      m.fallen.push_back(st.fallen);
      m.mpc_fallbacks.push_back(static_cast<std::uint32_t>(st.mpc_fallbacks));
      m.max_state_box_violation = std::max(m.max_state_box_violation, st.max_state_box_violation);
      m.mpc_wall_time += st.mpc_seconds;
    }
    return m;
  }

  void publishSummary() { summary_pub.publish(summary()); }

  // Real-time mode: keep sim time at real_time_factor x wall time; never burst to catch up more
  // than half a second of lag.
  void pace(const ros::WallTime& reference, double& reference_sim) {
    const double target = (physics->time() - reference_sim) / real_time_factor;
    const double ahead = target - (ros::WallTime::now() - reference).toSec();
    if (ahead > 0.0) {
      ros::WallDuration(ahead).sleep();
    } else if (ahead < -0.5) {
      ROS_WARN_THROTTLE(10.0, "simulator_node: %.2f s behind real time (physics too slow)", -ahead);
      reference_sim =
          physics->time() - (ros::WallTime::now() - reference).toSec() * real_time_factor;
    }
  }

  int run(const std::atomic<bool>* stop) {
    ros::CallbackQueue& queue = *ros::getGlobalCallbackQueue();
    wall_start = ros::WallTime::now();
    double reference_sim = physics->time();
    publishClock();
    publishPoses();
    publishSummary();
    while (ros::ok() && !(stop && *stop)) {
      queue.callAvailable();
      checkTimeout();
      startStep();
      if (!executing && sim_time && pause_while_planning) {
        // The clock stands still until every robot has commanded the next step; it is re-sent
        // now and then for nodes that start meanwhile.
        queue.callAvailable(ros::WallDuration(0.002));
        if ((ros::WallTime::now() - last_clock_wall).toSec() > 0.1) publishClock();
        continue;
      }
      const ros::WallTime w0 = ros::WallTime::now();
      const double c0 = threadCpuSeconds();
      for (long k = 0; k < clock_every; ++k) {
        physics->step();
        handleContacts();
        if (physics->stepCount() % odom_every == 0) publishPoses();
        if (executing) {
          checkArrival();
          if (!executing) break;
        }
      }
      physics_wall += (ros::WallTime::now() - w0).toSec();
      physics_cpu += threadCpuSeconds() - c0;
      publishClock();
      if (!sim_time) pace(wall_start, reference_sim);
    }
    const dtpp::ContactSummary s = summary();
    ROS_INFO(
        "simulator_node: %d steps (%d late), %.1f s simulated in %.1f s wall (physics %.1f s, "
        "%.2fx, CPU %.1f s, MPC %.1f s), contacts robot-robot %u robot-obstacle %u falls %u, max C "
        "violation %.3f m",
        s.steps_completed, s.late_steps, s.sim_time, s.wall_time, s.physics_wall_time,
        s.physics_real_time_factor, s.physics_cpu_time, s.mpc_wall_time, s.robot_robot,
        s.robot_obstacle, s.robot_ground, s.max_state_box_violation);
    return 0;
  }
};

PhysicsSimulatorNode::PhysicsSimulatorNode(ros::NodeHandle& nh, ros::NodeHandle& private_nh)
    : impl_(std::make_unique<Impl>(nh, private_nh)) {}
PhysicsSimulatorNode::~PhysicsSimulatorNode() = default;
int PhysicsSimulatorNode::run(const std::atomic<bool>* stop) {
  return impl_->run(stop);
}

}  // namespace dtpp
