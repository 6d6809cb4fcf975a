// Reward, cost and collision accounting recomputed from the trace alone (its documented JSON
// form, as dtpp_run writes it): payouts from the robots' cells in [t0, tf], costs from the
// actions, collisions from consecutive cells, and the summary against the sums.

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "loop_test_support.hpp"

namespace dtpp {
namespace {

using nlohmann::json;
using test::LoopSetup;
using test::scenarioPath;

Cell cellOf(const json& j) {
  return {j.at(0).get<int>(), j.at(1).get<int>()};
}

double rewardFor(const std::vector<double>& r, int n) {
  if (r.empty()) return 0.0;
  return r[std::min<size_t>(n, r.size() - 1)];
}

struct Check {
  int payouts = 0;
  int moves = 0;
};

// Every identity the trace and the summary must satisfy; returns counts so callers can make
// sure the case was not vacuous.
Check checkEpisode(const test::Episode& e, const Scenario& s, int steps) {
  Check out;
  const std::vector<json> trace = test::traceJson(e);
  const json summary = summaryToJson(e.summary);
  EXPECT_EQ(static_cast<int>(trace.size()), steps + 1);

  // Tasks as the trace shows them, and every robot cell over time.
  std::map<TaskId, json> tasks;
  std::vector<std::map<AgentId, Cell>> cells;
  double collected = 0.0, expected_sum_check = 0.0;
  int vertex_total = 0, swap_total = 0;
  for (size_t t = 0; t < trace.size(); ++t) {
    const json& r = trace[t];
    EXPECT_EQ(r.at("t").get<int>(), static_cast<int>(t));
    std::map<AgentId, Cell> now;
    AgentId last = -1000000;
    for (const json& rb : r.at("robots")) {
      const AgentId id = rb.at("id").get<int>();
      EXPECT_GT(id, last) << "robots sorted by id";
      last = id;
      now[id] = cellOf(rb.at("cell"));
      if (t == 0) {
        EXPECT_TRUE(rb.at("action").is_null());
        continue;
      }
      // The action of step t-1 leads from the cell at t-1 to the cell at t.
      const std::string a = rb.at("action").get<std::string>();
      const Cell before = cells.back().at(id);
      if (a == "IDLE") {
        EXPECT_EQ(now[id], before);
      } else {
        ++out.moves;
        const Cell target = actionTarget(before, parseGridAction(a));
        EXPECT_TRUE(now[id] == target || now[id] == before);
      }
      // The action taken is the one planned at t-1.
      EXPECT_EQ(a, test::robotJson(trace[t - 1], id).at("next_action").get<std::string>());
    }
    // Collisions from the cells.
    if (t > 0) {
      int vertex = 0, swap = 0;
      for (auto i = now.begin(); i != now.end(); ++i)
        for (auto j = std::next(i); j != now.end(); ++j) {
          vertex += i->second == j->second;
          swap += i->second != j->second && i->second == cells.back().at(j->first) &&
                  j->second == cells.back().at(i->first);
        }
      EXPECT_EQ(r.at("collisions").at("vertex").get<int>(), vertex) << "t " << t;
      EXPECT_EQ(r.at("collisions").at("swap").get<int>(), swap) << "t " << t;
      vertex_total += vertex;
      swap_total += swap;
    }
    cells.push_back(now);
    double f_sum = 0.0;
    for (const json& k : r.at("tasks")) {
      tasks[k.at("id").get<int>()] = k;
      EXPECT_EQ(k.at("time_left").get<int>(), k.at("tf").get<int>() - static_cast<int>(t));
      EXPECT_GT(k.at("time_left").get<int>(), 0) << "a task leaves the trace at its tf";
      f_sum += k.at("expected_pure_reward").get<double>();
    }
    EXPECT_NEAR(r.at("expected_pure_reward").get<double>(), f_sum, 1e-9);
    EXPECT_EQ(summary.at("expected_pure_reward").at(t).get<double>(),
              r.at("expected_pure_reward").get<double>());
    expected_sum_check += r.at("expected_pure_reward").get<double>();
    for (const json& c : r.at("rewards_collected")) collected += c.at("reward").get<double>();
    EXPECT_TRUE(r.at("belief_consistent").get<bool>()) << "the model matches the world";
  }

  // Payouts: the number of candidates that were in the goal at some t in [t0, tf].
  for (const auto& [id, k] : tasks) {
    const Time t0 = k.at("t0").get<int>(), tf = k.at("tf").get<int>();
    if (tf > steps) continue;  // not paid within the run
    std::vector<Cell> goal;
    for (const json& g : k.at("goal")) goal.push_back(cellOf(g));
    const std::vector<AgentId> cand = k.at("candidates").get<std::vector<AgentId>>();
    std::set<AgentId> arrived;
    for (Time t = t0; t <= tf; ++t)
      for (const auto& [a, c] : cells[t])
        if ((cand.empty() || std::count(cand.begin(), cand.end(), a)) &&
            std::count(goal.begin(), goal.end(), c))
          arrived.insert(a);
    int paid_entries = 0;
    for (const json& c : trace[tf].at("rewards_collected"))
      if (c.at("task").get<int>() == id) {
        ++paid_entries;
        EXPECT_EQ(c.at("arrivals").get<int>(), static_cast<int>(arrived.size())) << "task " << id;
        EXPECT_EQ(c.at("reward").get<double>(), rewardFor(k.at("reward").get<std::vector<double>>(),
                                                          static_cast<int>(arrived.size())));
      }
    EXPECT_EQ(paid_entries, 1) << "task " << id << " is paid exactly once, at its tf";
    ++out.payouts;
  }
  int entries = 0;
  for (const json& r : trace) entries += static_cast<int>(r.at("rewards_collected").size());
  EXPECT_EQ(entries, out.payouts);

  // The summary is the sum of the trace.
  EXPECT_DOUBLE_EQ(summary.at("collected_reward").get<double>(), collected);
  EXPECT_DOUBLE_EQ(summary.at("total_cost").get<double>(), out.moves * s.model.move_cost);
  EXPECT_DOUBLE_EQ(summary.at("pure_reward").get<double>(),
                   collected - out.moves * s.model.move_cost);
  EXPECT_EQ(summary.at("collisions").at("vertex").get<int>(), vertex_total);
  EXPECT_EQ(summary.at("collisions").at("swap").get<int>(), swap_total);
  EXPECT_EQ(summary.at("steps").get<int>(), steps);
  EXPECT_EQ(summary.at("tasks_seen").get<int>(), static_cast<int>(tasks.size()));
  EXPECT_EQ(summary.at("expected_pure_reward").size(), trace.size());
  return out;
}

TEST(Accounting, TurtlebotEpisodes) {
  LoopSetup setup(loadScenario(scenarioPath("turtlebot_experiment.yaml")));
  for (std::uint64_t seed : {1ULL, 7ULL, 31ULL}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Check c =
        checkEpisode(test::runEpisode(setup, setup.options(seed), 100), setup.scenario, 100);
    EXPECT_GT(c.payouts, 10);
    EXPECT_GT(c.moves, 50);
  }
}

TEST(Accounting, WithoutLocalResolutionCollisionsAreCountedFromCells) {
  LoopSetup setup(loadScenario(scenarioPath("dense_8_robots.yaml")));
  const test::Episode e =
      test::runEpisode(setup, setup.options(2, AllocatorKind::kMaxSum, false), 40);
  checkEpisode(e, setup.scenario, 40);
  EXPECT_GT(e.summary.vertex_collisions, 0);
}

TEST(Accounting, ScriptedScenarios) {
  for (const std::string file : {"two_robot_one_task.yaml", "segway_task_emergence.yaml"}) {
    SCOPED_TRACE(file);
    LoopSetup setup(loadScenario(scenarioPath(file)));
    const Check c = checkEpisode(test::runEpisode(setup, setup.options(1), 12), setup.scenario, 12);
    EXPECT_EQ(c.payouts, static_cast<int>(setup.scenario.tasks.size()));
  }
}

TEST(Accounting, ExactAndGreedyAllocators) {
  LoopSetup setup(loadScenario(scenarioPath("turtlebot_experiment.yaml")));
  for (AllocatorKind k : {AllocatorKind::kExact, AllocatorKind::kGreedy}) {
    SCOPED_TRACE(toString(k));
    checkEpisode(test::runEpisode(setup, setup.options(5, k), 60), setup.scenario, 60);
  }
}

}  // namespace
}  // namespace dtpp
