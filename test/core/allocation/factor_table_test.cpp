// FactorTable against the lead's dtpp::expectedPureReward, subset by subset.
#include "dtpp/core/allocation/factor_table.hpp"

#include <gtest/gtest.h>

#include <random>

#include "dtpp/core/allocation/random_problem.hpp"
#include "dtpp/core/expected_reward.hpp"

namespace dtpp {
namespace {

TEST(FactorTable, EveryEntryIsTheExpectedPureReward) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    AllocationTask task;
    task.id = 1;
    task.reward = paperRewardShapes()[trial % 5];
    const int n = 1 + trial % 9;
    for (int j = 0; j < n; ++j)
      task.candidates.push_back({10 + 3 * j, uniform01(rng), -5.0 * uniform01(rng)});
    if (trial % 3 == 0) task.arrived = {1};
    if (trial % 7 == 0) task.arrived = {1, 2, 3};
    const FactorTable table = FactorTable::fromTask(task);
    ASSERT_EQ(table.size(), n);
    for (std::uint32_t mask = 0; mask < (1u << n); ++mask) {
      std::vector<double> reach, cost;
      for (int j = 0; j < n; ++j)
        if (mask & (1u << j)) {
          reach.push_back(task.candidates[j].reach_probability);
          cost.push_back(task.candidates[j].value_cost);
        }
      const double expected =
          expectedPureReward(task.reward, reach, cost, static_cast<int>(task.arrived.size()));
      ASSERT_NEAR(table.value(mask), expected, 1e-12) << "trial " << trial << " mask " << mask;
    }
  }
}

TEST(FactorTable, TwoAgentClosedForm) {
  // Paper's P_c example: P_c[1] = p1 (1 - p2) + (1 - p1) p2, P_c[2] = p1 p2.
  AllocationTask task{1, {0, 5, 8}, {}, {{1, 0.6, -1.0}, {2, 0.3, -2.0}}};
  const FactorTable t = FactorTable::fromTask(task);
  EXPECT_DOUBLE_EQ(t.value(0b00), 0.0);
  EXPECT_NEAR(t.value(0b01), 5 * 0.6 - 1.0, 1e-12);
  EXPECT_NEAR(t.value(0b10), 5 * 0.3 - 2.0, 1e-12);
  EXPECT_NEAR(t.value(0b11), 5 * (0.6 * 0.7 + 0.4 * 0.3) + 8 * 0.18 - 3.0, 1e-12);
  EXPECT_EQ(t.maskOf({2}), 0b10u);
  EXPECT_EQ(t.indexOf(3), -1);
  EXPECT_THROW(t.maskOf({3}), std::invalid_argument);
}

TEST(FactorTable, CertainArrivalsShiftTheReward) {
  // One agent already arrived at a (0,5,5) task: the task is worth 5 whatever happens, so a
  // committed candidate only adds its cost.
  AllocationTask task{1, {0, 5, 5}, {7}, {{1, 0.9, -1.5}}};
  const FactorTable t = FactorTable::fromTask(task);
  EXPECT_DOUBLE_EQ(t.value(0), 5.0);
  EXPECT_NEAR(t.value(1), 3.5, 1e-12);
}

TEST(FactorTable, RejectsBadShapes) {
  EXPECT_THROW(FactorTable({2, 1}, {0, 0, 0, 0}), std::invalid_argument);
  EXPECT_THROW(FactorTable({1, 2}, {0, 0, 0}), std::invalid_argument);
  std::vector<AgentId> many;
  for (int i = 0; i <= FactorTable::kMaxCandidates; ++i) many.push_back(i);
  EXPECT_THROW(FactorTable(many, std::vector<double>(std::size_t{1} << many.size())),
               std::invalid_argument);
  AllocationTask unsorted{1, {0, 1}, {}, {{2, 0.5, 0}, {1, 0.5, 0}}};
  EXPECT_THROW(FactorTable::fromTask(unsorted), std::invalid_argument);
}

}  // namespace
}  // namespace dtpp
