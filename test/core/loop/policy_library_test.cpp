// PolicyLibrary eviction (issue 16): the policy of a goal no task holds is dropped, a policy a
// task still holds is never dropped, a goal that comes back is synthesized again with the same
// values, and decisions do not depend on eviction (same trace as a library that keeps all).

#include <gtest/gtest.h>

#include <set>

#include "loop_test_support.hpp"

namespace dtpp {
namespace {

using test::LoopSetup;
using test::scenarioPath;

std::string dump(const test::Episode& e) {
  return test::traceText(e);
}

TEST(PolicyLibrary, HeldPolicyStaysEvictedOneComesBackIdentical) {
  LoopSetup s(loadScenario(scenarioPath("turtlebot_experiment.yaml")));
  const std::vector<Cell> goal{{4, 0}};
  TaskPolicyPtr held = s.library.policy(goal, 8);
  EXPECT_EQ(s.library.evictUnused(), 0) << "a held policy is never evicted";
  EXPECT_EQ(s.library.policy(goal, 8).get(), held.get()) << "and is served again";
  EXPECT_EQ(s.library.synthesized(), 1);

  // Values of every (h, s) at the prior and at a skewed belief, before and after eviction.
  const Belief prior = priorBelief(s.scenario.world);
  Belief skewed = prior;
  skewed.setZero();
  skewed[0] = 0.7;
  skewed[prior.size() - 1] = 0.3;
  auto values = [&](const TaskPolicy& p) {
    std::vector<double> v;
    for (int h = 0; h <= 8; ++h)
      for (StateId st = 0; st < s.scenario.world.numStates(); ++st)
        for (const Belief* b : std::vector<const Belief*>{&prior, &skewed}) {
          const PolicyValue x = p.evaluate(h, st, *b);
          v.insert(v.end(), {x.reach_probability, x.value_cost, double(x.action)});
        }
    return v;
  };
  const std::vector<double> before = values(*held);
  held.reset();
  EXPECT_EQ(s.library.evictUnused(), 1);
  EXPECT_EQ(s.library.stored(), 0);
  TaskPolicyPtr again = s.library.policy(goal, 8);
  EXPECT_EQ(s.library.synthesized(), 2) << "an evicted goal is synthesized again";
  EXPECT_EQ(values(*again), before) << "bit-identical values";
}

TEST(PolicyLibrary, ClosedLoopStoresOnlyLiveGoalsAndDecidesAsKeepAll) {
  LoopSetup evicting(loadScenario(scenarioPath("turtlebot_experiment.yaml")));
  LoopSetup keeping(loadScenario(scenarioPath("turtlebot_experiment.yaml")));
  keeping.library.keepAll(true);
  for (std::uint64_t seed : {1ULL, 7ULL}) {
    SCOPED_TRACE(seed);
    EXPECT_EQ(dump(test::runEpisode(evicting, evicting.options(seed), 120)),
              dump(test::runEpisode(keeping, keeping.options(seed), 120)));
  }
  EXPECT_GT(evicting.library.evicted(), 0);
  EXPECT_EQ(keeping.library.evicted(), 0);
  // tasks_alive = 2: at most two live goals plus the two that replace them in the same step.
  EXPECT_LE(evicting.library.peakStored(), 4);
  EXPECT_GT(keeping.library.stored(), 4) << "the case is not vacuous: many goals were seen";
  EXPECT_GE(evicting.library.synthesized(), keeping.library.synthesized());
}

TEST(PolicyLibrary, TaskBookStoresNoMoreThanTheLiveGoals) {
  LoopSetup s(loadScenario(scenarioPath("turtlebot_experiment.yaml")));
  TaskBook book(s.scenario, s.library);
  const std::map<AgentId, Cell> cells{{1, {0, 0}}, {2, {4, 4}}};
  int evictions_seen = 0;
  for (Time t = 0; t < 80; ++t) {
    book.update(t, cells);
    const int before = s.library.evicted();
    book.advance(t + 1, cells);
    evictions_seen += s.library.evicted() > before;
    std::set<std::vector<Cell>> live;
    for (const auto& [id, a] : book.tasks()) {
      std::vector<Cell> g = a.task.goal;
      std::sort(g.begin(), g.end());
      live.insert(g);
    }
    EXPECT_LE(s.library.stored(), static_cast<int>(live.size())) << "t " << t;
  }
  EXPECT_GT(evictions_seen, 5);
}

TEST(PolicyLibrary, WorkerPrefetchesTheComingTasksWithoutChangingDecisions) {
  // The generator's tasks are known ahead: with a worker they are synthesized off the step and
  // claimed at their t0; the trace is the one of synthesis in the step.
  LoopSetup inline_setup(loadScenario(scenarioPath("turtlebot_experiment.yaml")));
  for (int lookahead : {1, 4}) {
    SCOPED_TRACE(lookahead);
    LoopSetup worker_setup(loadScenario(scenarioPath("turtlebot_experiment.yaml")));
    worker_setup.library.startWorker(lookahead);
    EXPECT_EQ(dump(test::runEpisode(worker_setup, worker_setup.options(3), 80)),
              dump(test::runEpisode(inline_setup, inline_setup.options(3), 80)));
    // Every new policy but those of the tasks at t = 0 (nothing is ahead of the start) came
    // from the worker.
    const int at_start = 2;  // tasks_alive
    EXPECT_GT(worker_setup.library.newPolicies(), 10);
    EXPECT_EQ(worker_setup.library.fromWorker(), worker_setup.library.newPolicies() - at_start);
  }
}

TEST(PolicyLibrary, OneCacheForEveryKindOfGoal) {
  // A task with certain goals shares the policy of its cells; a task with goal candidates or
  // another objective has its own, is prefetched like any other and is evicted like any other.
  LoopSetup s(loadScenario(scenarioPath("uncertain_goals.yaml")));
  ASSERT_FALSE(s.scenario.tasks.empty());
  const TaskSpec uncertain = s.scenario.tasks.front();
  ASSERT_FALSE(uncertain.goal_candidates.empty()) << "the scenario's task has goal candidates";
  TaskSpec plain = uncertain;
  plain.goal_candidates.clear();
  plain.goal = {s.scenario.world.goalCandidate(uncertain.goal_candidates.front()).cell};
  const SecondaryObjective own = synthesisOptions(s.scenario.planner).secondary;
  plain.secondary = own;
  TaskPolicyPtr by_cells = s.library.policy(plain.goal, plain.horizon());
  EXPECT_EQ(s.library.policy(plain).get(), by_cells.get()) << "same goal description, one policy";
  TaskPolicyPtr with_candidates = s.library.policy(uncertain);
  EXPECT_NE(with_candidates.get(), by_cells.get());
  EXPECT_EQ(s.library.policy(uncertain).get(), with_candidates.get()) << "served from the cache";
  EXPECT_EQ(s.library.synthesized(), 2);
  EXPECT_EQ(s.library.stored(), 2);
  by_cells.reset();
  with_candidates.reset();
  EXPECT_EQ(s.library.evictUnused(), 2) << "both kinds are evicted";

  LoopSetup w(loadScenario(scenarioPath("uncertain_goals.yaml")));
  w.library.startWorker(1);
  w.library.prefetch(uncertain);
  const TaskPolicyPtr prefetched = w.library.policy(uncertain);
  EXPECT_EQ(w.library.fromWorker(), 1) << "a task with goal candidates is prefetched";
  EXPECT_EQ(w.library.synthesized(), 1);
  // The worker's policy is the one synthesis in the step gives.
  LoopSetup inline_setup(loadScenario(scenarioPath("uncertain_goals.yaml")));
  const TaskPolicyPtr direct = inline_setup.library.policy(uncertain);
  const Belief prior = priorBelief(w.scenario.world);
  for (int h = 0; h <= uncertain.horizon(); ++h)
    for (StateId st = 0; st < w.scenario.world.numStates(); ++st) {
      const PolicyValue a = prefetched->evaluate(h, st, prior), b = direct->evaluate(h, st, prior);
      ASSERT_EQ(a.reach_probability, b.reach_probability) << "h " << h << " s " << st;
      ASSERT_EQ(a.value_cost, b.value_cost);
      ASSERT_EQ(a.action, b.action);
    }
}

// A synthesis that outgrows SynthesisOptions::max_policy_bytes throws SynthesisBudgetExceeded
// from policy(), in the step and from the worker alike (the worker must not take the process
// down), and the library stays usable.
TEST(PolicyLibrary, ASynthesisOverTheBudgetThrowsFromTheStepAndFromTheWorker) {
  const Scenario sc = loadScenario(scenarioPath("uncertain_goals.yaml"));
  const Momdp planning = buildGridMomdp(sc.world, sc.model);
  SynthesisOptions o = synthesisOptions(sc.planner);
  o.max_policy_bytes = 1;
  const TaskSpec task = sc.tasks.front();
  ASSERT_GT(task.horizon(), 0);
  PolicyLibrary in_step(planning, sc.world, o);
  EXPECT_THROW(in_step.policy(task), SynthesisBudgetExceeded);
  PolicyLibrary worker(planning, sc.world, o);
  worker.startWorker(1);
  worker.prefetch(task);
  EXPECT_THROW(worker.policy(task), SynthesisBudgetExceeded);
  EXPECT_THROW(worker.policy(task), SynthesisBudgetExceeded) << "asked again: synthesized again";
  EXPECT_EQ(worker.synthesized(), 0);
  EXPECT_EQ(worker.stored(), 0);
}

}  // namespace
}  // namespace dtpp
