// delta R against enumeration of every arrival outcome of the other robots.

#include "dtpp/core/local/delta_reward.hpp"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

namespace dtpp {
namespace {

double rewardAt(const std::vector<double>& r, int n) {
  return r.empty() ? 0.0 : r[std::min<size_t>(n, r.size() - 1)];
}

TEST(LocalDeltaReward, MatchesEnumeration) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const int others = trial % 6, certain = trial % 3;
    std::vector<double> reach(others), reward(1 + trial % 5);
    for (double& p : reach) p = u(rng);
    for (double& r : reward) r = 20.0 * u(rng);
    double truth = 0.0;
    for (int mask = 0; mask < (1 << others); ++mask) {
      double p = 1.0;
      int n = certain;
      for (int j = 0; j < others; ++j) {
        const bool in = (mask >> j) & 1;
        p *= in ? reach[j] : 1.0 - reach[j];
        n += in;
      }
      truth += p * (rewardAt(reward, n + 1) - rewardAt(reward, n));
    }
    EXPECT_NEAR(localDeltaReward(reward, reach, certain), truth, 1e-12);
  }
}

TEST(LocalDeltaReward, PaperExamples) {
  // (0, 50, 50): with the other robot sure to arrive, a second arrival adds nothing.
  EXPECT_DOUBLE_EQ(localDeltaReward({0, 50, 50}, {1.0}), 0.0);
  EXPECT_DOUBLE_EQ(localDeltaReward({0, 50, 50}, {0.0}), 50.0);
  EXPECT_DOUBLE_EQ(localDeltaReward({0, 10, 18}, {0.5}), 0.5 * 10 + 0.5 * 8);
  EXPECT_DOUBLE_EQ(localDeltaReward({0, 0, 8}, {}), 0.0);
  EXPECT_DOUBLE_EQ(localDeltaReward({0, 0, 8}, {}, 1), 8.0);
}

TEST(LocalDeltaReward, RejectsBadInput) {
  EXPECT_THROW(localDeltaReward({0, 1}, {1.5}), std::invalid_argument);
  EXPECT_THROW(localDeltaReward({0, 1}, {0.5}, -1), std::invalid_argument);
}

}  // namespace
}  // namespace dtpp
