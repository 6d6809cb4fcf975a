#include "dtpp/ros/kinematic_simulator_node.hpp"

#include <dtpp/Observation.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>

#include "dtpp/ros/conversions.hpp"
#include "dtpp/ros/param_loader.hpp"
#include "dtpp/ros/ros_names.hpp"
#include "dtpp/ros/subscriber_handshake.hpp"

namespace dtpp {

KinematicSimulatorNode::KinematicSimulatorNode(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
  const ParamLoader p(pnh);
  scenario_ = loadScenario(p.requiredString("scenario"));
  ros_conv::requireAxisAligned(scenario_.frame, scenario_.source_file);
  const int seed = p.get<int>("seed", 1);
  step_timeout_ = p.getInRange("step_timeout", 0.0, 0.0, 3600.0);
  step_duration_ = p.getInRange("step_duration", 1.0, 1e-3, 3600.0);
  step_period_ = p.getInRange("step_period", 0.0, 0.0, 3600.0);
  nh_ = nh;
  frame_prefix_ = ros_names::framePrefix();
  world_ = std::make_unique<KinematicWorld>(scenario_, static_cast<std::uint64_t>(seed));
  std::vector<geometry_msgs::TransformStamped> map_to_odom;
  for (const AgentSpec& a : scenario_.agents) {
    using namespace ros_names;
    observation_pub_[a.id] =
        nh.advertise<dtpp::Observation>(robotTopic(a.id, kObservationLeaf), 50, true);
    odom_pub_[a.id] = nh.advertise<nav_msgs::Odometry>(robotTopic(a.id, kOdomLeaf), 10);
    command_subs_.push_back(
        nh.subscribe(robotTopic(a.id, kCommandLeaf), 50, &KinematicSimulatorNode::onCommand, this));
    cells_[a.id] = a.start;
    axle_height_[a.id] = ros_conv::axleHeight(a.kind);
    velocity_[a.id] = Eigen::Vector2d::Zero();
    map_to_odom.push_back(ros_conv::mapToOdom(odomFrame(frame_prefix_, a.id)));
  }
  static_tf_.sendTransform(map_to_odom);
  grid_pub_ = nh.advertise<nav_msgs::OccupancyGrid>(ros_names::kGridTopic, 1, true);
  grid_pub_.publish(ros_conv::occupancyGrid(scenario_.world, scenario_.frame));
  pose_timer_ = nh.createTimer(ros::Duration(0.1), &KinematicSimulatorNode::publishPoses, this);
  truth_markers_ = p.get<bool>("truth_markers", false);
  if (truth_markers_) {
    markers_pub_ =
        nh.advertise<visualization_msgs::MarkerArray>(ros_names::kMarkersTopic, 10, true);
    publishTruth();
  }
  if (step_timeout_ > 0.0)
    timeout_timer_ =
        nh.createTimer(ros::Duration(0.05), &KinematicSimulatorNode::checkTimeout, this);
  // ~wait_for_subscribers on the observation topics: no command is handled (ros::spin) before
  // every expected observer is connected, so none misses an observation.
  std::vector<ros::Publisher> observation_pubs;
  for (const auto& [id, pub] : observation_pub_) observation_pubs.push_back(pub);
  waitForSubscribers(loadSubscriberHandshake(nh, pnh), observation_pubs);
}

void KinematicSimulatorNode::onCommand(const dtpp::RobotCommand::ConstPtr& msg) {
  const Time before = world_->step();
  const ActionId a = parseGridAction(msg->action);
  if (a < 0 || msg->step != before) return;  // unknown action, or not the current step
  if (!waiting_) {
    waiting_ = true;
    first_command_ = ros::WallTime::now();
  }
  world_->submit(msg->robot_id, msg->step, a);
  if (world_->step() != before) completeStep(before);
}

// ~step_period: the observations of a step go out no sooner than step_period after the previous
// step's (so that a kinematic run can be watched in rviz).
void KinematicSimulatorNode::completeStep(Time completed) {
  waiting_ = false;
  const double wait = step_period_ - (ros::WallTime::now() - last_step_).toSec();
  if (wait <= 0.0) {
    publishStep(completed);
    return;
  }
  delay_timer_ = nh_.createWallTimer(
      ros::WallDuration(wait),
      [this, completed](const ros::WallTimerEvent&) { publishStep(completed); }, true);
}

// A robot silent for step_timeout: complete the step with it standing still.
void KinematicSimulatorNode::checkTimeout(const ros::TimerEvent&) {
  if (!waiting_ || (ros::WallTime::now() - first_command_).toSec() < step_timeout_) return;
  const Time before = world_->step();
  ROS_WARN("kinematic simulator: step %d timed out, missing robots stay in place", before);
  world_->forceStep();
  completeStep(before);
}

void KinematicSimulatorNode::publishStep(Time completed) {
  last_step_ = ros::WallTime::now();
  for (const AgentSpec& a : scenario_.agents) {
    const auto arrival = world_->arrival(a.id, completed);
    if (!arrival) continue;
    dtpp::Observation m;
    m.header.stamp = ros::Time::now();
    m.header.frame_id = ros_names::kMapFrame;
    m.robot_id = a.id;
    m.step = completed;
    m.cell = ros_conv::toMsg(arrival->cell);
    const Cell& from = cells_[a.id];
    velocity_[a.id] = Eigen::Vector2d(arrival->cell.x - from.x, arrival->cell.y - from.y) *
                      (scenario_.cell_size / step_duration_);
    cells_[a.id] = arrival->cell;
    m.observation = static_cast<std::uint32_t>(arrival->observation);
    for (int i = 0; i < scenario_.world.numUncertain(); ++i)
      m.blocked.push_back(((arrival->observation >> i) & 1) != 0);
    observation_pub_[a.id].publish(m);
  }
  publishPoses(ros::TimerEvent());
  publishTruth();
}

// The true state of the uncertain cells as markers (planners never see it).
void KinematicSimulatorNode::publishTruth() {
  if (!truth_markers_) return;
  std::vector<bool> blocked;
  for (int i = 0; i < scenario_.world.numUncertain(); ++i)
    blocked.push_back(envBlocked(world_->trueEnv(), i));
  markers_pub_.publish(
      truth_layer_.update(truthLayerMarkers(scenario_, blocked), ros::Time::now()));
}

void KinematicSimulatorNode::publishPoses(const ros::TimerEvent&) {
  const ros::Time now = ros::Time::now();
  for (const auto& [id, cell] : world_->cells()) {
    const geometry_msgs::Point p = ros_conv::cellCentre(cell, scenario_.frame);
    nav_msgs::Odometry odom;
    odom.header.stamp = now;
    odom.header.frame_id = ros_names::odomFrame(frame_prefix_, id);
    odom.child_frame_id = ros_names::baseFrame(frame_prefix_, id);
    odom.pose.pose.position = p;
    odom.pose.pose.position.z = axle_height_[id];
    odom.pose.pose.orientation.w = 1.0;
    odom.twist.twist.linear.x = velocity_[id].x();
    odom.twist.twist.linear.y = velocity_[id].y();
    odom_pub_[id].publish(odom);
    geometry_msgs::TransformStamped tf;
    tf.header = odom.header;
    tf.child_frame_id = odom.child_frame_id;
    tf.transform.translation.x = p.x;
    tf.transform.translation.y = p.y;
    tf.transform.translation.z = axle_height_[id];
    tf.transform.rotation.w = 1.0;
    tf_.sendTransform(tf);
  }
}

}  // namespace dtpp
