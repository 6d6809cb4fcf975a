#pragma once
// simulator_node: the physics simulator behind the robot and world interface
// (docs/simulator_node.md, README "ROS interface"): commands in; observations, odometry, tf2,
// /clock and contact reports out. Serves exactly the interface of kinematic_simulator_node.
//
// The logical world is a KinematicWorld with the run seed: it decides every outcome (moves, T_e
// flips, observations) exactly as dtpp_run does. The ODE world (PhysicsWorld, dtpp_sim) then drives
// each robot's bodies to the cell the KinematicWorld decided with the paper's low-level command
// (Section VI, eq. (MPC)): waypoint = target cell centre, C = current box U target box,
// C_f = target box (Segway MPC, turtlebot PID). The observation of step t is published only when
// every robot's axle midpoint is inside its C_f. Uncertain-cell obstacle boxes exist exactly while
// the KinematicWorld's truth says blocked.
//
// Time: with /use_sim_time the node owns the clock (publishes /clock) and runs as fast as the CPU
// allows; by default it also holds the clock while the planners decide (~pause_while_planning),
// which makes the physical run independent of the planners' wall time. Without /use_sim_time it
// paces the physics at ~real_time_factor times wall time.

#include <ros/ros.h>

#include <atomic>
#include <memory>

namespace dtpp {

class PhysicsSimulatorNode {
 public:
  /// Reads parameters, loads the scenario and the robot configuration files and builds the ODE
  /// world. Throws InputError for bad parameters or files (naming the parameter / file, field and
  /// value) and std::invalid_argument when the physics rejects the world.
  PhysicsSimulatorNode(ros::NodeHandle& nh, ros::NodeHandle& private_nh);
  ~PhysicsSimulatorNode();
  PhysicsSimulatorNode(const PhysicsSimulatorNode&) = delete;
  PhysicsSimulatorNode& operator=(const PhysicsSimulatorNode&) = delete;

  /// Simulates until ROS shuts down or `*stop` becomes true (processes the global callback
  /// queue itself; do not spin elsewhere), then logs the run's totals. Returns the process exit
  /// status (0).
  int run(const std::atomic<bool>* stop = nullptr);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dtpp
