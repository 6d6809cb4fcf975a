#include "dtpp/ros/planner_node.hpp"

#include <dtpp/StepRecord.h>
#include <dtpp/Task.h>
#include <nav_msgs/Odometry.h>
#include <std_msgs/String.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include "dtpp/comm/digest.hpp"
#include "dtpp/comm/lcm_transport.hpp"
#include "dtpp/core/loop/progress_meter.hpp"
#include "dtpp/core/scenario_models.hpp"
#include "dtpp/core/task_synthesis.hpp"
#include "dtpp/ros/conversions.hpp"
#include "dtpp/ros/param_loader.hpp"
#include "dtpp/ros/planner_params.hpp"
#include "dtpp/ros/planner_watchdog.hpp"
#include "dtpp/ros/robot_claim.hpp"
#include "dtpp/ros/ros_names.hpp"
#include "dtpp/ros/ros_robot_link.hpp"
#include "dtpp/ros/scene_markers.hpp"
#include "dtpp/ros/subscriber_handshake.hpp"
#include "dtpp/runtime/planner_runtime.hpp"
#include "dtpp/runtime/team_wire.hpp"

namespace dtpp {

namespace {

nlohmann::json countersJson(const ChannelCounters& c) {
  return {{"published", c.published},
          {"published_bytes", c.published_bytes},
          {"publish_rejected", c.publish_rejected},
          {"raw_received", c.raw_received},
          {"received", c.received},
          {"ignored_own", c.ignored_own},
          {"dropped_malformed", c.dropped_malformed},
          {"dropped_foreign_team", c.dropped_foreign_team},
          {"dropped_bad_fingerprint", c.dropped_bad_fingerprint},
          {"dropped_out_of_range", c.dropped_out_of_range},
          {"dropped_injected", c.dropped_injected},
          {"dropped_unauthenticated", c.dropped_unauthenticated},
          {"dropped_bad_mac", c.dropped_bad_mac},
          {"dropped_replayed", c.dropped_replayed},
          {"dropped_stale", c.dropped_stale},
          {"dropped_queue_overflow", c.dropped_queue_overflow},
          {"sequence_gaps", c.sequence_gaps}};
}

// Publishes heartbeats from its own thread and transport, so that a planner busy synthesizing a
// policy or solving Loc_res is not mistaken for a dead one. Silent while the runtime is joining.
class HeartbeatThread {
 public:
  HeartbeatThread(TransportConfig config, LcmTransportOptions lcm, std::chrono::milliseconds period,
                  const PlannerRuntime& runtime)
      : transport_(config, lcm),
        wire_(transport_, config.self_id),
        period_(period),
        runtime_(runtime) {
    thread_ = std::thread([this] { loop(); });
  }
  ~HeartbeatThread() {
    stop_ = true;
    thread_.join();
  }

 private:
  void loop() {
    while (!stop_) {
      const RuntimeStatus s = runtime_.status();
      if (s.member) wire_.publish(HeartbeatMessage{std::max(0, s.step), s.phase, s.cell});
      transport_.poll(period_);  // nothing subscribed: a sleep that keeps LCM serviced
    }
  }

  LcmTransport transport_;
  TeamWire wire_;
  std::chrono::milliseconds period_;
  const PlannerRuntime& runtime_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace

std::string plannerTaskMarkerNamespace(const std::string& ns, AgentId robot) {
  return ns + "/robot_" + std::to_string(robot);
}

std::int64_t plannerFingerprint(const std::string& scenario_text, std::uint64_t seed,
                                const std::string& allocator, bool local_resolution,
                                bool external_tasks, bool value_hosting) {
  return Digest64()
      .addString(scenario_text)
      .addInt(static_cast<std::int64_t>(seed))
      .addString(allocator)
      .addInt(local_resolution)
      .addInt(external_tasks)
      .addInt(value_hosting)
      .value();
}

struct PlannerNode::Impl {
  ros::NodeHandle& nh;
  const PlannerNodeParams params;
  const Scenario& scenario = params.scenario;
  const int robot_id = params.robot_id;
  const ScenarioModels models;
  PolicyLibrary library;
  TransportConfig cfg;
  std::mutex odom_mutex;  // before the subscribers and the runtime that use it
  std::optional<Cell> odom_cell;
  std::unique_ptr<RobotClaim> claim;
  std::unique_ptr<LcmTransport> transport;
  std::unique_ptr<RosRobotLink> link;
  std::unique_ptr<PlannerWatchdog> watchdog;
  std::unique_ptr<PlannerRuntime> rt;
  std::unique_ptr<HeartbeatThread> heartbeats;
  SubscriberHandshake handshake;  // ~wait_for_subscribers before step 0
  ros::Publisher steps_pub, status_pub, belief_pub;
  ros::Publisher markers_pub;
  MarkerLayer marker_layer;            // what this planner has shown on /dtpp/markers
  std::optional<double> marker_yaw;    // heading of the last planned move (kept while idle)
  ros::Subscriber odom_sub, task_sub;  // destroyed before the runtime their callbacks use

  Impl(ros::NodeHandle& n, ros::NodeHandle& pn)
      : nh(n),
        params(loadPlannerNodeParams(ParamLoader(pn))),
        models(scenario),
        library(models.planning, scenario.world, synthesisOptions(scenario.planner)) {
    if (params.prefetch_steps > 0) library.startWorker(params.prefetch_steps);
    if (params.runtime.task_admission_delay > 0 && params.prefetch_steps == 0)
      ROS_WARN(
          "planner %d: ~task_admission_delay %d without ~prefetch_steps: external tasks wait "
          "but are still synthesized in the step that admits them",
          robot_id, params.runtime.task_admission_delay);
    claim = std::make_unique<RobotClaim>(nh, params.transport.team, robot_id);
    cfg = params.transport;
    handshake = loadSubscriberHandshake(nh, pn);
    if (!cfg.auth.enabled())
      ROS_WARN(
          "planner %d: NO TEAM KEY (~team_key_file, $DTPP_TEAM_KEY_FILE): anyone on the "
          "network can forge and replay team messages",
          robot_id);
    cfg.warn = [](const std::string& w) { ROS_WARN_STREAM(w); };
    cfg.self_id = robot_id;
    cfg.incarnation = static_cast<std::int64_t>(ros::WallTime::now().toNSec());
    cfg.fingerprint = plannerFingerprint(
        params.scenario_text, params.loop.seed, toString(params.loop.planner.allocator),
        params.loop.planner.local_resolution, params.runtime.external_tasks,
        params.runtime.value_hosting);
    for (const AgentSpec& a : scenario.agents) cfg.limits.agents.push_back(a.id);
    cfg.limits.grid_width = scenario.world.width();
    cfg.limits.grid_height = scenario.world.height();
    cfg.limits.num_goal_candidates = scenario.world.numGoalCandidates();
    cfg.limits.num_states = scenario.world.numStates();
    // Observations carry every environment component: uncertain cells, then goal candidates.
    cfg.limits.num_observations = 1 << scenario.world.numEnvComponents();
    cfg.loss.seed = static_cast<std::uint64_t>(robot_id) * 7919 + params.loop.seed;
    transport = std::make_unique<LcmTransport>(cfg, params.lcm);
    ros_conv::requireAxisAligned(scenario.frame, scenario.source_file);
    link = std::make_unique<RosRobotLink>(nh, robot_id, scenario.frame);
    watchdog = std::make_unique<PlannerWatchdog>(
        PlannerWatchdog::Probes{
            "planner " + std::to_string(robot_id) + " (" + ros::this_node::getName() + ")",
            [this] { return link->commandSubscribers(); }, link->commandTopic()},
        params.watchdog);
    steps_pub = nh.advertise<dtpp::StepRecord>(ros_names::kStepsTopic, 100, true);
    status_pub = nh.advertise<std_msgs::String>(ros_names::kStatusTopic, 100, true);
    // Latched: rviz or snapshot_node started later get this planner's current picture.
    if (params.markers)
      markers_pub =
          nh.advertise<visualization_msgs::MarkerArray>(ros_names::kMarkersTopic, 10, true);
    // The team belief as an occupancy grid (latched), from the planner that shows the world.
    if (params.world_markers)
      belief_pub = nh.advertise<nav_msgs::OccupancyGrid>(ros_names::kBeliefTopic, 1, true);

    odom_sub =
        nh.subscribe(ros_names::robotTopic(robot_id, ros_names::kOdomLeaf), 5, &Impl::onOdom, this);
    RuntimeOptions runtime = params.runtime;
    runtime.current_cell = [this] {
      std::lock_guard<std::mutex> lock(odom_mutex);
      return odom_cell;
    };
    runtime.stop_requested = [this] { return watchdog->stopRequested(); };
    rt = std::make_unique<PlannerRuntime>(scenario, models.planning, models.execution, library,
                                          robot_id, *transport, *link, params.loop, runtime);
    if (runtime.external_tasks)
      task_sub = nh.subscribe(ros_names::kTasksTopic, 1000, &Impl::onTask, this);
    if (params.heartbeat_thread) {
      LcmTransportOptions hb = params.lcm;
      hb.self_test_timeout_ms = 0;  // the main transport has tested the loopback already
      heartbeats = std::make_unique<HeartbeatThread>(cfg, hb, params.heartbeat_period, *rt);
    }
  }

  void onOdom(const nav_msgs::Odometry::ConstPtr& m) {
    const Cell cell = scenario.frame.cellAt(m->pose.pose.position.x, m->pose.pose.position.y);
    if (!scenario.world.inside(cell)) return;
    std::lock_guard<std::mutex> lock(odom_mutex);
    odom_cell = cell;
  }

  void onTask(const dtpp::Task::ConstPtr& m) {
    TaskSpec k;
    k.id = m->id;
    k.t0 = m->t0;
    k.tf = m->tf;
    for (const auto& g : m->goal) k.goal.push_back(ros_conv::fromMsg(g));
    k.reward = m->reward;
    k.candidates = m->candidates;
    k.goal_candidates.assign(m->goal_candidates.begin(), m->goal_candidates.end());
    k.secondary = scenario.planner.secondary;  // "": the scenario's planner.secondary
    if (m->secondary == "time") k.secondary = SecondaryObjective::kTime;
    if (m->secondary == "moves") k.secondary = SecondaryObjective::kMoves;
    if (!m->secondary.empty() && m->secondary != "time" && m->secondary != "moves") {
      ROS_WARN_THROTTLE(5.0,
                        "planner %d: task %d from /dtpp/tasks rejected: secondary '%s' is "
                        "not moves or time",
                        robot_id, m->id, m->secondary.c_str());
      return;
    }
    if (!rt->offerTask(k))
      ROS_WARN_THROTTLE(5.0, "planner %d: task %d from /dtpp/tasks rejected", robot_id, m->id);
  }

  nlohmann::json statusJson(const RuntimeStepRecord* r, bool done) const {
    const RuntimeStatus s = rt->status();
    nlohmann::json channels = nlohmann::json::object();
    for (TeamChannel c : kAllTeamChannels)
      channels[teamChannelSuffix(c)] = countersJson(transport->stats()[c]);
    nlohmann::json j{{"robot", robot_id},
                     {"done", done},
                     {"restarts", s.restarts},
                     {"protocol_violations", s.protocol_violations},
                     {"tasks_hosted", s.tasks_hosted},
                     {"values_refused", s.values_refused},
                     {"policies_synthesized", library.synthesized()},
                     {"rejected_tasks", s.rejected_tasks},
                     {"digest_mismatches", rt->digestMismatches()},
                     {"transport", countersJson(transport->stats().total())},
                     {"channels", channels}};
    if (r) {
      j["step"] = r->t;
      j["members"] = r->members;
      j["attempts"] = r->attempts;
      j["digests_agree"] = r->digests_agree;
      j["task_digest"] = r->task_digest;
      j["state_digest"] = r->state_digest;
      j["held_back"] = r->held_back;
      j["cell"] = {r->cell.x, r->cell.y};
      j["action"] = gridActionName(r->action);
      j["commitment"] = r->commitment ? nlohmann::json(*r->commitment) : nullptr;
    }
    return j;
  }

  // This planner's share of the scene at step t (called on the planning thread right after the
  // commit, so rt->state() is the state of step t). publish() only queues the message.
  void publishMarkers(const RuntimeStepRecord& r, const std::vector<double>& belief,
                      const ros::Time& stamp) {
    LiveRobot self;
    self.id = robot_id;
    self.cell = r.cell;
    self.commitment = r.commitment;
    const Cell target = actionTarget(r.cell, r.action);
    if (target != r.cell && scenario.world.inside(target)) {
      self.next_cell = target;
      marker_yaw = std::atan2(target.y - r.cell.y, target.x - r.cell.x);
    }
    self.yaw = marker_yaw;
    const GridSceneState scene = liveSceneState(
        scenario, belief, {self},
        taskViews(rt->state().book().tasks(), r.t, scenario.world, rt->state().belief()), r.t);
    std::set<SceneLayer> layers{SceneLayer::kRobots, SceneLayer::kTasks};
    if (params.world_markers) layers.insert(SceneLayer::kWorld);
    std::vector<SceneMarker> shown = sceneLayerMarkers(scene, layers);
    // Every planner shows the (same) tasks; per-robot namespaces keep one planner's updates and
    // DELETEs from touching another's. Robot markers are per robot already (id or ns robot_<id>).
    for (SceneMarker& m : shown)
      if (layerOfNamespace(m.ns) == SceneLayer::kTasks)
        m.ns = plannerTaskMarkerNamespace(m.ns, robot_id);
    markers_pub.publish(marker_layer.update(shown, stamp));
  }

  void publish(const RuntimeStepRecord& r, std::ofstream& record) {
    const std::vector<double> belief =
        beliefMarginals(rt->state().belief(), scenario.world.numUncertain());
    dtpp::StepRecord m;
    m.header.stamp = ros::Time::now();
    m.header.frame_id = ros_names::kMapFrame;
    m.robot_id = r.robot;
    m.step = r.t;
    m.cell = ros_conv::toMsg(r.cell);
    m.committed = r.commitment.has_value();
    m.commitment = r.commitment.value_or(0);
    m.action = gridActionName(r.action);
    m.expected_pure_reward = r.expected_pure_reward;
    m.maxsum_iterations = r.maxsum_iterations;
    m.digests_agree = r.digests_agree;
    m.step_seconds = r.step_seconds;
    steps_pub.publish(m);
    if (belief_pub) {
      nav_msgs::OccupancyGrid g = ros_conv::occupancyGrid(scenario.world, scenario.frame, belief);
      g.header.stamp = m.header.stamp;
      belief_pub.publish(g);
    }
    if (params.markers) {
      try {
        publishMarkers(r, belief, m.header.stamp);
      } catch (const std::exception& e) {  // a picture must never stop the team
        ROS_WARN_THROTTLE(5.0, "planner %d: no markers for step %d: %s", robot_id, r.t, e.what());
      }
    }
    const nlohmann::json status = statusJson(&r, false);
    std_msgs::String s;
    s.data = status.dump();
    status_pub.publish(s);
    if (record) {
      nlohmann::json line{{"t", r.t},
                          {"robot", r.robot},
                          {"cell", {r.cell.x, r.cell.y}},
                          {"commitment", r.commitment ? nlohmann::json(*r.commitment) : nullptr},
                          {"action", gridActionName(r.action)},
                          {"expected_pure_reward", r.expected_pure_reward},
                          {"maxsum_iterations", r.maxsum_iterations},
                          {"digests_agree", r.digests_agree},
                          {"step_seconds", r.step_seconds},
                          {"members", r.members},
                          {"attempts", r.attempts},
                          {"task_digest", r.task_digest},
                          {"state_digest", r.state_digest},
                          {"held_back", r.held_back},
                          {"belief", belief},
                          {"transport", status["transport"]}};
      record << line.dump() << "\n" << std::flush;
    }
  }

  // One line of progress every ~progress_period (steps done, rate); the team's size when it
  // changes or a step needed more than one attempt.
  void logStep(const RuntimeStepRecord& r, ProgressMeter& progress) {
    if (r.attempts > 1 || r.members.size() != scenario.agents.size())
      ROS_INFO("planner %d: step %d with %zu members after %d attempt(s)", robot_id, r.t,
               r.members.size(), r.attempts);
    if (auto line = progress.update(r.t, ProgressMeter::Clock::now()))
      ROS_INFO("planner %d: %s", robot_id, line->c_str());
    ROS_DEBUG("planner %d: step %d action %s", robot_id, r.t, gridActionName(r.action));
  }

  // The final status, also the record's last line ("done": true after a normal finish).
  void publishFinalStatus(const std::string& stopped, std::ofstream& record) {
    nlohmann::json j = statusJson(nullptr, stopped.empty());
    if (!stopped.empty()) j["stopped"] = stopped;
    std_msgs::String s;
    s.data = j.dump();
    status_pub.publish(s);
    if (record) record << s.data << "\n" << std::flush;
  }

  int run() {
    std::ofstream record;
    // Appended: a restarted planner (roslaunch respawn) keeps its earlier incarnation's lines.
    if (!params.record.empty()) record.open(params.record, std::ios::app);
    waitForSubscribers(handshake, {steps_pub, status_pub, markers_pub});
    ROS_INFO("planner %d (%s): %zu robots, %d steps, LCM %s%s%s", robot_id,
             ros::this_node::getName().c_str(), scenario.agents.size(), params.steps,
             transport->effectiveUrl().c_str(),
             params.runtime.external_tasks ? ", external tasks" : "",
             !params.markers        ? ", no markers"
             : params.world_markers ? ", markers with the world layer"
                                    : "");
    ProgressMeter progress(params.steps, params.progress_period, ProgressMeter::Clock::now());
    try {
      rt->run(params.steps, [&](const RuntimeStepRecord& r) {
        publish(r, record);
        logStep(r, progress);
      });
    } catch (const RuntimeStopped&) {
      const PlannerStop stop = *watchdog->stop();
      if (!ros::ok())  // ROS has shut the node down: rosconsole is gone, stderr is not
        std::fprintf(stderr, "[ERROR] %s at step %d\n", stop.message.c_str(), rt->status().step);
      else if (stop.kind == PlannerStop::Kind::kSignal)
        ROS_WARN("%s at step %d", stop.message.c_str(), rt->status().step);
      else
        ROS_ERROR("%s at step %d", stop.message.c_str(), rt->status().step);
      publishFinalStatus(stop.message, record);
      return stop.exit_status;
    }
    publishFinalStatus("", record);
    ROS_INFO("planner %d: done, %d digest mismatches", robot_id, rt->digestMismatches());
    ros::WallDuration(0.2).sleep();  // let the latched status reach late subscribers
    return rt->digestMismatches() == 0 ? 0 : 3;
  }
};

PlannerNode::PlannerNode(ros::NodeHandle& nh, ros::NodeHandle& private_nh)
    : impl_(std::make_unique<Impl>(nh, private_nh)) {}
PlannerNode::~PlannerNode() = default;
int PlannerNode::run() {
  return impl_->run();
}

}  // namespace dtpp
