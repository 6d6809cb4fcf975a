#include "dtpp/ros/planner_params.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "dtpp/comm/team_auth.hpp"
#include "dtpp/core/scenario_models.hpp"
#include "dtpp/ros/param_loader.hpp"

namespace dtpp {

namespace {

std::string fileText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::chrono::milliseconds millis(double seconds) {
  return std::chrono::milliseconds(static_cast<long>(std::llround(1000.0 * seconds)));
}

double seconds(std::chrono::milliseconds d) {
  return std::chrono::duration<double>(d).count();
}

// A duration parameter in seconds within [lo, hi]; `current` is kept when it is not set.
void readSeconds(const ParamLoader& p, const std::string& name, std::chrono::milliseconds& current,
                 double lo, double hi) {
  current = millis(p.getInRange(name, seconds(current), lo, hi));
}

template <typename T>
void read(const ParamLoader& p, const std::string& name, T& current) {
  current = p.get<T>(name, current);
}

std::string startName(StartMode m) {
  switch (m) {
    case StartMode::kFresh:
      return "fresh";
    case StartMode::kJoin:
      return "join";
    case StartMode::kAuto:
      return "auto";
  }
  return "auto";
}

void readStart(const ParamLoader& p, RuntimeOptions& rt) {
  const std::string start = p.get<std::string>("start", startName(rt.start));
  if (start == "fresh")
    rt.start = StartMode::kFresh;
  else if (start == "join")
    rt.start = StartMode::kJoin;
  else if (start == "auto")
    rt.start = StartMode::kAuto;
  else
    p.fail("start", start, "must be fresh, join or auto");
}

void readPlanner(const ParamLoader& p, PlannerNodeParams& q) {
  int seed = static_cast<int>(q.loop.seed);
  read(p, "seed", seed);
  q.loop.seed = static_cast<std::uint64_t>(seed);
  q.loop.planner = plannerOptions(q.scenario.planner);
  const std::string allocator = p.get<std::string>("allocator", toString(q.loop.planner.allocator));
  const auto kind = parseAllocatorKind(allocator);
  if (!kind) p.fail("allocator", allocator, "must be maxsum, bounded, exact or greedy");
  q.loop.planner.allocator = *kind;
  read(p, "local_resolution", q.loop.planner.local_resolution);
}

void readRuntime(const ParamLoader& p, PlannerNodeParams& q) {
  RuntimeOptions& rt = q.runtime;
  readSeconds(p, "resend_period", rt.resend_period, 0.001, 10.0);
  readSeconds(p, "member_timeout", rt.member_timeout, 0.1, 3600.0);
  readSeconds(p, "startup_timeout", rt.startup_timeout, 0.1, 86400.0);
  readSeconds(p, "heartbeat_period", q.heartbeat_period, 0.005, 60.0);
  read(p, "heartbeat_thread", q.heartbeat_thread);
  rt.heartbeat_period = q.heartbeat_thread ? std::chrono::milliseconds(0) : q.heartbeat_period;
  readStart(p, rt);
  readSeconds(p, "join_listen", rt.join_listen, 0.0, 600.0);
  readSeconds(p, "join_timeout", rt.join_timeout, 0.0, 86400.0);
  read(p, "rejoin_on_exclusion", rt.rejoin_on_exclusion);
  read(p, "external_tasks", rt.external_tasks);
  read(p, "value_hosting", rt.value_hosting);
  readSeconds(p, "task_wait", rt.external_start_wait, 0.0, 3600.0);
  readSeconds(p, "task_settle", rt.task_settle, 0.0, 60.0);
  read(p, "task_admission_delay", rt.task_admission_delay);
  if (rt.task_admission_delay < 0 || rt.task_admission_delay > kMaxAdmissionDelay)
    p.fail("task_admission_delay", std::to_string(rt.task_admission_delay),
           "must be in [0, " + std::to_string(kMaxAdmissionDelay) + "] (steps)");
  read(p, "die_at_step", rt.die_at_step);
  // die_point names a point of the step die_at_step; without die_at_step nothing dies.
  const std::string die_point = p.get<std::string>("die_point", "start");
  const auto point = parseDeathPoint(die_point);
  if (!point)
    p.fail("die_point", die_point, "must be start, maxsum, ready, committed or commanded");
  if (rt.die_at_step >= 0) rt.die_point = *point;
}

void readTransport(const ParamLoader& p, PlannerNodeParams& q) {
  int team = static_cast<int>(q.transport.team);
  read(p, "team", team);
  q.transport.team = static_cast<TeamId>(team);
  q.transport.loss.receive_drop_rate =
      p.getInRange("drop_rate", q.transport.loss.receive_drop_rate, 0.0, 1.0);
  read(p, "lcm_url", q.lcm.url);
  // Team key (issue 13): ~team_key_file, else $DTPP_TEAM_KEY_FILE; none: unauthenticated.
  const std::string key_file = teamKeyFilePath(p.get<std::string>("team_key_file", ""));
  if (!key_file.empty()) q.transport.auth.key = loadTeamKeyFile(key_file);
}

void readNode(const ParamLoader& p, PlannerNodeParams& q) {
  read(p, "record", q.record);
  read(p, "markers", q.markers);
  AgentId lowest = q.robot_id;
  for (const AgentSpec& a : q.scenario.agents) lowest = std::min(lowest, a.id);
  // One world layer per team: every planner holds the same belief, so the lowest id shows it.
  q.world_markers = p.get<bool>("world_markers", q.robot_id == lowest);
  readSeconds(p, "progress_period", q.progress_period, 0.0, 86400.0);
  readSeconds(p, "master_timeout", q.watchdog.master_timeout, 0.5, 3600.0);
  readSeconds(p, "robot_timeout", q.watchdog.robot_timeout, 0.0, 86400.0);
}

}  // namespace

PlannerNodeParams loadPlannerNodeParams(const ParamLoader& p) {
  PlannerNodeParams q;
  q.scenario_path = p.requiredString("scenario");
  q.scenario = loadScenario(q.scenario_path);
  q.scenario_text = fileText(q.scenario_path);
  q.robot_id = p.requiredInt("robot_id");
  if (!q.scenario.agent(q.robot_id))
    p.fail("robot_id", std::to_string(q.robot_id), "the scenario has no agent with this id");
  q.steps = p.get<int>("steps", defaultSteps(q.scenario));
  if (q.steps < 0) p.fail("steps", std::to_string(q.steps), "must be >= 0");
  q.prefetch_steps = p.get<int>("prefetch_steps", 0);
  if (q.prefetch_steps < 0 || q.prefetch_steps > 100000)
    p.fail("prefetch_steps", std::to_string(q.prefetch_steps), "must be in [0, 100000]");
  readPlanner(p, q);
  readRuntime(p, q);
  readTransport(p, q);
  readNode(p, q);
  return q;
}

}  // namespace dtpp
