// Value hosting (issue 16 item 4): a task's values tabulated at the points of one step
// (taskValuePoints) answer every question the team planner asks in that step, with the policy's
// own doubles. Independent truth: the policy itself (evaluate) and the plain closed loop's plans.

#include "dtpp/core/loop/value_table_policy.hpp"

#include <gtest/gtest.h>

#include <cstring>

#include "loop_test_support.hpp"

namespace dtpp {
namespace {

using test::LoopSetup;
using test::scenarioPath;

bool sameBits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

TEST(ValueTablePolicy, ReproducesThePolicyExactlyOnItsPointsAndThrowsOffThem) {
  LoopSetup setup(loadScenario(scenarioPath("dense_8_robots.yaml")), 16);
  const GridWorld& w = setup.scenario.world;
  TaskSpec task;
  task.id = 7;
  task.goal = {w.cellOf(w.numStates() / 2)};
  task.t0 = 0;
  task.tf = 9;
  task.reward = {0.0, 1.0};
  const TaskPolicyPtr real = setup.library.policy(task);
  const int ne = setup.planning.numEnvs();
  const Belief b = Belief::Constant(ne, 1.0 / ne);
  TaskValuePoints points;
  for (int h = 0; h <= task.horizon(); h += 2)
    for (StateId s = 0; s < w.numStates(); s += 3) points.emplace_back(h, s);
  const TaskPolicyPtr table = ValueTablePolicy::forTask(w, task, tabulate(*real, points, b));
  EXPECT_EQ(table->horizon(), task.horizon());
  int checked = 0, reaching = 0;
  for (int h = 0; h <= task.horizon(); ++h)
    for (StateId s = 0; s < w.numStates(); ++s) {
      EXPECT_EQ(table->isGoal(s), real->isGoal(s)) << s;
      if (h % 2 == 0 && s % 3 == 0) {
        const PolicyValue x = real->evaluate(h, s, b), y = table->evaluate(h, s, b);
        EXPECT_TRUE(sameBits(x.reach_probability, y.reach_probability)) << h << " " << s;
        EXPECT_TRUE(sameBits(x.value_cost, y.value_cost)) << h << " " << s;
        EXPECT_EQ(x.action, y.action) << h << " " << s;
        reaching += x.reach_probability > 0.0 && x.reach_probability < 1.0;
        ++checked;
      } else {
        EXPECT_THROW(table->evaluate(h, s, b), std::out_of_range) << h << " " << s;
      }
    }
  EXPECT_EQ(checked, static_cast<int>(points.size()));
  EXPECT_GT(reaching, 10);  // values that are neither 0 nor 1: the comparison is not vacuous
}

// Every step of a plain closed loop is planned again with every live task's policy replaced by
// the table its host would send: the plans must be identical (allocation, F_k, components and
// actions), and Loc_res must have run (the terminal values were asked for).
void expectTablesReproduceThePlans(const std::string& scenario, int belief_points, int steps,
                                   std::uint64_t seed, int* local_calls, long* table_points) {
  LoopSetup setup(loadScenario(scenarioPath(scenario)), belief_points);
  const ClosedLoopOptions options = setup.options(seed);
  ClosedLoop loop(setup.scenario, setup.planning, setup.execution, setup.library, options);
  const GridWorld& world = loop.state().scenario().world;
  const TeamPlanner hosted(setup.planning, world, options.planner);
  const int lookahead = options.planner.local.lookahead;
  loop.run(steps, [&](const TraceStep& r) {
    const TeamState& s = loop.state();
    std::map<TaskId, ActiveTask> tasks = s.book().tasks();
    for (auto& [id, active] : tasks) {
      std::vector<TaskValueEntry> table;
      if (active.task.t0 <= r.t && r.t < active.task.tf) {
        const TaskValuePoints points =
            taskValuePoints(setup.planning, world, hosted.resolver().adjacency(), active.task, r.t,
                            s.cells(), lookahead);
        table = tabulate(*active.policy, points, s.belief());
        *table_points += static_cast<long>(table.size());
      }
      active.policy = ValueTablePolicy::forTask(world, active.task, std::move(table));
    }
    StepPlan plan;
    ASSERT_NO_THROW(plan = hosted.plan(r.t, s.cells(), s.belief(), tasks)) << "step " << r.t;
    const StepPlan& ref = loop.currentPlan();
    ASSERT_EQ(plan.robots.size(), ref.robots.size());
    for (size_t i = 0; i < ref.robots.size(); ++i) {
      EXPECT_EQ(plan.robots[i].id, ref.robots[i].id);
      EXPECT_EQ(plan.robots[i].commitment, ref.robots[i].commitment) << "step " << r.t;
      EXPECT_EQ(plan.robots[i].action, ref.robots[i].action) << "step " << r.t;
    }
    EXPECT_EQ(plan.allocation.assignment, ref.allocation.assignment) << "step " << r.t;
    EXPECT_EQ(plan.components, ref.components) << "step " << r.t;
    EXPECT_EQ(plan.task_expected_reward, ref.task_expected_reward) << "step " << r.t;
    EXPECT_TRUE(sameBits(plan.expected_pure_reward, ref.expected_pure_reward)) << "step " << r.t;
    *local_calls += ref.local_resolution_calls;
  });
}

TEST(ValueTablePolicy, HostedTablesGiveTheClosedLoopsPlansOnTheDenseScenario) {
  int local_calls = 0;
  long points = 0;
  for (std::uint64_t seed : {1, 2, 3})
    expectTablesReproduceThePlans("dense_8_robots.yaml", 16, 40, seed, &local_calls, &points);
  EXPECT_GT(local_calls, 20);  // robots met: the Loc_res terminal points were exercised
  RecordProperty("local_resolution_calls", std::to_string(local_calls));
  RecordProperty("table_points", std::to_string(points));
}

TEST(ValueTablePolicy, HostedTablesGiveTheClosedLoopsPlansOnTheWarehouse) {
  // 50 robots in the 161x63 warehouse, 20 live tasks: aisles crowd, components of several
  // robots, tasks of horizon 40..80 (the terminal points at tf - t - 3 steps to go).
  int local_calls = 0;
  long points = 0;
  expectTablesReproduceThePlans("warehouse_50_robots.yaml", 16, 30, 1, &local_calls, &points);
  EXPECT_GT(local_calls, 5);
  RecordProperty("local_resolution_calls", std::to_string(local_calls));
  RecordProperty("table_points", std::to_string(points));
}

TEST(ValueTablePolicy, HostedTablesGiveTheClosedLoopsPlansWithUncertainGoals) {
  int local_calls = 0;
  long points = 0;
  for (std::uint64_t seed : {1, 2})
    expectTablesReproduceThePlans("uncertain_goals.yaml", 0, 30, seed, &local_calls, &points);
  RecordProperty("local_resolution_calls", std::to_string(local_calls));
}

}  // namespace
}  // namespace dtpp
