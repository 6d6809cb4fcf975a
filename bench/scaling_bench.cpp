// bench_scaling (issue 16, "Scaling curves"): how synthesis and the closed-loop step grow.
//
// (1) Synthesis against map size: one task's MOMDP policy (goal and start far apart, tf = the
//     map side, N_u uncertain cells placed seeded on free cells) on random maps 10x10 .. 64x64
//     (20 % obstacles, the same recipe as scripts/make_maps.py) and on the shipped warehouse
//     (161x63, tf = 80): factored PBVI on 1 thread (thread CPU, median of --reps) and on 2
//     threads (wall and process CPU), and the reference solver once (--reference-up-to cells)
//     with the old/new CPU ratio and the largest value difference at the start.
// (2) The closed loop against fleet size: warehouse_50_robots.yaml with its first R robots and
//     min(20, R) live tasks, --steps steps: per step thread CPU split into policy synthesis
//     (PolicyLibrary) and the rest (allocation + local resolution), medians and totals.
//     Also the distribution of Obtain_partition component sizes (robots resolved together).
// (3) The decentralized team against fleet size: R PlannerRuntime threads over one MemoryBus and
//     a KinematicWorld (the in-process team of the fault tests) on random maps 10x10 .. 64x64
//     and the warehouse, --team-tasks live tasks, --team-steps steps. Per robot and step: thread
//     CPU (synthesis included; "steady" = steps in which the robot made no policy) and the
//     bytes / messages it published (TransportStats), all channels and heartbeats apart
//     (heartbeats are timer-driven: their volume follows wall time, not the protocol).
//
//   bench_scaling [--reps 3] [--steps 40] [--reference-up-to 4096] [--json FILE] [--loop-only]
//                 [--team-only] [--team-steps 8] [--team-tasks 2] [--team-robots 2,5,10,20,50]
//                 [--team-maps 10,16,32,64,warehouse] [--no-team] [--team-hosting both]
//     --team-hosting both runs every team with value hosting ("hosted": each task's host alone
//     synthesizes it) and without ("all": every robot synthesizes every task), side by side.

#include <time.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <deque>
#include <fstream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <random>
#include <thread>

#include "bench_clock.hpp"
#include "dtpp/comm/memory_transport.hpp"
#include "dtpp/core/loop/closed_loop.hpp"
#include "dtpp/core/scenario_models.hpp"
#include "dtpp/core/task_synthesis.hpp"
#include "dtpp/runtime/kinematic_world.hpp"
#include "dtpp/runtime/planner_runtime.hpp"

namespace {

using namespace dtpp;

using bench::median;
using bench::processCpuSeconds;
using bench::threadCpuSeconds;
std::string sourceDir() {
  return bench::sourceDir(__FILE__);
}
double threadCpu() {
  return threadCpuSeconds();
}
double processCpu() {
  return processCpuSeconds();
}
double wall() {
  return bench::wallSeconds();
}

// BFS distances over free cells from `from` (-1 unreachable).
std::vector<int> distances(const GridWorld& w, StateId from) {
  std::vector<int> d(w.numStates(), -1);
  std::deque<StateId> q{from};
  d[from] = 0;
  while (!q.empty()) {
    const StateId s = q.front();
    q.pop_front();
    for (ActionId a = 0; a < 4; ++a) {
      const StateId n = w.stateOf(actionTarget(w.cellOf(s), a));
      if (n >= 0 && d[n] < 0) d[n] = d[s] + 1, q.push_back(n);
    }
  }
  return d;
}

// Random map (largest free component kept) with `nu` uncertain cells on free cells.
GridWorld randomWorld(int n, int nu, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<CellKind> kinds(static_cast<size_t>(n) * n, CellKind::kFree);
  for (auto& k : kinds)
    if (rng() % 5 == 0) k = CellKind::kObstacle;
  const GridWorld tmp(n, n, kinds, std::vector<bool>(kinds.size()),
                      std::vector<double>(kinds.size(), 0.5));
  StateId best = 0;
  std::vector<int> best_d;
  for (StateId s = 0; s < tmp.numStates(); s += std::max(1, tmp.numStates() / 8)) {
    const auto d = distances(tmp, s);
    if (std::count_if(d.begin(), d.end(), [](int x) { return x >= 0; }) >
        std::count_if(best_d.begin(), best_d.end(), [](int x) { return x >= 0; }))
      best = s, best_d = d;
  }
  (void)best;
  for (StateId s = 0; s < tmp.numStates(); ++s)
    if (best_d[s] < 0)
      kinds[static_cast<size_t>(tmp.cellOf(s).y) * n + tmp.cellOf(s).x] = CellKind::kObstacle;
  for (int placed = 0; placed < nu;) {
    auto& k = kinds[rng() % kinds.size()];
    if (k == CellKind::kFree) k = CellKind::kUncertain, ++placed;
  }
  return GridWorld(n, n, kinds, std::vector<bool>(kinds.size()),
                   std::vector<double>(kinds.size(), 0.5));
}

// Goal: the free cell farthest (within tf) from the start = the first free cell.
std::pair<StateId, StateId> startAndGoal(const GridWorld& w, int tf) {
  StateId start = 0;
  while (w.kind(w.cellOf(start)) != CellKind::kFree) ++start;
  const auto d = distances(w, start);
  StateId goal = start;
  for (StateId s = 0; s < w.numStates(); ++s)
    if (d[s] >= 0 && d[s] <= tf * 3 / 4 && d[s] > d[goal] && w.kind(w.cellOf(s)) == CellKind::kFree)
      goal = s;
  return {start, goal};
}

nlohmann::json synthesisCase(const std::string& label, const GridWorld& w, int tf, int reps,
                             bool reference) {
  const GridModelParams params;
  const Momdp m = buildGridMomdp(w, params);
  const auto [start, goal] = startAndGoal(w, tf);
  const Belief prior = priorBelief(w);
  SynthesisOptions one, two, ref;
  two.threads = 2;
  ref.algorithm = PbviAlgorithm::kReference;
  std::vector<double> cpu1, wall2, cpu2;
  PolicyValue v;
  for (int r = 0; r < reps; ++r) {
    double c = threadCpu();
    const auto p = synthesizeMomdpPolicy(m, {goal}, tf, prior, {}, one);
    cpu1.push_back(threadCpu() - c);
    v = p->evaluate(tf, start, prior);
    const double t = wall(), pc = processCpu();
    synthesizeMomdpPolicy(m, {goal}, tf, prior, {}, two);
    wall2.push_back(wall() - t);
    cpu2.push_back(processCpu() - pc);
  }
  nlohmann::json j = {{"case", label},
                      {"states", m.numStates()},
                      {"uncertain", w.numUncertain()},
                      {"tf", tf},
                      {"factored_cpu_s", median(cpu1)},
                      {"factored_2t_wall_s", median(wall2)},
                      {"factored_2t_cpu_s", median(cpu2)},
                      {"V_G", v.reach_probability},
                      {"V_J", v.value_cost}};
  std::printf("| %s | %d | %d | %d | %.3f | %.3f / %.3f |", label.c_str(), m.numStates(),
              w.numUncertain(), tf, median(cpu1), median(wall2), median(cpu2));
  if (reference) {
    const double c = threadCpu();
    const auto p = synthesizeMomdpPolicy(m, {goal}, tf, prior, {}, ref);
    const double rc = threadCpu() - c;
    const PolicyValue rv = p->evaluate(tf, start, prior);
    const double dv = std::max(std::abs(rv.reach_probability - v.reach_probability),
                               std::abs(rv.value_cost - v.value_cost));
    j["reference_cpu_s"] = rc;
    j["max_value_difference"] = dv;
    std::printf(" %.2f | %.0fx | %.1e |", rc, rc / median(cpu1), dv);
  } else {
    std::printf(" - | - | - |");
  }
  std::printf(" %.6f / %.4f |\n", v.reach_probability, v.value_cost);
  return j;
}

nlohmann::json loopCase(const Scenario& full, int robots, int steps) {
  Scenario s = full;
  s.agents.resize(robots);
  s.task_generator->tasks_alive = std::min(20, robots);
  s.task_generator->candidates.clear();
  const ScenarioModels models(s);
  PolicyLibrary lib(models.planning, s.world, synthesisOptions(s.planner));
  ClosedLoopOptions o;
  o.planner = plannerOptions(s.planner);
  ClosedLoop loop(s, models.planning, models.execution, lib, o);
  std::vector<double> warm, synth_steps, all;
  double synth_total = 0.0;
  int collisions = 0;
  std::map<size_t, long> cluster_sizes;  // Obtain_partition component size -> count over steps
  double c0 = threadCpu(), s0 = lib.synthesisSeconds();
  loop.start();
  for (int t = 0; t < steps; ++t) {
    const double c = threadCpu(), sy = lib.synthesisSeconds();
    const TraceStep rec = loop.step();
    const double dc = threadCpu() - c, ds = lib.synthesisSeconds() - sy;
    collisions += rec.vertex_collisions + rec.swap_collisions;
    for (const auto& c : loop.currentPlan().components) ++cluster_sizes[c.size()];
    all.push_back(dc);
    if (ds > 0.0)
      synth_steps.push_back(ds);
    else
      warm.push_back(dc);
  }
  synth_total = lib.synthesisSeconds() - s0;
  const double total = threadCpu() - c0;
  std::printf("| %d | %d | %.1f | %.1f | %d | %.2f | %.2f | %.2f | %d | %d |\n", robots,
              std::min(20, robots), 1e3 * median(warm), 1e3 * median(all), lib.synthesized(),
              lib.synthesized() ? synth_total / lib.synthesized() : 0.0, synth_total, total,
              loop.summary().tasks_paid, collisions);
  std::string hist;
  nlohmann::json jh = nlohmann::json::object();
  for (const auto& [size, count] : cluster_sizes) {
    hist += (hist.empty() ? "" : ", ") + std::to_string(size) + ": " + std::to_string(count);
    jh[std::to_string(size)] = count;
  }
  std::printf("  cluster sizes (robots per local-resolution component: count over %d steps): %s\n",
              steps, hist.c_str());
  return {{"robots", robots},
          {"cluster_sizes", jh},
          {"tasks_alive", std::min(20, robots)},
          {"warm_step_ms_median", 1e3 * median(warm)},
          {"step_ms_median", 1e3 * median(all)},
          {"policies", lib.synthesized()},
          {"synthesis_s_total", synth_total},
          {"cpu_s_total", total},
          {"collisions", collisions},
          {"tasks_paid", loop.summary().tasks_paid},
          {"steps", steps}};
}

// ---------------------------------------------------------------------------------------------
// (3) The decentralized team over the memory transport.

// `template_s` (planner and model settings) on `world` with `robots` robots on seeded distinct
// free cells and a generator of `tasks` live tasks with horizons [h_min, h_max].
Scenario teamScenario(const Scenario& template_s, const GridWorld& world, int robots, int tasks,
                      int h_min, int h_max, std::uint64_t seed) {
  Scenario s = template_s;
  s.world = world;
  s.tasks.clear();
  s.agents.clear();
  std::vector<StateId> free;
  for (StateId st = 0; st < world.numStates(); ++st)
    if (world.kind(world.cellOf(st)) == CellKind::kFree) free.push_back(st);
  std::shuffle(free.begin(), free.end(), std::mt19937_64(seed));
  for (int i = 0; i < robots && i < static_cast<int>(free.size()); ++i)
    s.agents.push_back({i, world.cellOf(free[i]), "segway"});
  TaskGeneratorSpec g = template_s.task_generator.value_or(TaskGeneratorSpec{});
  g.tasks_alive = tasks;
  g.horizon_min = h_min;
  g.horizon_max = h_max;
  g.candidates.clear();
  s.task_generator = g;
  return s;
}

struct RobotSteps {  // one robot's per-step figures
  std::vector<double> cpu, wall;
  std::vector<int> synthesized;
  std::vector<std::uint64_t> bytes, msgs, hb_bytes, hb_msgs, maxsum_bytes, rx_bytes;
  std::array<std::uint64_t, kNumTeamChannels> channel_bytes{}, channel_msgs{};  // whole run
  int mismatches = 0;
  std::string error;
};

int g_resend_ms = 20;         // RuntimeOptions::resend_period of the team (--team-resend-ms)
bool g_value_hosting = true;  // RuntimeOptions::value_hosting of the case being run

void runRobot(const Scenario& s, const ScenarioModels& m, KinematicWorld& world,
              const std::shared_ptr<MemoryBus>& bus, AgentId id, int steps, RobotSteps& out) {
  try {
    TransportConfig cfg;
    cfg.team = 16;
    cfg.self_id = id;
    cfg.fingerprint = 0x5ca1e;
    cfg.queue_capacity = 1 << 16;  // 50 senders: keep overflow out of the volume figures
    for (const AgentSpec& a : s.agents) cfg.limits.agents.push_back(a.id);
    cfg.limits.grid_width = s.world.width();
    cfg.limits.grid_height = s.world.height();
    MemoryTransport transport(bus, cfg);
    PolicyLibrary library(m.planning, s.world, synthesisOptions(s.planner));
    KinematicRobotLink link(world, id);
    ClosedLoopOptions o;
    o.seed = 16;
    o.planner = plannerOptions(s.planner);
    RuntimeOptions r;
    // 50 robots synthesizing on 2 busy cores: a peer may be silent for minutes in a step.
    r.member_timeout = std::chrono::milliseconds(900000);
    r.startup_timeout = std::chrono::milliseconds(900000);
    r.start = StartMode::kFresh;
    r.resend_period = std::chrono::milliseconds(g_resend_ms);
    r.value_hosting = g_value_hosting;
    PlannerRuntime planner(s, m.planning, m.execution, library, id, transport, link, o, r);
    TransportStats last = transport.stats();
    double cpu = threadCpu();
    int made = library.newPolicies();
    planner.run(steps, [&](const RuntimeStepRecord& rec) {
      const TransportStats now = transport.stats();
      const ChannelCounters a = now.total(), b = last.total();
      const ChannelCounters &ha = now[TeamChannel::kHeartbeat], &hb = last[TeamChannel::kHeartbeat];
      out.cpu.push_back(threadCpu() - cpu);
      out.wall.push_back(rec.step_seconds);
      out.synthesized.push_back(library.newPolicies() - made);
      out.bytes.push_back(a.published_bytes - b.published_bytes);
      out.msgs.push_back(a.published - b.published);
      out.hb_bytes.push_back(ha.published_bytes - hb.published_bytes);
      out.hb_msgs.push_back(ha.published - hb.published);
      out.maxsum_bytes.push_back(now[TeamChannel::kMaxSum].published_bytes -
                                 last[TeamChannel::kMaxSum].published_bytes);
      out.rx_bytes.push_back(a.received_bytes - b.received_bytes);
      last = now, cpu = threadCpu(), made = library.newPolicies();
    });
    out.mismatches = planner.digestMismatches();
    for (TeamChannel c : kAllTeamChannels) {
      out.channel_bytes[channelIndex(c)] = transport.stats()[c].published_bytes;
      out.channel_msgs[channelIndex(c)] = transport.stats()[c].published;
    }
  } catch (const std::exception& e) {
    out.error = e.what();
  }
}

double meanOf(const std::vector<double>& v) {
  double t = 0.0;
  for (double x : v) t += x;
  return v.empty() ? 0.0 : t / v.size();
}

// Per robot-step figures over every robot and step: medians, means and team totals.
nlohmann::json summarizeTeam(const std::string& label, const std::vector<RobotSteps>& rs,
                             int steps) {
  std::vector<double> steady, all, wall, bytes, msgs, proto, proto_msgs, maxsum, rx, synth;
  int errors = 0, mismatches = 0, made = 0;
  for (const RobotSteps& r : rs) {
    errors += !r.error.empty();
    mismatches += r.mismatches;
    for (size_t t = 0; t < r.cpu.size(); ++t) {
      all.push_back(r.cpu[t]);
      (r.synthesized[t] ? synth : steady).push_back(r.cpu[t]);
      made += r.synthesized[t];
      wall.push_back(r.wall[t]);
      bytes.push_back(r.bytes[t]);
      msgs.push_back(r.msgs[t]);
      proto.push_back(r.bytes[t] - r.hb_bytes[t]);
      proto_msgs.push_back(r.msgs[t] - r.hb_msgs[t]);
      maxsum.push_back(r.maxsum_bytes[t]);
      rx.push_back(r.rx_bytes[t]);
    }
  }
  const int n = static_cast<int>(rs.size());
  nlohmann::json j = {{"case", label},
                      {"robots", n},
                      {"steps", steps},
                      {"robot_steps", all.size()},
                      {"errors", errors},
                      {"digest_mismatches", mismatches},
                      {"policies_per_robot", double(made) / n},
                      {"cpu_ms_steady_median", 1e3 * median(steady)},
                      {"cpu_ms_mean", 1e3 * meanOf(all)},
                      {"synthesis_step_cpu_ms_median", synth.empty() ? 0.0 : 1e3 * median(synth)},
                      {"step_wall_ms_median", 1e3 * median(wall)},
                      {"bytes_per_robot_step", meanOf(bytes)},
                      {"msgs_per_robot_step", meanOf(msgs)},
                      {"protocol_bytes_per_robot_step", meanOf(proto)},
                      {"protocol_msgs_per_robot_step", meanOf(proto_msgs)},
                      {"maxsum_bytes_per_robot_step", meanOf(maxsum)},
                      {"received_bytes_per_robot_step", meanOf(rx)}};
  j["team_bytes_per_step"] = n * meanOf(bytes);
  j["resend_period_ms"] = g_resend_ms;
  j["value_hosting"] = g_value_hosting;
  nlohmann::json per = nlohmann::json::object();  // per channel, per robot-step
  for (TeamChannel c : kAllTeamChannels) {
    double b = 0, k = 0;
    for (const RobotSteps& r : rs)
      b += r.channel_bytes[channelIndex(c)], k += r.channel_msgs[channelIndex(c)];
    per[teamChannelName(0, c).substr(7)] = {{"bytes", b / std::max<size_t>(1, all.size())},
                                            {"msgs", k / std::max<size_t>(1, all.size())}};
  }
  j["per_channel_per_robot_step"] = per;
  std::printf(
      "| %s | %d | %d | %.1f | %.2f | %.1f | %.0f | %.0f | %.1f | %.0f | %.1f | %.0f | %.0f | %.0f "
      "| %d / %d |\n",
      label.c_str(), n, steps, double(made) / n, 1e3 * median(steady), 1e3 * meanOf(all),
      1e3 * median(wall), meanOf(bytes), meanOf(msgs), meanOf(proto), meanOf(proto_msgs),
      meanOf(maxsum), n * meanOf(bytes), meanOf(rx), errors, mismatches);
  return j;
}

nlohmann::json teamCase(const std::string& label, const Scenario& s, int steps) {
  const ScenarioModels m(s);
  KinematicWorld world(s, 16);
  auto bus = std::make_shared<MemoryBus>();
  std::vector<RobotSteps> rs(s.agents.size());
  std::vector<std::thread> threads;
  for (size_t i = 0; i < s.agents.size(); ++i)
    threads.emplace_back([&, i] { runRobot(s, m, world, bus, s.agents[i].id, steps, rs[i]); });
  for (auto& t : threads) t.join();
  for (const RobotSteps& r : rs)
    if (!r.error.empty()) std::printf("  error: %s\n", r.error.c_str());
  return summarizeTeam(label, rs, steps);
}

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s + ",")
    if (c == ',') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  return out;
}

// The team cases: every map of `maps` ("10".."64" random n x n, "warehouse") with every robot
// count of `robots` that leaves at least 4 free cells per robot.
// `hosting`: "on", "off" or "both" (value hosting on, then off, side by side in one run).
nlohmann::json teamCases(const Scenario& wh, const std::string& maps, const std::string& robots,
                         int tasks, int steps, const std::string& hosting) {
  nlohmann::json out = nlohmann::json::array();
  std::printf(
      "\n## Decentralized team against fleet size (PlannerRuntime threads, MemoryTransport, %d "
      "live tasks, %d steps)\n\n| map | robots | steps | policies / robot | CPU ms / robot-step "
      "(steady, median) | CPU ms / robot-step (mean, synthesis incl.) | step wall ms (median) | "
      "bytes / robot-step | msgs / robot-step | bytes w/o heartbeats | msgs w/o heartbeats | "
      "max-sum bytes | team bytes / step | received bytes / robot-step | errors / digest "
      "mismatches |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n",
      tasks, steps);
  for (const std::string& map : splitList(maps)) {
    const bool is_wh = map == "warehouse";
    const int n = is_wh ? 0 : std::stoi(map);
    const GridWorld w = is_wh ? wh.world : randomWorld(n, 4, 100 + n);
    const std::string label = is_wh ? "warehouse 161x63" : map + "x" + map;
    const int h_min = is_wh ? 40 : std::max(5, n / 2), h_max = is_wh ? 80 : n;
    int free = 0;
    for (StateId st = 0; st < w.numStates(); ++st) free += w.kind(w.cellOf(st)) == CellKind::kFree;
    for (const std::string& r : splitList(robots)) {
      const int nr = std::stoi(r);
      if (nr * 4 > free) continue;
      const Scenario s = teamScenario(wh, w, nr, tasks, h_min, h_max, 7 + nr);
      for (bool on : {true, false}) {
        if (hosting != "both" && (hosting == "on") != on) continue;
        g_value_hosting = on;
        out.push_back(teamCase(label + (on ? " hosted" : " all"), s, steps));
      }
    }
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Synthesis and closed-loop step against map and fleet size (issue 16)."};
  int reps = 3, steps = 40, reference_up_to = 4096;
  bool loop_only = false, team_only = false, no_team = false;
  int team_steps = 8, team_tasks = 2;
  std::string json_path, team_robots = "2,5,10,20,50", team_maps = "10,16,32,64,warehouse";
  app.add_option("--reps", reps, "repetitions of each synthesis");
  app.add_option("--steps", steps, "closed-loop steps per fleet size");
  app.add_option("--reference-up-to", reference_up_to,
                 "run the reference solver up to this many states");
  app.add_option("--json", json_path, "write the results as JSON");
  app.add_flag("--loop-only", loop_only, "skip the synthesis part");
  app.add_flag("--team-only", team_only, "only the decentralized team part");
  app.add_flag("--no-team", no_team, "skip the decentralized team part");
  app.add_option("--team-steps", team_steps, "steps of each decentralized team");
  app.add_option("--team-tasks", team_tasks, "live tasks of each decentralized team");
  app.add_option("--team-robots", team_robots, "team sizes, comma-separated");
  app.add_option("--team-maps", team_maps, "maps: side of a random map or 'warehouse'");
  app.add_option("--team-resend-ms", g_resend_ms, "the team's resend period (default 20 ms)");
  std::string team_hosting = "both";
  app.add_option("--team-hosting", team_hosting, "value hosting: on, off or both (default)")
      ->check(CLI::IsMember({"on", "off", "both"}));
  CLI11_PARSE(app, argc, argv);
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  nlohmann::json out = {{"synthesis", nlohmann::json::array()},
                        {"loop", nlohmann::json::array()},
                        {"team", nlohmann::json::array()}};
  const Scenario wh = loadScenario(sourceDir() + "/scenarios/warehouse_50_robots.yaml");
  if (team_only) loop_only = true;
  std::printf(
      "## Synthesis against map size\n\n| map | states | N_u | tf | factored CPU s (1 thread) | "
      "2 threads wall / CPU s | reference CPU s | old/new | max dV | V_G / V_J "
      "|\n|---|---|---|---|---|---|---|---|---|---|\n");
  for (int n : {10, 16, 32, 48, 64}) {
    if (loop_only) break;
    const GridWorld w = randomWorld(n, 4, 100 + n);
    out["synthesis"].push_back(
        synthesisCase("random " + std::to_string(n) + "x" + std::to_string(n), w, n, reps,
                      w.numStates() <= reference_up_to));
  }
  if (!loop_only) {
    const GridWorld w6 = randomWorld(64, 6, 164);
    out["synthesis"].push_back(synthesisCase("random 64x64", w6, 64, reps, false));
    out["synthesis"].push_back(synthesisCase("warehouse 161x63", wh.world, 80, reps, false));
  }
  if (!team_only)
    std::printf(
        "\n## Closed loop against fleet size (warehouse 161x63, %d steps)\n\n| robots | live tasks "
        "| "
        "warm step ms (median) | step ms (median) | policies | s / policy | synthesis s | CPU s | "
        "tasks paid | collisions |\n"
        "|---|---|---|---|---|---|---|---|---|---|\n",
        steps);
  for (int r : {2, 5, 10, 20, 50})
    if (!team_only) out["loop"].push_back(loopCase(wh, r, steps));
  if (!no_team)
    out["team"] = teamCases(wh, team_maps, team_robots, team_tasks, team_steps, team_hosting);
  if (!json_path.empty()) std::ofstream(json_path) << out.dump(1) << "\n";
  return 0;
}
