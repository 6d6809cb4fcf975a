#include "dtpp/core/expected_reward.hpp"

#include <gtest/gtest.h>

#include <random>

namespace dtpp {
namespace {

// Brute force over all 2^n arrival patterns.
std::vector<double> enumerateArrivals(const std::vector<double>& p) {
  const int n = static_cast<int>(p.size());
  std::vector<double> dist(n + 1, 0.0);
  for (int mask = 0; mask < (1 << n); ++mask) {
    double prob = 1.0;
    int count = 0;
    for (int j = 0; j < n; ++j) {
      const bool arrived = (mask >> j) & 1;
      prob *= arrived ? p[j] : 1.0 - p[j];
      count += arrived;
    }
    dist[count] += prob;
  }
  return dist;
}

TEST(ExpectedReward, PoissonBinomialMatchesEnumeration) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<double> p(trial % 9);
    for (double& x : p) x = u(rng);
    const auto fast = arrivalDistribution(p);
    const auto slow = enumerateArrivals(p);
    ASSERT_EQ(fast.size(), slow.size());
    double sum = 0.0;
    for (size_t i = 0; i < fast.size(); ++i) {
      EXPECT_NEAR(fast[i], slow[i], 1e-12);
      sum += fast[i];
    }
    EXPECT_NEAR(sum, 1.0, 1e-12);
  }
}

TEST(ExpectedReward, TwoAgentFormulaOfThePaper) {
  const double p1 = 0.3, p2 = 0.6;
  const auto d = arrivalDistribution({p1, p2});
  EXPECT_NEAR(d[0], (1 - p1) * (1 - p2), 1e-15);
  EXPECT_NEAR(d[1], p1 * (1 - p2) + (1 - p1) * p2, 1e-15);
  EXPECT_NEAR(d[2], p1 * p2, 1e-15);
}

TEST(ExpectedReward, RewardVectorSaturates) {
  const std::vector<double> r = {0, 5, 8};
  EXPECT_EQ(rewardForArrivals(r, 0), 0);
  EXPECT_EQ(rewardForArrivals(r, 2), 8);
  EXPECT_EQ(rewardForArrivals(r, 5), 8);
  EXPECT_EQ(rewardForArrivals({}, 3), 0);
}

// Table I of the paper, t = 0: the formula favours the second agent alone (39.73) over both
// (38.03), contrary to the paper's text (see README, "Table I").
TEST(ExpectedReward, TableIAtTimeZero) {
  const std::vector<double> r = {0, 50, 50};
  const double both = expectedPureReward(r, {0.727, 0.947}, {-3.636, -7.616});
  const double second = expectedPureReward(r, {0.947}, {-7.616});
  const double first = expectedPureReward(r, {0.727}, {-3.636});
  EXPECT_NEAR(both, 50 * (1 - 0.273 * 0.053) - 11.252, 1e-9);
  EXPECT_NEAR(both, 38.0245, 1e-3);
  EXPECT_NEAR(second, 39.734, 1e-3);
  EXPECT_NEAR(first, 32.714, 1e-3);
  EXPECT_GT(second, both);
}

TEST(ExpectedReward, CertainArrivalsShiftTheDistribution) {
  const std::vector<double> r = {0, 0, 8};  // needs two robots
  // One robot already there: a second with p = 0.5 earns 0.5 * 8 minus its cost.
  EXPECT_NEAR(expectedPureReward(r, {0.5}, {-1.0}, 1), 3.0, 1e-12);
  EXPECT_NEAR(expectedPureReward(r, {}, {}, 2), 8.0, 1e-12);
}

TEST(ExpectedReward, MarginalRewardIsTheDiscreteDerivative) {
  const std::vector<double> r = {0, 10, 18};
  const auto others = arrivalDistribution({0.6});
  // With prob 0.4 nobody else arrives (+10), with 0.6 one does (+8).
  EXPECT_NEAR(marginalArrivalReward(r, others), 0.4 * 10 + 0.6 * 8, 1e-12);
  // Consistent with E[R] differences: E[R | me arrives] - E[R | I don't].
  const double with_me = expectedPureReward(r, {1.0, 0.6}, {0, 0});
  const double without = expectedPureReward(r, {0.0, 0.6}, {0, 0});
  EXPECT_NEAR(marginalArrivalReward(r, others), with_me - without, 1e-12);
}

}  // namespace
}  // namespace dtpp
