// The behaviour the paper reports for its scenarios, checked on the closed loop with fixed seeds:
// the two-robot one-task case (Table I), the turtlebot experiment (Fig. 8) and the three-Segway
// task-emergence simulation (Fig. 6). Closed forms where they exist: robot 2's path in the
// two-robot case is certain, so its V_G and V_J are binomial sums.

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "dtpp/core/loop/closed_loop.hpp"
#include "loop_test_support.hpp"

namespace dtpp {
namespace {

using test::candidate;
using test::commitment;
using test::LoopSetup;
using test::robot;
using test::scenarioPath;

// eq. (ER) for one task with reward (0, r, r) written out by hand: one arrival pays r.
double oneArrivalPays(double r, const std::vector<double>& reach, const std::vector<double>& vj) {
  double none = 1.0, cost = 0.0;
  for (size_t i = 0; i < reach.size(); ++i) {
    none *= 1.0 - reach[i];
    cost += vj[i];
  }
  return r * (1.0 - none) + cost;
}

// ---------------------------------------------------------------- two robots, one task (Table I)

TEST(TwoRobotOneTask, BothCommitWhileNeitherIsSureToArrive) {
  LoopSetup setup(loadScenario(scenarioPath("two_robot_one_task.yaml")));
  ClosedLoop loop(setup.scenario, setup.planning, setup.execution, setup.library, setup.options(1));
  const TraceStep r0 = loop.start();
  const AllocationProblem& p = loop.currentPlan().problem;
  const AllocationCandidate* c1 = candidate(p, 1, 1);
  const AllocationCandidate* c2 = candidate(p, 1, 2);
  ASSERT_TRUE(c1 && c2);

  // Robot 2's bottom-row path is certain: 10 moves in 11 steps with move failure 0.1, so
  // V_G = P(at most one failure in 11) and -V_J = sum_k P(not arrived, still possible after k).
  const double q = 0.9;
  const double reach2 = std::pow(q, 11) + 11 * 0.1 * std::pow(q, 10);
  double cost2 = 10 * 0.1 * std::pow(q, 9);
  for (int k = 0; k < 10; ++k) cost2 += std::pow(q, k) + k * 0.1 * std::pow(q, k - 1);
  EXPECT_NEAR(c2->reach_probability, reach2, 1e-9);
  EXPECT_NEAR(-c2->value_cost, cost2, 1e-9);
  // Robot 1 needs the uncertain cell (prior 0.5): neither robot is sure to arrive.
  EXPECT_GT(c1->reach_probability, 0.5);
  EXPECT_LT(c1->reach_probability, 0.6);

  const double both = oneArrivalPays(50, {c1->reach_probability, c2->reach_probability},
                                     {c1->value_cost, c2->value_cost});
  const double only1 = oneArrivalPays(50, {c1->reach_probability}, {c1->value_cost});
  const double only2 = oneArrivalPays(50, {c2->reach_probability}, {c2->value_cost});
  // The scenario is designed with margins of several reward units, not a near tie.
  EXPECT_GT(both, only1 + 5.0);
  EXPECT_GT(both, only2 + 2.0);
  EXPECT_NEAR(loop.currentPlan().expected_pure_reward, both, 1e-9);
  EXPECT_EQ(commitment(r0, 1), std::optional<TaskId>(1));
  EXPECT_EQ(commitment(r0, 2), std::optional<TaskId>(1));
}

TEST(TwoRobotOneTask, SecondRobotReleasedOnceTheCellIsSeenFree) {
  LoopSetup setup(loadScenario(scenarioPath("two_robot_one_task.yaml")));
  // No randomness reaches the decisions (robot 1 starts within the flip guard of the cell and
  // observes it exactly from the next cell), so every seed tells the same story.
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    ClosedLoop loop(setup.scenario, setup.planning, setup.execution, setup.library,
                    setup.options(seed));
    loop.start();
    const TraceStep r1 = loop.step();
    ASSERT_EQ(r1.belief.size(), 1u);
    EXPECT_EQ(r1.belief[0], 0.0) << "robot 1, next to the cell, sees it free";
    const AllocationProblem& p = loop.currentPlan().problem;
    const AllocationCandidate* c1 = candidate(p, 1, 1);
    const AllocationCandidate* c2 = candidate(p, 1, 2);
    ASSERT_TRUE(c1 && c2);
    // 4 moves left in 10 steps: V_G = P(at least 4 successes in 10), -V_J close to 4 / 0.9.
    double fail = 0.0;
    for (int s = 0; s < 4; ++s)
      fail += std::tgamma(11) / (std::tgamma(s + 1) * std::tgamma(11 - s)) * std::pow(0.9, s) *
              std::pow(0.1, 10 - s);
    EXPECT_NEAR(c1->reach_probability, 1.0 - fail, 1e-9);
    const double both = oneArrivalPays(50, {c1->reach_probability, c2->reach_probability},
                                       {c1->value_cost, c2->value_cost});
    const double only1 = oneArrivalPays(50, {c1->reach_probability}, {c1->value_cost});
    EXPECT_GT(only1, both + 5.0);
    EXPECT_EQ(commitment(r1, 1), std::optional<TaskId>(1));
    EXPECT_EQ(commitment(r1, 2), std::nullopt);

    // Robot 2 stays idle; robot 1 arrives after its 5 moves and the task pays 50 at tf = 11.
    double paid = 0.0;
    for (int k = 1; k < 11; ++k) {
      const TraceStep r = loop.step();
      EXPECT_EQ(commitment(r, 2), std::nullopt) << "t = " << r.t;
      EXPECT_EQ(robot(r, 2).next_action, grid_action::kIdle) << "t = " << r.t;
      if (r.t == 5) {
        EXPECT_EQ(robot(r, 1).cell, (Cell{6, 4}));
      }
      for (const CollectedReward& c : r.rewards_collected) {
        EXPECT_EQ(r.t, 11);
        EXPECT_EQ(c.arrivals, 1);
        paid += c.reward;
      }
    }
    EXPECT_EQ(paid, 50.0);
    EXPECT_EQ(loop.summary().total_cost, 6.0);  // robot 2's first move and robot 1's five
  }
}

TEST(TwoRobotOneTask, BlockedCellReleasesTheFirstRobotInstead) {
  // Same map with the cell truly blocked: robot 1 learns it at t = 1 and stops; robot 2 keeps
  // going and makes it (execution has no move failures: 10 moves in 11 steps).
  std::string text = test::readText(scenarioPath("two_robot_one_task.yaml"));
  const size_t at = text.find("\"...u...\"");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 9, "\"...U...\"");
  LoopSetup setup(parseScenario(text, "two_robot_one_task (blocked)"));
  test::Episode e = test::runEpisode(setup, setup.options(3), 11);
  EXPECT_EQ(e.steps[1].belief[0], 1.0);
  EXPECT_EQ(commitment(e.steps[1], 1), std::nullopt);
  EXPECT_EQ(commitment(e.steps[1], 2), std::optional<TaskId>(1));
  EXPECT_EQ(robot(e.steps[10], 2).cell, (Cell{6, 4}));
  EXPECT_EQ(e.summary.collected_reward, 50.0);
}

// ---------------------------------------------------------------- turtlebot experiment (Fig. 8)

TEST(TurtlebotExperiment, PaperSetting) {
  const Scenario s = loadScenario(scenarioPath("turtlebot_experiment.yaml"));
  EXPECT_EQ(s.world.width(), 5);
  EXPECT_EQ(s.world.height(), 5);
  ASSERT_EQ(s.world.numUncertain(), 3);
  int free = 0;
  for (int i = 0; i < 3; ++i) free += !s.world.trulyBlocked(i);
  EXPECT_EQ(free, 1);
  EXPECT_EQ(s.agents.size(), 2u);
  for (const AgentSpec& a : s.agents) EXPECT_EQ(a.kind, "turtlebot");
  ASSERT_TRUE(s.task_generator.has_value());
  EXPECT_EQ(s.task_generator->tasks_alive, 2);
  EXPECT_EQ(s.task_generator->horizon_min, 5);
  EXPECT_EQ(s.task_generator->horizon_max, 9);
  EXPECT_EQ(s.task_generator->reward, (std::vector<double>{0, 10, 18}));
}

TEST(TurtlebotExperiment, TwoTasksAliveUsuallyDifferentSometimesTheSame) {
  LoopSetup setup(loadScenario(scenarioPath("turtlebot_experiment.yaml")));
  // Paper: "We kept the number of tasks at every time instance to be 2 ... The two robots were
  // usually assigned to different tasks ..., yet there are instances when they were assigned to
  // the same task."
  int different = 0, same = 0, paid_two = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const test::Episode e = test::runEpisode(setup, setup.options(seed), 100);
    for (const TraceStep& r : e.steps) {
      int alive = 0;
      for (const TraceTask& k : r.tasks) {
        alive += k.task.t0 <= r.t && r.t < k.task.tf;
        EXPECT_GE(k.task.horizon(), 5);
        EXPECT_LE(k.task.horizon(), 9);
      }
      EXPECT_EQ(alive, 2) << "seed " << seed << " t " << r.t;
      const auto m1 = commitment(r, 1), m2 = commitment(r, 2);
      if (m1 && m2) (*m1 == *m2 ? same : different) += 1;
      for (const CollectedReward& c : r.rewards_collected) paid_two += c.arrivals >= 2;
    }
    EXPECT_EQ(e.summary.vertex_collisions + e.summary.swap_collisions, 0);
    EXPECT_GT(e.summary.pure_reward, 0.0);
  }
  // Measured with these seeds: 330 steps on different tasks, 219 on the same one.
  EXPECT_GT(different, same + same / 4);
  EXPECT_GT(same, 0);
  EXPECT_GT(paid_two, 0);  // joint visits do happen and pay 18
}

// ---------------------------------------------------------------- Segway task emergence (Fig. 6)

constexpr TaskId kOldTask = 1, kNewTask = 2, kLaterTask = 3;
const Cell kNewGoal{6, 2};

// The story of the paper's Fig. 6 on one trace (seeds where the cell [1, 2] stays blocked).
void expectTaskEmergenceStory(const test::Episode& e, const Scenario& s) {
  const std::vector<TraceStep>& r = e.steps;
  ASSERT_GE(r.size(), 10u);
  // t = 0: robot 2 commits to the old task; the new task does not exist yet.
  EXPECT_EQ(commitment(r[0], 2), std::optional<TaskId>(kOldTask));
  for (const TraceTask& k : r[0].tasks) EXPECT_NE(k.task.id, kNewTask);
  // t = 1: the new task appears (t0 = 1 > 0) and robot 3 commits to it first (with robot 1),
  // while robot 2 keeps its task.
  EXPECT_EQ(s.task(kNewTask)->t0, 1);
  EXPECT_EQ(commitment(r[1], 3), std::optional<TaskId>(kNewTask));
  EXPECT_EQ(commitment(r[1], 1), std::optional<TaskId>(kNewTask));
  EXPECT_EQ(commitment(r[1], 2), std::optional<TaskId>(kOldTask));
  // t = 2: robot 2 sees the only way to its goal blocked, so it cannot make tf: it switches to
  // the new task and robot 3 turns idle.
  EXPECT_EQ(r[2].belief[0], 1.0);
  EXPECT_EQ(commitment(r[2], 2), std::optional<TaskId>(kNewTask));
  EXPECT_EQ(commitment(r[2], 3), std::nullopt);
  EXPECT_EQ(commitment(r[2], 1), std::optional<TaskId>(kNewTask));
  EXPECT_EQ(robot(r[2], 3).next_action, grid_action::kIdle);
  // The old task expires unpaid at its tf.
  bool old_paid = false;
  for (const TraceStep& x : r)
    for (const CollectedReward& c : x.rewards_collected)
      if (c.task == kOldTask) {
        old_paid = true;
        EXPECT_EQ(x.t, s.task(kOldTask)->tf);
        EXPECT_EQ(c.arrivals, 0);
      }
  EXPECT_TRUE(old_paid);
  // t = 5: both robots wait next to the goal; robot 1 goes in, robot 2 is held although its
  // policy would enter (checked in the test body through the plan).
  EXPECT_EQ(robot(r[5], 1).cell, (Cell{7, 2}));
  EXPECT_EQ(robot(r[5], 2).cell, (Cell{5, 2}));
  EXPECT_EQ(robot(r[5], 1).next_action, grid_action::kWest);
  EXPECT_EQ(robot(r[5], 2).next_action, grid_action::kIdle);
  // t = 6: robot 1 has arrived and keeps moving, out of the goal, to make room.
  EXPECT_EQ(robot(r[6], 1).cell, kNewGoal);
  EXPECT_NE(robot(r[6], 1).next_action, grid_action::kIdle);
  EXPECT_EQ(commitment(r[6], 1), std::nullopt);
  EXPECT_NE(robot(r[7], 1).cell, kNewGoal);
  // Robot 2 enters afterwards, before tf, and the new task pays for two arrivals.
  const Time tf = s.task(kNewTask)->tf;
  bool robot2_in = false;
  for (const TraceStep& x : r)
    if (x.t <= tf && robot(x, 2).cell == kNewGoal) robot2_in = true;
  EXPECT_TRUE(robot2_in);
  bool new_paid = false;
  for (const CollectedReward& c : r[tf].rewards_collected)
    if (c.task == kNewTask) {
      new_paid = true;
      EXPECT_EQ(c.arrivals, 2);
      EXPECT_EQ(c.reward, 36.0);
    }
  EXPECT_TRUE(new_paid);
  // The later task appears at t = 6 and robot 3 commits to it.
  EXPECT_EQ(commitment(r[6], 3), std::optional<TaskId>(kLaterTask));
  EXPECT_EQ(e.summary.vertex_collisions + e.summary.swap_collisions, 0);
}

TEST(SegwayTaskEmergence, PaperStoryWithSeedOne) {
  LoopSetup setup(loadScenario(scenarioPath("segway_task_emergence.yaml")));
  ClosedLoop loop(setup.scenario, setup.planning, setup.execution, setup.library, setup.options(1));
  test::Episode e;
  e.steps.push_back(loop.start());
  for (int k = 0; k < 12; ++k) {
    e.steps.push_back(loop.step());
    if (loop.time() == 5) {
      // Local resolution decides at t = 5: robots 1 and 2 form one component, and robot 2's own
      // policy action (E, into the goal) was overridden by IDLE.
      const StepPlan& plan = loop.currentPlan();
      bool together = false;
      for (const auto& comp : plan.components)
        together |= std::set<AgentId>(comp.begin(), comp.end()).count(1) &&
                    std::set<AgentId>(comp.begin(), comp.end()).count(2);
      EXPECT_TRUE(together);
      EXPECT_GE(plan.local_resolution_calls, 1);
      const ActiveTask& task = loop.state().book().tasks().at(kNewTask);
      const PolicyValue v = task.policy->evaluate(
          task.task.tf - 5, setup.scenario.world.stateOf({5, 2}), loop.belief());
      EXPECT_EQ(v.action, grid_action::kEast);
    }
  }
  e.summary = loop.summary();
  expectTaskEmergenceStory(e, setup.scenario);
  EXPECT_EQ(e.summary.collected_reward, 46.0);
}

TEST(SegwayTaskEmergence, StoryHoldsWheneverTheCellStaysBlocked) {
  LoopSetup setup(loadScenario(scenarioPath("segway_task_emergence.yaml")));
  int blocked = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const test::Episode e = test::runEpisode(setup, setup.options(seed), 12);
    // With probability 0.05 the cell flips to free in the first step (robot 2 starts outside
    // the flip guard); then robot 2 makes its task and the story differs.
    if (!e.steps[1].true_blocked[0]) continue;
    ++blocked;
    SCOPED_TRACE("seed " + std::to_string(seed));
    expectTaskEmergenceStory(e, setup.scenario);
  }
  EXPECT_GE(blocked, 30);
}

}  // namespace
}  // namespace dtpp
