#include "dtpp/ros/planner_node.hpp"

#include <dtpp/StepRecord.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "dtpp/comm/digest.hpp"
#include "dtpp/comm/lcm_transport.hpp"
#include "dtpp/core/task_synthesis.hpp"
#include "dtpp/ros/conversions.hpp"
#include "dtpp/ros/param_loader.hpp"
#include "dtpp/ros/ros_robot_link.hpp"
#include "dtpp/runtime/planner_runtime.hpp"

namespace dtpp {

namespace {

std::string fileText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int defaultSteps(const Scenario& s) {
  if (s.task_generator) return 100;
  int steps = 1;
  for (const TaskSpec& t : s.tasks) steps = std::max(steps, t.tf);
  return steps;
}

}  // namespace

struct PlannerNode::Impl {
  ros::NodeHandle& nh;
  Scenario scenario;
  int robot_id = 0;
  int steps = 0;
  std::string record_path;
  ClosedLoopOptions options;
  RuntimeOptions runtime;
  std::unique_ptr<Momdp> planning, execution;
  std::unique_ptr<PolicyLibrary> library;
  std::unique_ptr<LcmTransport> transport;
  std::unique_ptr<RosRobotLink> link;
  ros::Publisher steps_pub;

  Impl(ros::NodeHandle& n, ros::NodeHandle& pn) : nh(n) {
    const ParamLoader p(pn);
    const std::string scenario_path = p.requiredString("scenario");
    scenario = loadScenario(scenario_path);
    robot_id = p.requiredInt("robot_id");
    if (!scenario.agent(robot_id))
      p.fail("robot_id", std::to_string(robot_id), "the scenario has no agent with this id");
    steps = p.get<int>("steps", defaultSteps(scenario));
    if (steps < 0) p.fail("steps", std::to_string(steps), "must be >= 0");
    options.seed = static_cast<std::uint64_t>(p.get<int>("seed", 1));
    options.planner = plannerOptions(scenario.planner);
    const std::string allocator = p.get<std::string>("allocator", "maxsum");
    const auto kind = parseAllocatorKind(allocator);
    if (!kind) p.fail("allocator", allocator, "must be maxsum, bounded, exact or greedy");
    options.planner.allocator = *kind;
    options.planner.local_resolution = p.get<bool>("local_resolution", true);
    runtime.resend_period = std::chrono::milliseconds(
        static_cast<int>(1000 * p.getInRange("resend_period", 0.02, 0.001, 10.0)));
    runtime.member_timeout = std::chrono::milliseconds(
        static_cast<int>(1000 * p.getInRange("member_timeout", 30.0, 0.1, 3600.0)));
    record_path = p.get<std::string>("record", "");

    planning = std::make_unique<Momdp>(buildGridMomdp(scenario.world, scenario.model));
    GridModelParams exec = scenario.model;
    exec.move_failure_probability = 0.0;
    execution = std::make_unique<Momdp>(buildGridMomdp(scenario.world, exec));
    library = std::make_unique<PolicyLibrary>(*planning, scenario.world, synthesisOptions(scenario.planner));

    TransportConfig cfg;
    cfg.team = p.get<int>("team", 0);
    cfg.self_id = robot_id;
    cfg.incarnation = static_cast<std::int64_t>(ros::WallTime::now().toNSec());
    // Robots agree only with robots that run the same scenario, seed and planner settings.
    cfg.fingerprint = Digest64()
                          .addString(fileText(scenario_path))
                          .addInt(static_cast<std::int64_t>(options.seed))
                          .addString(allocator)
                          .addInt(options.planner.local_resolution)
                          .value();
    for (const AgentSpec& a : scenario.agents) cfg.limits.agents.push_back(a.id);
    cfg.limits.grid_width = scenario.world.width();
    cfg.limits.grid_height = scenario.world.height();
    cfg.limits.num_observations = 1 << scenario.world.numUncertain();
    cfg.loss.receive_drop_rate = p.getInRange("drop_rate", 0.0, 0.0, 1.0);
    cfg.loss.seed = static_cast<std::uint64_t>(robot_id) * 7919 + options.seed;
    LcmTransportOptions lcm;
    lcm.url = p.get<std::string>("lcm_url", lcm.url);
    transport = std::make_unique<LcmTransport>(cfg, lcm);
    link = std::make_unique<RosRobotLink>(nh, robot_id, scenario.cell_size);
    steps_pub = nh.advertise<dtpp::StepRecord>("/dtpp/steps", 100, true);
  }

  void publish(const RuntimeStepRecord& r, std::ofstream& record) {
    dtpp::StepRecord m;
    m.header.stamp = ros::Time::now();
    m.header.frame_id = "map";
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
    if (record)
      record << nlohmann::json{{"t", r.t},
                               {"robot", r.robot},
                               {"cell", {r.cell.x, r.cell.y}},
                               {"commitment", r.commitment ? nlohmann::json(*r.commitment) : nullptr},
                               {"action", gridActionName(r.action)},
                               {"expected_pure_reward", r.expected_pure_reward},
                               {"maxsum_iterations", r.maxsum_iterations},
                               {"digests_agree", r.digests_agree},
                               {"step_seconds", r.step_seconds}}
                    .dump()
             << "\n";
  }

  int run() {
    std::ofstream record;
    if (!record_path.empty()) record.open(record_path);
    PlannerRuntime rt(scenario, *planning, *execution, *library, robot_id, *transport, *link,
                      options, runtime);
    ROS_INFO("planner %d: %zu robots, %d steps, LCM %s", robot_id, scenario.agents.size(), steps,
             transport->effectiveUrl().c_str());
    rt.run(steps, [&](const RuntimeStepRecord& r) {
      publish(r, record);
      ROS_DEBUG("planner %d: step %d action %s", robot_id, r.t, gridActionName(r.action));
    });
    ROS_INFO("planner %d: done, %d digest mismatches", robot_id, rt.digestMismatches());
    return rt.digestMismatches() == 0 ? 0 : 3;
  }
};

PlannerNode::PlannerNode(ros::NodeHandle& nh, ros::NodeHandle& private_nh)
    : impl_(std::make_unique<Impl>(nh, private_nh)) {}
PlannerNode::~PlannerNode() = default;
int PlannerNode::run() { return impl_->run(); }

}  // namespace dtpp
