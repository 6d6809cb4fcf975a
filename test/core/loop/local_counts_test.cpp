// Local-resolution counts of the summary (issue 16): the component sizes partition every robot
// at every executed step, Loc_res runs once per component of two or more, and with a zero node
// budget every call returns the prioritized fallback's plan.

#include <gtest/gtest.h>

#include "loop_test_support.hpp"

namespace dtpp {
namespace {

using test::LoopSetup;
using test::scenarioPath;

TEST(LocalCounts, ComponentsPartitionTheTeamAndCallsMatch) {
  LoopSetup s(loadScenario(scenarioPath("dense_8_robots.yaml")));
  const int steps = 25;
  for (long budget : {200000L, 0L}) {
    SCOPED_TRACE(budget);
    ClosedLoopOptions o = s.options(3);
    o.planner.local.node_budget = budget;
    const test::Episode e = test::runEpisode(s, o, steps);
    const LocalResolutionCounts& c = e.summary.local;
    int robots = 0, multi = 0;
    for (const auto& [size, n] : c.component_sizes) {
      robots += size * n;
      multi += size >= 2 ? n : 0;
    }
    EXPECT_EQ(robots, steps * static_cast<int>(s.scenario.agents.size()));
    EXPECT_EQ(c.calls, multi);
    ASSERT_GT(c.calls, 0) << "the dense scenario has adjacent robots";
    EXPECT_LE(c.fallback_plans, c.calls);
    if (budget == 0) {
      EXPECT_EQ(c.fallback_plans, c.calls) << "no exact search: always the fallback";
      EXPECT_EQ(c.budget_exhausted, c.calls);
    }
    const nlohmann::json j = summaryToJson(e.summary).at("local_resolution");
    EXPECT_EQ(j.at("calls").get<int>(), c.calls);
    EXPECT_DOUBLE_EQ(j.at("fallback_rate").get<double>(), double(c.fallback_plans) / c.calls);
  }
}

}  // namespace
}  // namespace dtpp
