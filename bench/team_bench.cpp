// Decentralized team benchmark (issue 6, "What it must show"): the wall time of one planning step
// (barrier + max-sum + local resolution, RuntimeStepRecord::step_seconds) of teams of 2, 4 and 8
// robot processes talking LCM (udpm, ttl=0) on loopback, the max-sum iterations and bytes per
// step, and the LCM round trip measured in the same run, before the team (idle) and during it
// (paced pings on another port).
//
// Process layout per team size N (everything forked by this process, which is the world):
//   - this process runs the KinematicWorld and talks to each robot over its own
//     socketpair(AF_UNIX, SOCK_SEQPACKET): the robot sends its command of step t, the world
//     answers with the arrival (cell, observation) once every robot has commanded. No LCM here.
//   - N robot processes, each with its own LcmTransport, PolicyLibrary and PlannerRuntime; their
//     step records come back over the same socketpair.
//   - a pinger and an echo process on a second LCM port measure the round trip.
// Must run inside the private network namespace:
//   launch_scripts/netns_run.sh <build>/devel/lib/dtpp/bench_team [--steps 60] [--robots 2,4,8]

#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "bench_clock.hpp"
#include "dtpp/comm/lcm_transport.hpp"
#include "dtpp/comm/multicast_route.hpp"
#include "dtpp/core/error.hpp"
#include "dtpp/core/scenario_models.hpp"
#include "dtpp/core/task_synthesis.hpp"
#include "dtpp/runtime/kinematic_world.hpp"
#include "dtpp/runtime/planner_runtime.hpp"

#ifndef DTPP_BENCH_DATA_DIR
#define DTPP_BENCH_DATA_DIR "bench/data"
#endif

namespace {

using namespace dtpp;
using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

constexpr std::int32_t kStopStep = 999999;
constexpr std::int64_t kFingerprint = 0x7eab;

// ---------------------------------------------------------------------------------------------
// World <-> robot wire format (one fixed-size datagram per message on a SOCK_SEQPACKET pair).

enum WireKind : std::int32_t { kCommand = 1, kArrival = 2, kRecord = 3, kDone = 4, kError = 5 };

struct Wire {
  std::int32_t kind = 0;
  std::int32_t robot = 0;
  std::int32_t t = 0;
  std::int32_t action = 0;                     // kCommand, kRecord
  std::int32_t x = 0, y = 0, observation = 0;  // kArrival; x, y also the cell of a kRecord
  std::int32_t commitment = -1;                // kRecord; -1 = none
  std::int32_t iterations = 0;                 // kRecord: max-sum iterations
  std::int32_t digests_agree = 1;              // kRecord; kDone: digest mismatches
  std::int32_t synthesized = 0;                // kRecord: policies synthesized during the step
  std::int64_t maxsum_bytes = 0;   // kRecord: max-sum payload bytes published barrier..command
  std::int64_t maxsum_msgs = 0;    // kRecord: max-sum batches published barrier..command
  std::int64_t all_bytes = 0;      // kRecord: payload bytes of all channels barrier..command
  std::int64_t sequence_gaps = 0;  // kDone: messages the robot saw missing (loss estimate)
  std::int64_t dropped = 0;        // kDone: received buffers dropped by the checks
  double step_seconds = 0.0;       // kRecord
  double cpu_seconds = 0.0;        // kRecord: robot process CPU time since its previous record
  double synthesis_seconds = 0.0;  // kRecord: policy synthesis inside the step
  double expected_pure_reward = 0.0;
  char text[256] = {};  // kError
};

void sendWire(int fd, const Wire& w) {
  if (send(fd, &w, sizeof w, MSG_NOSIGNAL) != static_cast<ssize_t>(sizeof w))
    throw std::runtime_error(std::string("socket send failed: ") + std::strerror(errno));
}

// ---------------------------------------------------------------------------------------------
// Helpers.

struct Summary {
  std::size_t n = 0;
  double median = 0, p90 = 0, max = 0;
};

Summary summarize(std::vector<double> v) {
  Summary s;
  s.n = v.size();
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  const auto at = [&](double q) { return v[static_cast<std::size_t>(q * (v.size() - 1) + 0.5)]; };
  s.median = at(0.5);
  s.p90 = at(0.9);
  s.max = v.back();
  return s;
}

std::string loadAverage() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a + " " + b + " " + c;
}

std::string cpuModel() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}

bool writeAll(int fd, const void* data, std::size_t size) {
  const auto* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = write(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

bool readAll(int fd, void* data, std::size_t size) {
  auto* p = static_cast<char*>(data);
  while (size > 0) {
    const ssize_t n = read(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

bool writeSamples(int fd, const std::vector<double>& v) {
  const std::uint64_t n = v.size();
  return writeAll(fd, &n, sizeof n) && writeAll(fd, v.data(), n * sizeof(double));
}

bool readSamples(int fd, std::vector<double>* v) {
  std::uint64_t n = 0;
  if (!readAll(fd, &n, sizeof n) || n > (1u << 24)) return false;
  v->resize(n);
  return readAll(fd, v->data(), n * sizeof(double));
}

// A child must never outlive the benchmark: it dies with its parent and after `seconds`.
void childGuard(unsigned seconds) {
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  alarm(seconds);
}

TransportConfig transportConfig(TeamId team, AgentId self, const std::vector<AgentId>& agents) {
  TransportConfig c;
  c.team = team;
  c.self_id = self;
  c.fingerprint = kFingerprint;
  c.limits.agents = agents;
  return c;
}

// ---------------------------------------------------------------------------------------------
// LCM round trip: an echo process and a pinger on their own port and team.

struct PingSetup {
  std::string url;
  TeamId team = 0;
  int batch_entries = 1;  // entries of the max-sum batch that is echoed
};

dtpp_lcm::maxsum_batch_t pingBatch(int entries) {
  dtpp_lcm::maxsum_batch_t b{};
  b.iteration = 1;
  b.decision = INT32_MIN;
  for (int k = 0; k < entries; ++k) {
    dtpp_lcm::maxsum_entry_t e{};
    e.kind = dtpp_lcm::maxsum_entry_t::KIND_R;
    e.receiver = 1;
    e.task = k;
    e.values = {-1.25 * k, 0.5 * k};
    b.entries.push_back(e);
  }
  normalizeCounts(b);
  return b;
}

[[noreturn]] void echoChild(const PingSetup& setup) {
  childGuard(1800);
  try {
    LcmTransportOptions o;
    o.url = setup.url;
    LcmTransport t(transportConfig(setup.team, 1, {0, 1}), o);
    bool stop = false;
    t.subscribe<dtpp_lcm::heartbeat_t>([&](const dtpp_lcm::heartbeat_t& m) {
      if (m.step == kStopStep) stop = true;
      t.publish(m);
    });
    t.subscribe<dtpp_lcm::maxsum_batch_t>([&](const dtpp_lcm::maxsum_batch_t& m) { t.publish(m); });
    t.spinUntil([&] { return stop; }, milliseconds(1700000));
    _exit(0);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_team echo: %s\n", e.what());
    _exit(2);
  }
}

// One round trip of `msg` (its step is overwritten); microseconds, or nullopt when lost.
template <class Msg>
std::optional<double> roundTrip(LcmTransport& t, Msg msg, std::int32_t* next_step,
                                const std::int32_t* last_reply) {
  msg.step = (*next_step)++;
  const auto t0 = Clock::now();
  t.publish(msg);
  if (!t.spinUntil([&] { return *last_reply == msg.step; }, milliseconds(1000))) return {};
  return std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
}

// Pinger. Idle mode (period_ms == 0): 100 warm-up trips, then `count` heartbeat and `count`
// batch round trips back to back. Paced mode: one batch round trip every period_ms until the
// parent writes a byte on `fd`. Results (heartbeat samples, batch samples, lost) go to `fd`.
[[noreturn]] void pingChild(const PingSetup& setup, int fd, int count, int period_ms) {
  childGuard(1800);
  int rc = 0;
  try {
    LcmTransportOptions o;
    o.url = setup.url;
    LcmTransport t(transportConfig(setup.team, 0, {0, 1}), o);
    std::int32_t last_heartbeat = -1, last_batch = -1, next_step = 10;
    bool up = false;
    t.subscribe<dtpp_lcm::heartbeat_t>([&](const dtpp_lcm::heartbeat_t& m) {
      last_heartbeat = m.step;
      up = true;
    });
    t.subscribe<dtpp_lcm::maxsum_batch_t>(
        [&](const dtpp_lcm::maxsum_batch_t& m) { last_batch = m.step; });
    for (int i = 0; i < 200 && !up; ++i) {
      dtpp_lcm::heartbeat_t h{};
      h.step = 1;
      t.publish(h);
      t.spinUntil([&] { return up; }, milliseconds(50));
    }
    if (!up) throw std::runtime_error("echo process did not answer");
    const dtpp_lcm::heartbeat_t beat{};
    const auto batch = pingBatch(setup.batch_entries);
    std::vector<double> heartbeat_us, batch_us;
    double lost = 0;
    for (int i = 0; i < 100; ++i) roundTrip(t, beat, &next_step, &last_heartbeat);
    if (period_ms == 0) {
      for (int i = 0; i < count; ++i) {
        if (auto us = roundTrip(t, beat, &next_step, &last_heartbeat))
          heartbeat_us.push_back(*us);
        else
          ++lost;
      }
      for (int i = 0; i < count; ++i) {
        if (auto us = roundTrip(t, batch, &next_step, &last_batch))
          batch_us.push_back(*us);
        else
          ++lost;
      }
    } else {
      while (true) {
        pollfd p{fd, POLLIN, 0};
        if (poll(&p, 1, period_ms) != 0) break;  // stop byte (or error)
        if (auto us = roundTrip(t, batch, &next_step, &last_batch))
          batch_us.push_back(*us);
        else
          ++lost;
      }
      char stop = 0;
      if (read(fd, &stop, 1) < 0) rc = 3;
    }
    if (!writeSamples(fd, heartbeat_us) || !writeSamples(fd, batch_us) || !writeSamples(fd, {lost}))
      rc = 3;
    dtpp_lcm::heartbeat_t done{};
    done.step = kStopStep;
    for (int i = 0; i < 5; ++i) {
      t.publish(done);
      t.poll(milliseconds(2));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_team pinger: %s\n", e.what());
    rc = 2;
  }
  _exit(rc);
}

struct PingRun {
  pid_t pinger = -1, echo = -1;
  int fd = -1;
};

PingRun startPing(const PingSetup& setup, int count, int period_ms) {
  int sv[2];
  if (socketpair(AF_UNIX, SOCK_STREAM, 0, sv) != 0) throw std::runtime_error("socketpair failed");
  PingRun run;
  run.echo = fork();
  if (run.echo == 0) {
    close(sv[0]);
    close(sv[1]);
    echoChild(setup);
  }
  run.pinger = fork();
  if (run.pinger == 0) {
    close(sv[0]);
    pingChild(setup, sv[1], count, period_ms);
  }
  close(sv[1]);
  run.fd = sv[0];
  return run;
}

struct PingResult {
  std::vector<double> heartbeat_us, batch_us;
  int lost = 0;
  bool ok = false;
};

// Stops a paced pinger (stop = true) or waits for an idle one, and collects its samples.
PingResult finishPing(PingRun& run, bool stop) {
  if (stop) {
    const char byte = 1;
    writeAll(run.fd, &byte, 1);
  }
  PingResult r;
  std::vector<double> lost;
  r.ok = readSamples(run.fd, &r.heartbeat_us) && readSamples(run.fd, &r.batch_us) &&
         readSamples(run.fd, &lost) && lost.size() == 1;
  if (r.ok) r.lost = static_cast<int>(lost[0]);
  close(run.fd);
  int status = 0;
  waitpid(run.pinger, &status, 0);
  r.ok = r.ok && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  // The echo stops on the pinger's stop heartbeats; if it missed all of them, end it.
  for (int i = 0; i < 200; ++i) {
    if (waitpid(run.echo, &status, WNOHANG) == run.echo) return r;
    std::this_thread::sleep_for(milliseconds(10));
  }
  kill(run.echo, SIGKILL);
  waitpid(run.echo, &status, 0);
  return r;
}

// ---------------------------------------------------------------------------------------------
// The team.

struct Models : ScenarioModels {
  Scenario scenario;
  explicit Models(const std::string& path) : Models(loadScenario(path)) {}
  explicit Models(Scenario s) : ScenarioModels(s), scenario(std::move(s)) {}
};

std::vector<AgentId> agentIds(const Scenario& s) {
  std::vector<AgentId> ids;
  for (const AgentSpec& a : s.agents) ids.push_back(a.id);
  return ids;
}

struct TrafficSnapshot {
  std::uint64_t maxsum_bytes = 0, maxsum_msgs = 0, all_bytes = 0;
  static TrafficSnapshot of(const TeamTransport& t) {
    TrafficSnapshot s;
    s.maxsum_bytes = t.stats()[TeamChannel::kMaxSum].published_bytes;
    s.maxsum_msgs = t.stats()[TeamChannel::kMaxSum].published;
    s.all_bytes = t.stats().total().published_bytes;
    return s;
  }
};

// RobotLink over the socketpair to the world process. When the arrival of step t is handed to
// the runtime, the runtime starts step t + 1 at once: that is where the traffic of a planning
// step starts, so the link takes the transport snapshot there.
class SocketRobotLink final : public RobotLink {
 public:
  SocketRobotLink(int fd, AgentId id, const TeamTransport& transport, TrafficSnapshot* start)
      : fd_(fd), id_(id), transport_(transport), start_(start) {}

  void command(Time t, const Cell&, ActionId action, const Cell&) override {
    Wire w;
    w.kind = kCommand;
    w.robot = id_;
    w.t = t;
    w.action = action;
    sendWire(fd_, w);
  }

  std::optional<RobotArrival> arrival(Time t) override {
    while (true) {
      Wire w;
      const ssize_t n = recv(fd_, &w, sizeof w, MSG_DONTWAIT);
      if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) break;
      if (n == 0) throw std::runtime_error("world process closed the socket");
      if (n != static_cast<ssize_t>(sizeof w) || w.kind != kArrival)
        throw std::runtime_error("bad message from the world process");
      arrivals_[w.t] = {w.t, {w.x, w.y}, w.observation};
    }
    auto it = arrivals_.find(t);
    if (it == arrivals_.end()) return std::nullopt;
    if (t != snapshot_t_) {
      *start_ = TrafficSnapshot::of(transport_);
      snapshot_t_ = t;
    }
    return it->second;
  }

 private:
  int fd_;
  AgentId id_;
  const TeamTransport& transport_;
  TrafficSnapshot* start_;
  std::map<Time, RobotArrival> arrivals_;
  Time snapshot_t_ = -1;
};

struct TeamSetup {
  std::string url;
  TeamId team = 0;
  int steps = 0;
  std::uint64_t seed = 1;
  int child_timeout_s = 1800;
  bool auth = false;          // sign and check every message with a team key (issue 13)
  int prefetch_steps = 0;     // > 0: policies synthesized ahead on a worker thread (issue 16)
  bool value_hosting = true;  // RuntimeOptions::value_hosting (issue 16 item 4)
};

[[noreturn]] void robotChild(const Models& m, const TeamSetup& setup, AgentId id, int fd) {
  childGuard(static_cast<unsigned>(setup.child_timeout_s));
  int rc = 0;
  try {
    LcmTransportOptions o;
    o.url = setup.url;
    TransportConfig tc = transportConfig(setup.team, id, agentIds(m.scenario));
    if (setup.auth) tc.auth.key = TeamKey{0x5e, 0xc0, 0xde};  // any fixed key will do
    LcmTransport transport(tc, o);
    PolicyLibrary library(m.planning, m.scenario.world, synthesisOptions(m.scenario.planner));
    if (setup.prefetch_steps > 0) library.startWorker(setup.prefetch_steps);
    TrafficSnapshot start = TrafficSnapshot::of(transport);
    SocketRobotLink link(fd, id, transport, &start);
    ClosedLoopOptions options;
    options.seed = setup.seed;
    options.planner = plannerOptions(m.scenario.planner);
    RuntimeOptions runtime;
    // Synthesis of a new policy by 8 processes on 2 loaded cores can take a while; peers wait
    // for the slowest one at the first max-sum round.
    runtime.member_timeout = milliseconds(120000);
    runtime.value_hosting = setup.value_hosting;
    PlannerRuntime planner(m.scenario, m.planning, m.execution, library, id, transport, link,
                           options, runtime);
    // "synthesized": policies that entered in the step (made in it, or taken from the worker).
    int synthesized = library.newPolicies();
    double synthesis_seconds = library.synthesisSeconds();
    double cpu_at_record = dtpp::bench::processCpuSeconds();
    planner.run(setup.steps, [&](const RuntimeStepRecord& r) {
      const TrafficSnapshot now = TrafficSnapshot::of(transport);
      const double cpu_now = dtpp::bench::processCpuSeconds();
      Wire w;
      w.kind = kRecord;
      w.robot = id;
      w.t = r.t;
      w.action = r.action;
      w.x = r.cell.x;
      w.y = r.cell.y;
      w.commitment = r.commitment ? *r.commitment : -1;
      w.iterations = r.maxsum_iterations;
      w.digests_agree = r.digests_agree ? 1 : 0;
      w.synthesized = library.newPolicies() - synthesized;
      w.synthesis_seconds = library.synthesisSeconds() - synthesis_seconds;
      w.maxsum_bytes = static_cast<std::int64_t>(now.maxsum_bytes - start.maxsum_bytes);
      w.maxsum_msgs = static_cast<std::int64_t>(now.maxsum_msgs - start.maxsum_msgs);
      w.all_bytes = static_cast<std::int64_t>(now.all_bytes - start.all_bytes);
      w.step_seconds = r.step_seconds;
      w.cpu_seconds = cpu_now - cpu_at_record;
      cpu_at_record = cpu_now;
      w.expected_pure_reward = r.expected_pure_reward;
      synthesized = library.newPolicies();
      synthesis_seconds = library.synthesisSeconds();
      sendWire(fd, w);
    });
    const ChannelCounters total = transport.stats().total();
    Wire done;
    done.kind = kDone;
    done.robot = id;
    done.digests_agree = planner.digestMismatches();
    done.sequence_gaps = static_cast<std::int64_t>(total.sequence_gaps);
    done.dropped = static_cast<std::int64_t>(total.dropped());
    sendWire(fd, done);
  } catch (const std::exception& e) {
    Wire err;
    err.kind = kError;
    err.robot = id;
    std::snprintf(err.text, sizeof err.text, "%s", e.what());
    send(fd, &err, sizeof err, MSG_NOSIGNAL);
    rc = 2;
  }
  _exit(rc);
}

struct TeamResult {
  std::vector<Wire> records;
  std::map<AgentId, Wire> done;
  double wall_seconds = 0.0;
  std::string error;
};

// Median step time (s) of the steps after t = 0 in which no robot synthesized a policy.
double steadyStepMedian(const TeamResult& team) {
  std::map<Time, bool> synth;
  for (const Wire& w : team.records) synth[w.t] = synth[w.t] || w.synthesized > 0;
  std::vector<double> v;
  for (const Wire& w : team.records)
    if (w.t > 0 && !synth[w.t]) v.push_back(w.step_seconds);
  return summarize(v).median;
}

// Forks the robots, serves the world over the socketpairs until every robot is done.
TeamResult runTeam(const Models& m, const TeamSetup& setup) {
  const std::vector<AgentId> ids = agentIds(m.scenario);
  std::map<AgentId, int> fds;
  std::map<AgentId, pid_t> pids;
  TeamResult result;
  const auto t0 = Clock::now();
  for (AgentId id : ids) {
    int sv[2];
    if (socketpair(AF_UNIX, SOCK_SEQPACKET, 0, sv) != 0)
      throw std::runtime_error("socketpair failed");
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("fork failed");
    if (pid == 0) {
      for (const auto& [other, fd] : fds) close(fd);
      close(sv[0]);
      robotChild(m, setup, id, sv[1]);
    }
    close(sv[1]);
    fds[id] = sv[0];
    pids[id] = pid;
  }

  KinematicWorld world(m.scenario, setup.seed);
  Time sent = 0;  // arrivals of steps < sent have been sent
  std::map<AgentId, bool> open;
  for (AgentId id : ids) open[id] = true;
  const auto deadline = t0 + std::chrono::seconds(setup.child_timeout_s);
  while (result.error.empty() && result.done.size() < ids.size()) {
    std::vector<pollfd> polls;
    std::vector<AgentId> who;
    for (AgentId id : ids)
      if (open[id]) {
        polls.push_back({fds[id], POLLIN, 0});
        who.push_back(id);
      }
    if (polls.empty()) break;
    if (Clock::now() > deadline) {
      result.error = "team did not finish in time";
      break;
    }
    if (poll(polls.data(), polls.size(), 200) < 0 && errno != EINTR) {
      result.error = "poll failed";
      break;
    }
    for (std::size_t i = 0; i < polls.size(); ++i) {
      if (!(polls[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      const AgentId id = who[i];
      Wire w;
      const ssize_t n = recv(fds[id], &w, sizeof w, 0);
      if (n <= 0) {
        open[id] = false;
        if (!result.done.count(id))
          result.error = "robot " + std::to_string(id) + " exited before finishing";
        continue;
      }
      if (n != static_cast<ssize_t>(sizeof w)) {
        result.error = "short message from robot " + std::to_string(id);
        continue;
      }
      switch (w.kind) {
        case kCommand:
          world.submit(id, w.t, w.action);
          while (world.step() > sent) {
            for (AgentId a : ids) {
              const auto arrival = world.arrival(a, sent);
              Wire out;
              out.kind = kArrival;
              out.robot = a;
              out.t = sent;
              out.x = arrival->cell.x;
              out.y = arrival->cell.y;
              out.observation = arrival->observation;
              sendWire(fds[a], out);
            }
            ++sent;
          }
          break;
        case kRecord:
          result.records.push_back(w);
          break;
        case kDone:
          result.done[id] = w;
          break;
        case kError:
          result.error = "robot " + std::to_string(id) + ": " + w.text;
          break;
        default:
          result.error = "unknown message from robot " + std::to_string(id);
      }
    }
  }
  result.wall_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  for (const auto& [id, pid] : pids) {
    if (!result.error.empty()) kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    if (result.error.empty() && !(WIFEXITED(status) && WEXITSTATUS(status) == 0))
      result.error = "robot " + std::to_string(id) + " exited abnormally";
  }
  for (const auto& [id, fd] : fds) close(fd);
  return result;
}

// The offline reference (what dtpp_run computes): the team must have taken the same decisions.
int compareWithOffline(const Models& m, const TeamSetup& setup, const std::vector<Wire>& records) {
  PolicyLibrary library(m.planning, m.scenario.world, synthesisOptions(m.scenario.planner));
  ClosedLoopOptions opt;
  opt.seed = setup.seed;
  opt.planner = plannerOptions(m.scenario.planner);
  ClosedLoop loop(m.scenario, m.planning, m.execution, library, opt);
  std::map<std::pair<Time, AgentId>, const Wire*> team;
  for (const Wire& w : records) team[{w.t, w.robot}] = &w;
  int differences = 0;
  std::size_t compared = 0;
  loop.run(setup.steps, [&](const TraceStep& step) {
    for (const TraceRobot& robot : step.robots) {
      ++compared;
      auto it = team.find({step.t, robot.id});
      if (it == team.end()) {
        ++differences;
        continue;
      }
      const Wire& w = *it->second;
      const int commitment = robot.commitment ? *robot.commitment : -1;
      if (w.x != robot.cell.x || w.y != robot.cell.y || w.commitment != commitment ||
          w.action != robot.next_action || w.expected_pure_reward != step.expected_pure_reward)
        ++differences;
    }
  });
  if (compared != team.size()) ++differences;
  return differences;
}

// ---------------------------------------------------------------------------------------------
// Report.

void printMs(const char* label, const Summary& s) {
  std::printf("| %s | %zu | %.2f | %.2f | %.2f |\n", label, s.n, 1e3 * s.median, 1e3 * s.p90,
              1e3 * s.max);
}

void printUs(const char* label, const Summary& s, int lost) {
  std::printf("| %s | %zu | %.1f | %.1f | %.1f | %d |\n", label, s.n, s.median, s.p90, s.max, lost);
}

void report(int n, const Models& m, const TeamSetup& setup, const TeamResult& team,
            const PingResult& idle, const PingResult& busy, int batch_entries, int batch_bytes,
            const std::string& load_before, const std::string& load_after,
            std::optional<int> differences) {
  std::printf("\n## %d robots (%s, %dx%d, %d uncertain cells, %d tasks alive)\n\n", n,
              m.scenario.source_file.c_str(), m.scenario.world.width(), m.scenario.world.height(),
              m.scenario.world.numUncertain(),
              m.scenario.task_generator ? m.scenario.task_generator->tasks_alive : 0);
  std::printf("Steps 0..%d, seed %llu, team wall time %.1f s, load average before %s, after %s.\n",
              setup.steps, static_cast<unsigned long long>(setup.seed), team.wall_seconds,
              load_before.c_str(), load_after.c_str());

  // A step is a synthesis step when any robot synthesized a policy in it (all robots hold the
  // same task set, so they synthesize at the same steps); step 0 includes process start-up skew.
  struct StepStats {
    double slowest = 0, maxsum_bytes = 0, maxsum_msgs = 0, all_bytes = 0, resent = 0;
    int iterations = 0;
    bool synthesis = false;
  };
  std::map<Time, StepStats> steps;
  std::vector<double> steady, steady_cpu, synth, synth_seconds, first, bytes_robot;
  int mismatch_steps = 0;
  for (const Wire& w : team.records) steps[w.t].synthesis |= w.synthesized > 0;
  for (const Wire& w : team.records) {
    StepStats& s = steps[w.t];
    s.slowest = std::max(s.slowest, w.step_seconds);
    s.maxsum_bytes += static_cast<double>(w.maxsum_bytes);
    s.maxsum_msgs += static_cast<double>(w.maxsum_msgs);
    s.all_bytes += static_cast<double>(w.all_bytes);
    // One batch per round (Q and R per iteration, then the decision round); more are re-sends.
    s.resent +=
        static_cast<double>(std::max<std::int64_t>(0, w.maxsum_msgs - (2 * w.iterations + 1)));
    s.iterations = w.iterations;
    if (!w.digests_agree) ++mismatch_steps;
    if (w.t == 0) {
      first.push_back(w.step_seconds);
    } else if (s.synthesis) {
      synth.push_back(w.step_seconds);
      if (w.synthesized > 0) synth_seconds.push_back(w.synthesis_seconds);
    } else {
      steady.push_back(w.step_seconds);
      steady_cpu.push_back(w.cpu_seconds);
      bytes_robot.push_back(static_cast<double>(w.maxsum_bytes));
    }
  }
  const int cap = m.scenario.planner.max_iterations;
  std::vector<double> steady_team, synth_team, converged_team, capped_team, per_round;
  std::vector<double> iterations, bytes_team, msgs_team, all_team, resent_team;
  double resent_synthesis = 0;
  for (const auto& [t, s] : steps) {
    if (t == 0) continue;
    if (s.synthesis) {
      synth_team.push_back(s.slowest);
      resent_synthesis += s.resent;
      continue;
    }
    steady_team.push_back(s.slowest);
    (s.iterations >= cap ? capped_team : converged_team).push_back(s.slowest);
    per_round.push_back(s.slowest / (2 * s.iterations + 1));
    iterations.push_back(s.iterations);
    bytes_team.push_back(s.maxsum_bytes);
    msgs_team.push_back(s.maxsum_msgs);
    all_team.push_back(s.all_bytes);
    resent_team.push_back(s.resent);
  }
  std::printf(
      "\nSteady steps (t >= 1, no policy synthesis): %zu of %d; synthesis steps: %zu.\n"
      "\nStep wall time, barrier to command (ms):\n\n",
      steady_team.size(), setup.steps, synth_team.size());
  std::printf("| samples | n | median | p90 | max |\n|---|---|---|---|---|\n");
  printMs("steady steps, every robot", summarize(steady));
  printMs("steady steps, every robot: process CPU time per step", summarize(steady_cpu));
  printMs("steady steps, slowest robot of each step", summarize(steady_team));
  char label[160];
  std::snprintf(label, sizeof label, "... where max-sum converged (< %d iterations)", cap);
  printMs(label, summarize(converged_team));
  std::snprintf(label, sizeof label, "... where max-sum ran to its %d-iteration cap", cap);
  printMs(label, summarize(capped_team));
  printMs("steady steps, slowest robot / (2 iterations + 1) rounds", summarize(per_round));
  printMs("synthesis steps, every robot", summarize(synth));
  printMs("synthesis steps, slowest robot of each step", summarize(synth_team));
  printMs("policy synthesis inside those steps, per robot", summarize(synth_seconds));
  printMs("step 0 (after each robot's initial synthesis; start-up skew)", summarize(first));

  std::printf(
      "\nMax-sum per steady step (bytes = LCM payload of the published maxsum batches, barrier "
      "to command, re-sends included; a UDP datagram adds 8 bytes of LCM header and the channel "
      "name):\n\n");
  std::printf("| quantity | median | p90 | max |\n|---|---|---|---|\n");
  const auto row = [](const char* what, const Summary& s) {
    std::printf("| %s | %.0f | %.0f | %.0f |\n", what, s.median, s.p90, s.max);
  };
  row("iterations", summarize(iterations));
  row("max-sum bytes, team total", summarize(bytes_team));
  row("max-sum batches, team total", summarize(msgs_team));
  row("max-sum bytes, per robot", summarize(bytes_robot));
  row("bytes of all team channels, team total", summarize(all_team));
  row("re-sent max-sum batches, team total", summarize(resent_team));
  std::printf("\nRe-sent max-sum batches in synthesis steps (peers wait > 20 ms): %.0f.\n",
              resent_synthesis);
  int mismatches = 0;
  std::int64_t gaps = 0, dropped = 0;
  for (const auto& [id, w] : team.done) {
    mismatches += w.digests_agree;
    gaps += w.sequence_gaps;
    dropped += w.dropped;
  }
  std::printf(
      "Digest mismatches: %d (steps with disagreement seen by a robot: %d); sequence gaps "
      "(lost messages) %lld; dropped buffers %lld.\n",
      mismatches, mismatch_steps, static_cast<long long>(gaps), static_cast<long long>(dropped));
  if (differences)
    std::printf(
        "Decisions vs the offline ClosedLoop (dtpp_run) on the same seed: %s (%d "
        "differences).\n",
        *differences == 0 ? "identical" : "DIFFERENT", *differences);
  std::printf("\nLCM round trip on loopback (udpm, ttl=0, two processes, port of %s) (us):\n\n",
              idle.ok || busy.ok ? "the ping pair" : "-");
  std::printf("| when | n | median | p90 | max | lost |\n|---|---|---|---|---|---|\n");
  printUs("before the team, heartbeat (57 bytes)", summarize(idle.heartbeat_us), idle.lost);
  std::snprintf(label, sizeof label, "before the team, max-sum batch (%d entries, %d bytes)",
                batch_entries, batch_bytes);
  printUs(label, summarize(idle.batch_us), 0);
  std::snprintf(label, sizeof label, "during the team run, same batch, paced");
  printUs(label, summarize(busy.batch_us), busy.lost);
  if (!idle.ok || !busy.ok) std::printf("\n(a round-trip process failed; see stderr)\n");
  std::fflush(stdout);
}

std::vector<int> parseRobots(const std::string& text) {
  std::vector<int> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item != "2" && item != "4" && item != "8")
      throw InputError("command line", "--robots", text, "team sizes must be 2, 4 or 8");
    out.push_back(std::stoi(item));
  }
  if (out.empty()) throw InputError("command line", "--robots", text, "no team size given");
  return out;
}

}  // namespace

// The runs of one A/B comparison: 2 * rounds teams of the base setup, variant A (second =
// false) and B alternately so that both see the same machine load; `vary` applies a variant,
// `take` gets every team with its count of records that differ from the offline loop.
// false after a team that failed (the error is printed).
template <typename Vary, typename Take>
bool alternate(const Models& m, const TeamSetup& base, int n, int rounds, Vary vary, Take take) {
  for (int r = 0; r < 2 * rounds; ++r) {
    TeamSetup setup = base;
    vary(setup, r % 2 == 1);
    const TeamResult team = runTeam(m, setup);
    if (!team.error.empty()) {
      std::fprintf(stderr, "bench_team: %d robots: %s\n", n, team.error.c_str());
      return false;
    }
    take(setup, team, compareWithOffline(m, setup, team.records));
  }
  return true;
}

TeamSetup baseSetup(const std::string& url, TeamId team, int steps, std::uint64_t seed) {
  TeamSetup setup;
  setup.url = url;
  setup.team = team;
  setup.steps = steps;
  setup.seed = seed;
  return setup;
}

// --auth compare (issue 13): the same team without and with authentication, alternately, in one
// run; steady step-time medians of each kind (all rounds pooled) and their ratio.
int compareAuth(const std::map<int, std::unique_ptr<Models>>& models, const std::vector<int>& sizes,
                const std::string& url, int steps, std::uint64_t seed, int rounds) {
  std::printf("\n## Authentication cost (--auth compare, %d rounds each)\n\n", rounds);
  std::printf(
      "| robots | median step, no key (ms) | median step, key (ms) | ratio | offline diffs | "
      "drops (no key / key) |\n|---|---|---|---|---|---|\n");
  bool ok = true;
  for (const int n : sizes) {
    std::vector<double> off, on;
    std::int64_t dropped[2] = {0, 0};
    int diffs = 0;
    const bool ran = alternate(
        *models.at(n), baseSetup(url, 300 + n, steps, seed), n, rounds,
        [](TeamSetup& setup, bool second) { setup.auth = second; },
        [&](const TeamSetup& setup, const TeamResult& team, int d) {
          diffs += d;
          (setup.auth ? on : off).push_back(steadyStepMedian(team));
          for (const auto& [id, w] : team.done) dropped[setup.auth ? 1 : 0] += w.dropped;
        });
    if (!ran) return 1;
    const double m_off = summarize(off).median, m_on = summarize(on).median;
    std::printf("| %d | %.2f | %.2f | %.3f | %d | %lld / %lld |\n", n, 1e3 * m_off, 1e3 * m_on,
                m_off > 0 ? m_on / m_off : 0.0, diffs, static_cast<long long>(dropped[0]),
                static_cast<long long>(dropped[1]));
    std::fflush(stdout);
    ok = ok && diffs == 0;
  }
  return ok ? 0 : 1;
}

// Issue 16 item 4: the same team with synthesis in the step (L = 0) and with the coming tasks
// prefetched by a worker thread (L = lookahead), alternately; slowest robot of each step.
int comparePrefetch(const std::map<int, std::unique_ptr<Models>>& models,
                    const std::vector<int>& sizes, const std::string& url, int steps,
                    std::uint64_t seed, int rounds, int lookahead) {
  std::printf("\n## Synthesis off the step path (--prefetch compare, L = %d, %d rounds each)\n\n",
              lookahead, rounds);
  std::printf(
      "Steps with a new task: any robot took a new policy in it. Step wall time of the slowest "
      "robot of each step (ms), pooled over the rounds.\n\n"
      "| robots | L | new-task steps | median | p90 | max | other steps median | max | all "
      "steps median | offline diffs |\n|---|---|---|---|---|---|---|---|---|---|\n");
  bool ok = true;
  for (const int n : sizes) {
    std::map<int, std::vector<double>> arrival, other, all;
    std::map<int, int> diffs;
    const bool ran = alternate(
        *models.at(n), baseSetup(url, 400 + n, steps, seed), n, rounds,
        [&](TeamSetup& setup, bool second) { setup.prefetch_steps = second ? lookahead : 0; },
        [&](const TeamSetup& setup, const TeamResult& team, int d) {
          diffs[setup.prefetch_steps] += d;
          std::map<Time, std::pair<double, bool>> by_step;  // slowest, new task
          for (const Wire& w : team.records) {
            auto& [slowest, fresh] = by_step[w.t];
            slowest = std::max(slowest, w.step_seconds);
            fresh = fresh || w.synthesized > 0;
          }
          for (const auto& [t, v] : by_step) {
            if (t == 0) continue;  // start-up skew
            (v.second ? arrival : other)[setup.prefetch_steps].push_back(v.first);
            all[setup.prefetch_steps].push_back(v.first);
          }
        });
    if (!ran) return 1;
    for (const int l : {0, lookahead}) {
      const Summary a = summarize(arrival[l]), o = summarize(other[l]), x = summarize(all[l]);
      std::printf("| %d | %d | %zu | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %d |\n", n, l, a.n,
                  1e3 * a.median, 1e3 * a.p90, 1e3 * a.max, 1e3 * o.median, 1e3 * o.max,
                  1e3 * x.median, diffs[l]);
      ok = ok && diffs[l] == 0;
    }
    std::fflush(stdout);
  }
  return ok ? 0 : 1;
}

// Issue 16 item 4: the same team with value hosting (each task's host alone synthesizes it) and
// without (every robot synthesizes every task), alternately: per robot-step process CPU, policies
// synthesized per robot, payload bytes per robot-step and per team step.
int compareHosting(const std::map<int, std::unique_ptr<Models>>& models,
                   const std::vector<int>& sizes, const std::string& url, int steps,
                   std::uint64_t seed, int rounds) {
  std::printf("\n## Value hosting on / off (--value-hosting compare, %d rounds each)\n\n", rounds);
  std::printf(
      "| robots | hosting | CPU ms / robot-step median | mean | policies / robot | bytes / "
      "robot-step | team bytes / step | step wall ms median | offline diffs |\n"
      "|---|---|---|---|---|---|---|---|---|\n");
  bool ok = true;
  for (const int n : sizes) {
    std::map<bool, std::vector<double>> cpu, wall;
    std::map<bool, double> policies, bytes, robot_steps, team_steps;
    std::map<bool, int> diffs;
    const bool ran = alternate(
        *models.at(n), baseSetup(url, 500 + n, steps, seed), n, rounds,
        [](TeamSetup& setup, bool second) { setup.value_hosting = !second; },
        [&](const TeamSetup& setup, const TeamResult& team, int d) {
          const bool on = setup.value_hosting;
          diffs[on] += d;
          std::set<Time> ts;
          for (const Wire& w : team.records) {
            if (w.t > 0) cpu[on].push_back(w.cpu_seconds);  // step 0: start-up
            wall[on].push_back(w.step_seconds);
            policies[on] += w.synthesized;
            bytes[on] += static_cast<double>(w.all_bytes);
            robot_steps[on] += 1;
            ts.insert(w.t);
          }
          team_steps[on] += static_cast<double>(ts.size());
        });
    if (!ran) return 1;
    for (const bool on : {true, false}) {
      const Summary c = summarize(cpu[on]), w = summarize(wall[on]);
      double mean = 0;
      for (double x : cpu[on]) mean += x;
      mean /= std::max<size_t>(1, cpu[on].size());
      std::printf("| %d | %s | %.1f | %.1f | %.2f | %.0f | %.0f | %.1f | %d |\n", n,
                  on ? "on" : "off", 1e3 * c.median, 1e3 * mean, policies[on] / (rounds * n),
                  bytes[on] / std::max(1.0, robot_steps[on]),
                  bytes[on] / std::max(1.0, team_steps[on]), 1e3 * w.median, diffs[on]);
      ok = ok && diffs[on] == 0;
    }
    std::fflush(stdout);
  }
  return ok ? 0 : 1;
}

int main(int argc, char** argv) {
  CLI::App app{
      "dtpp decentralized team benchmark: planning-step wall time of 2, 4, 8 robot processes "
      "over LCM (run inside launch_scripts/netns_run.sh)"};
  int steps = 60;
  std::uint64_t seed = 3;
  int round_trips = 2000;
  int ping_period_ms = 5;
  bool verify = true;
  std::string robots_text = "2,4,8";
  std::string data_dir = DTPP_BENCH_DATA_DIR;
  std::string url = "udpm://239.255.76.67:7693?ttl=0";
  std::string ping_url = "udpm://239.255.76.67:7694?ttl=0";
  app.add_option("--steps", steps, "planning steps per team (t = 0 .. steps)")
      ->check(CLI::Range(2, 10000));
  app.add_option("--seed", seed, "world and task seed");
  app.add_option("--robots", robots_text, "team sizes, comma separated, from {2,4,8}");
  app.add_option("--data-dir", data_dir, "directory of team_<N>_robots.yaml");
  app.add_option("--round-trips", round_trips, "idle LCM round trips per message type")
      ->check(CLI::Range(10, 1000000));
  app.add_option("--ping-period-ms", ping_period_ms, "period of the round trips during the run")
      ->check(CLI::Range(1, 1000));
  app.add_option("--url", url, "LCM URL of the team (udpm, ttl=0)");
  app.add_option("--ping-url", ping_url, "LCM URL of the round-trip pair (udpm, ttl=0)");
  app.add_flag("!--no-verify", verify, "skip the comparison with the offline ClosedLoop");
  std::string auth = "off";
  app.add_option("--auth", auth,
                 "off | on: team key for every message; compare: per team size, teams without "
                 "and with the key alternately (--auth-rounds each), step-time medians and ratio")
      ->check(CLI::IsMember({"off", "on", "compare"}));
  int auth_rounds = 2;
  app.add_option("--auth-rounds", auth_rounds, "teams of each kind with --auth compare")
      ->check(CLI::Range(1, 20));
  int prefetch_steps = 0;
  app.add_option("--prefetch-steps", prefetch_steps,
                 "robots synthesize the tasks of the next N steps on a worker thread (0: in "
                 "the step)")
      ->check(CLI::Range(0, 100000));
  std::string value_hosting = "on";
  app.add_option("--value-hosting", value_hosting,
                 "on (default), off, or compare: per team size, teams with and without value "
                 "hosting alternately (--auth-rounds each)")
      ->check(CLI::IsMember({"on", "off", "compare"}));
  bool prefetch_compare = false;
  app.add_flag("--prefetch-compare", prefetch_compare,
               "per team size, teams with --prefetch-steps 0 and N alternately (--auth-rounds "
               "each): step times of the steps with a new task");
  CLI11_PARSE(app, argc, argv);

  std::vector<int> team_sizes;
  try {
    team_sizes = parseRobots(robots_text);
    for (const auto& [flag, u] : {std::pair<const char*, std::string>{"--url", url},
                                  std::pair<const char*, std::string>{"--ping-url", ping_url}}) {
      const LcmUrl parsed = parseLcmUrl(u);
      if (parsed.provider != LcmUrl::Provider::kUdpm || parsed.ttl != 0)
        throw InputError("command line", flag, u, "must be a udpm:// URL with ttl=0");
    }
    if (parseLcmUrl(url).port == parseLcmUrl(ping_url).port)
      throw InputError("command line", "--ping-url", ping_url,
                       "must use another port than --url so the robots never see the pings");
  } catch (const InputError& e) {
    std::fprintf(stderr, "bench_team: %s\n", e.what());
    return 2;
  }
  const MulticastRouteCheck route = checkMulticastRoute(parseLcmUrl(url).group_host_order);
  if (!onlyLoopbackNamespace() || !route.ok) {
    std::fprintf(stderr,
                 "bench_team: refusing to run outside the private network namespace (%s). The "
                 "robots talk LCM multicast, which must never leave this machine; run:\n"
                 "  launch_scripts/netns_run.sh %s\n",
                 !onlyLoopbackNamespace() ? "this namespace has interfaces other than lo"
                                          : route.message.c_str(),
                 argv[0]);
    return 2;
  }
  signal(SIGPIPE, SIG_IGN);

  // Every scenario is loaded before anything runs, so bad input fails at once.
  std::map<int, std::unique_ptr<Models>> all_models;
  for (const int n : team_sizes) {
    const std::string path = data_dir + "/team_" + std::to_string(n) + "_robots.yaml";
    try {
      all_models[n] = std::make_unique<Models>(path);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bench_team: %s\n", e.what());
      return 2;
    }
    if (static_cast<int>(all_models[n]->scenario.agents.size()) != n) {
      std::fprintf(stderr, "bench_team: %s: field 'agents': expected %d robots, found %zu\n",
                   path.c_str(), n, all_models[n]->scenario.agents.size());
      return 2;
    }
  }

  std::printf("# bench_team: decentralized planning step, one process per robot\n\n");
  std::printf("Machine: nproc = %u, %s; load average at start %s.\n",
              std::thread::hardware_concurrency(), cpuModel().c_str(), loadAverage().c_str());
  std::printf("Team LCM URL %s, round trips on %s.\n", url.c_str(), ping_url.c_str());

  bool all_ok = true;
  if (auth == "compare") return compareAuth(all_models, team_sizes, url, steps, seed, auth_rounds);
  if (value_hosting == "compare")
    return compareHosting(all_models, team_sizes, url, steps, seed, auth_rounds);
  if (prefetch_compare)
    return comparePrefetch(all_models, team_sizes, url, steps, seed, auth_rounds,
                           std::max(1, prefetch_steps));
  for (const int n : team_sizes) {
    const Models* models = all_models[n].get();
    TeamSetup setup;
    setup.url = url;
    setup.team = 100 + n;
    setup.steps = steps;
    setup.seed = seed;
    setup.auth = auth == "on";
    setup.prefetch_steps = prefetch_steps;
    setup.value_hosting = value_hosting != "off";
    PingSetup ping;
    ping.url = ping_url;
    ping.team = 200 + n;
    const int tasks =
        models->scenario.task_generator ? models->scenario.task_generator->tasks_alive : 1;
    ping.batch_entries = std::max(1, (n - 1) * tasks);  // a dense factor host's r batch
    dtpp_lcm::maxsum_batch_t probe = pingBatch(ping.batch_entries);
    const int batch_bytes = probe.getEncodedSize();

    PingRun idle_run = startPing(ping, round_trips, 0);
    const PingResult idle = finishPing(idle_run, false);
    const std::string load_before = loadAverage();
    PingRun busy_run = startPing(ping, 0, ping_period_ms);
    TeamResult team;
    try {
      team = runTeam(*models, setup);
    } catch (const std::exception& e) {
      team.error = e.what();
    }
    const PingResult busy = finishPing(busy_run, true);
    const std::string load_after = loadAverage();
    if (!team.error.empty()) {
      std::fprintf(stderr, "bench_team: %d robots: %s\n", n, team.error.c_str());
      all_ok = false;
      continue;
    }
    std::optional<int> differences;
    if (verify) differences = compareWithOffline(*models, setup, team.records);
    report(n, *models, setup, team, idle, busy, ping.batch_entries, batch_bytes, load_before,
           load_after, differences);
    all_ok = all_ok && idle.ok && busy.ok && (!differences || *differences == 0);
  }
  return all_ok ? 0 : 1;
}
