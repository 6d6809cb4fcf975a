#pragma once
// In-process team for the fault tests: one thread per robot incarnation, MemoryTransport between
// them, and a shared kinematic world that completes a step once every committed member that still
// lives has commanded (robots without a planner stay IDLE, like kinematic_simulator_node with
// ~step_timeout). It records the true cells of every step, every robot's records and every
// committed member set (which must be the same on every robot).

#include <gtest/gtest.h>

#include <chrono>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "../runtime/offline_records.hpp"
#include "dtpp/comm/memory_transport.hpp"
#include "dtpp/runtime/kinematic_world.hpp"
#include "dtpp/runtime/planner_runtime.hpp"

namespace dtpp::test {

class TeamWorld {
 public:
  /// `step_time`: an arrival is visible only this long after its step completed (robots that
  /// take time to move).
  TeamWorld(const Scenario& s, std::uint64_t seed,
            std::chrono::milliseconds step_time = std::chrono::milliseconds(0))
      : world_(s, seed), step_time_(step_time) {
    for (const AgentSpec& a : s.agents) ids_.push_back(a.id);
    cells_[0] = world_.cells();
  }
  void commit(Time t, const std::vector<AgentId>& members) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto [it, fresh] = views_.emplace(t, members);
    if (!fresh && it->second != members) ++disagreements_;
    completeIfReady(t);
  }
  void submit(AgentId id, Time t, ActionId a) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (t != world_.step() || submitted_[t].count(id)) return;
    if (killed_.count(id)) ++commands_from_dead_;
    submitted_[t].insert(id);
    world_.submit(id, t, a);
    record();
    completeIfReady(t);
  }
  void kill(AgentId id) {
    std::lock_guard<std::mutex> lock(mutex_);
    killed_.insert(id);
    completeIfReady(world_.step());
  }
  void revive(AgentId id) {
    std::lock_guard<std::mutex> lock(mutex_);
    killed_.erase(id);
  }
  std::optional<RobotArrival> arrival(AgentId id, Time t) const {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      auto done = completed_.find(t);
      if (done == completed_.end() || std::chrono::steady_clock::now() < done->second + step_time_)
        return std::nullopt;
    }
    return world_.arrival(id, t);
  }
  Cell cellOf(AgentId id) const { return world_.cells().at(id); }

  std::map<Time, std::map<AgentId, Cell>> cells() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return cells_;
  }
  std::map<Time, std::vector<AgentId>> views() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return views_;
  }
  int disagreements() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return disagreements_;
  }
  int commandsFromDead() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return commands_from_dead_;
  }

 private:
  void completeIfReady(Time t) {
    if (t != world_.step()) return;
    auto v = views_.find(t);
    if (v == views_.end()) return;
    for (AgentId a : v->second)
      if (!killed_.count(a) && !submitted_[t].count(a)) return;
    for (AgentId a : ids_)
      if (!submitted_[t].count(a)) {
        submitted_[t].insert(a);
        world_.submit(a, t, grid_action::kIdle);
      }
    record();
  }
  void record() {
    if (cells_.count(world_.step())) return;
    cells_[world_.step()] = world_.cells();
    completed_[world_.step() - 1] = std::chrono::steady_clock::now();
  }

  mutable std::mutex mutex_;
  KinematicWorld world_;
  std::chrono::milliseconds step_time_;
  std::map<Time, std::chrono::steady_clock::time_point> completed_;
  std::vector<AgentId> ids_;
  std::map<Time, std::vector<AgentId>> views_;
  std::map<Time, std::set<AgentId>> submitted_;
  std::set<AgentId> killed_;
  std::map<Time, std::map<AgentId, Cell>> cells_;
  int disagreements_ = 0;
  int commands_from_dead_ = 0;
};

// Not KinematicRobotLink: the fault tests need every command to pass through TeamWorld (commands
// of killed robots are counted, arrivals are held back by step_time, the true cells recorded).
class TeamLink : public RobotLink {
 public:
  TeamLink(TeamWorld& world, AgentId id) : world_(world), id_(id) {}
  void command(Time t, const Cell&, ActionId action, const Cell&) override {
    world_.submit(id_, t, action);
  }
  std::optional<RobotArrival> arrival(Time t) override { return world_.arrival(id_, t); }

 private:
  TeamWorld& world_;
  AgentId id_;
};

/// How one robot fails (die_at_step < 0: never) and whether a new incarnation rejoins.
struct Fault {
  int die_at_step = -1;
  DeathPoint point = DeathPoint::kNone;
  bool rejoin = false;
  std::chrono::milliseconds restart_delay{50};
  /// > 0: stall this long at the point instead of dying, then rejoin when dropped.
  std::chrono::milliseconds stall{0};
};

struct TeamResult {
  Records records;  // every incarnation's records
  std::map<AgentId, int> mismatches;
  std::map<AgentId, RuntimeStatus> status;
  std::vector<std::string> errors;
  std::map<Time, std::map<AgentId, Cell>> cells;  // true cells per step
  std::map<Time, std::vector<AgentId>> views;
  int view_disagreements = 0;
  int commands_from_dead = 0;
  std::map<AgentId, TransportStats> stats;
  std::map<AgentId, int> synthesized;  // policies each robot's library synthesized (all lives)
  /// PolicyLibrary::newPolicies() and fromWorker() of each robot (the worker's share).
  std::map<AgentId, int> new_policies, from_worker;
  /// Ids of the tasks in each robot's task set when it committed step t, by (t, robot).
  std::map<std::pair<Time, AgentId>, std::set<TaskId>> task_sets;
};

/// What else a team run needs besides the faults.
struct TeamExtras {
  /// Offered to every robot once it has recorded step t (so the relay announces them at t + 1).
  std::map<Time, std::vector<TaskSpec>> offer_after;
  int prefetch_steps = 0;  ///< > 0: every library has a worker (PolicyLibrary::startWorker)
};

inline RuntimeOptions testRuntimeOptions() {
  RuntimeOptions o;
  o.resend_period = std::chrono::milliseconds(10);
  o.member_timeout = std::chrono::milliseconds(1000);
  o.startup_timeout = std::chrono::milliseconds(20000);
  o.heartbeat_period = std::chrono::milliseconds(40);
  o.join_timeout = std::chrono::milliseconds(30000);  // a robot never admitted fails the test
  return o;
}

/// Runs the team; `offered` tasks are offered to every robot before it starts (external mode).
inline TeamResult runTeam(const Models& m, std::uint64_t seed, int steps, double loss,
                          const std::map<AgentId, Fault>& faults,
                          RuntimeOptions base = testRuntimeOptions(),
                          const std::vector<TaskSpec>& offered = {},
                          std::chrono::milliseconds step_time = std::chrono::milliseconds(0),
                          const TeamExtras& extras = {}) {
  auto bus = std::make_shared<MemoryBus>();
  TeamWorld world(m.scenario, seed, step_time);
  TeamResult out;
  std::mutex mutex;
  std::vector<std::thread> threads;
  for (const AgentSpec& agent : m.scenario.agents)
    threads.emplace_back([&, id = agent.id] {
      auto fault_it = faults.find(id);
      const Fault fault = fault_it == faults.end() ? Fault{} : fault_it->second;
      PolicyLibrary library(m.planning, m.scenario.world, synthesisOptions(m.scenario.planner));
      if (extras.prefetch_steps > 0) library.startWorker(extras.prefetch_steps);
      for (int incarnation = 0; incarnation < 2; ++incarnation) {
        try {
          TransportConfig cfg;
          cfg.team = 3;
          cfg.self_id = id;
          cfg.incarnation = incarnation;
          cfg.fingerprint = 77;
          for (const AgentSpec& a : m.scenario.agents) cfg.limits.agents.push_back(a.id);
          cfg.limits.grid_width = m.scenario.world.width();
          cfg.limits.grid_height = m.scenario.world.height();
          cfg.loss.receive_drop_rate = loss;
          cfg.loss.seed = 1000 + id + 100 * incarnation;
          MemoryTransport transport(bus, cfg);
          TeamLink link(world, id);
          ClosedLoopOptions opt;
          opt.seed = seed;
          opt.planner = plannerOptions(m.scenario.planner);
          RuntimeOptions ro = base;
          ro.on_commit = [&](Time t, const std::vector<AgentId>& v) { world.commit(t, v); };
          ro.current_cell = [&] { return std::optional<Cell>(world.cellOf(id)); };
          if (incarnation == 0) {
            ro.die_at_step = fault.die_at_step;
            ro.die_point = fault.point;
            ro.debug_stall = fault.stall;
            ro.rejoin_on_exclusion = fault.stall.count() > 0;
          } else {
            ro.start = StartMode::kJoin;
          }
          PlannerRuntime runtime(m.scenario, m.planning, m.execution, library, id, transport, link,
                                 opt, ro);
          for (const TaskSpec& k : offered) runtime.offerTask(k);
          try {
            runtime.run(steps, [&](const RuntimeStepRecord& r) {
              std::set<TaskId> held;
              for (const auto& entry : runtime.state().book().tasks()) held.insert(entry.first);
              auto more = extras.offer_after.find(r.t);
              if (more != extras.offer_after.end())
                for (const TaskSpec& k : more->second) runtime.offerTask(k);
              std::lock_guard<std::mutex> lock(mutex);
              out.records[{r.t, r.robot}] = r;
              out.task_sets[{r.t, r.robot}] = std::move(held);
            });
          } catch (const RuntimeDeath&) {
            world.kill(id);
            if (!fault.rejoin) return;
            std::this_thread::sleep_for(fault.restart_delay);
            world.revive(id);
            continue;
          }
          std::lock_guard<std::mutex> lock(mutex);
          out.mismatches[id] += runtime.digestMismatches();
          out.status[id] = runtime.status();
          out.stats[id] = transport.stats();
          out.synthesized[id] = library.synthesized();
          out.new_policies[id] = library.newPolicies();
          out.from_worker[id] = library.fromWorker();
          return;
        } catch (const std::exception& e) {
          world.kill(id);
          std::lock_guard<std::mutex> lock(mutex);
          out.errors.push_back("robot " + std::to_string(id) + ": " + e.what());
          return;
        }
      }
    });
  for (auto& t : threads) t.join();
  out.cells = world.cells();
  out.views = world.views();
  out.view_disagreements = world.disagreements();
  out.commands_from_dead = world.commandsFromDead();
  return out;
}

/// Vertex and swap collisions in the true world.
inline int countTrueCollisions(const std::map<Time, std::map<AgentId, Cell>>& cells) {
  int n = 0;
  for (auto it = cells.begin(); it != cells.end(); ++it) {
    const auto& now = it->second;
    for (auto a = now.begin(); a != now.end(); ++a)
      for (auto b = std::next(a); b != now.end(); ++b) n += a->second == b->second;
    auto next = std::next(it);
    if (next == cells.end()) continue;
    for (const auto& [a, ca] : now)
      for (const auto& [b, cb] : now)
        if (a < b && ca != cb && next->second.at(a) == cb && next->second.at(b) == ca) ++n;
  }
  return n;
}

}  // namespace dtpp::test
