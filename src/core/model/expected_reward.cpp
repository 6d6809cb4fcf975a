#include "dtpp/core/expected_reward.hpp"

#include <algorithm>

namespace dtpp {

std::vector<double> arrivalDistribution(const std::vector<double>& p) {
  std::vector<double> dist(p.size() + 1, 0.0);
  dist[0] = 1.0;
  // Adding one agent at a time: P_new[i] = P[i] (1 - p) + P[i - 1] p.
  for (size_t j = 0; j < p.size(); ++j)
    for (size_t i = j + 2; i-- > 0;) {  // i = j + 1 down to 0
      const double stay = dist[i] * (1.0 - p[j]);
      dist[i] = stay + (i > 0 ? dist[i - 1] * p[j] : 0.0);
    }
  return dist;
}

double rewardForArrivals(const std::vector<double>& reward, int arrivals) {
  if (reward.empty()) return 0.0;
  const size_t i = std::min(static_cast<size_t>(std::max(arrivals, 0)), reward.size() - 1);
  return reward[i];
}

double expectedPureReward(const std::vector<double>& reward, const std::vector<double>& reach,
                          const std::vector<double>& value_cost, int certain_arrivals) {
  const std::vector<double> dist = arrivalDistribution(reach);
  double total = 0.0;
  for (size_t i = 0; i < dist.size(); ++i)
    total += dist[i] * rewardForArrivals(reward, static_cast<int>(i) + certain_arrivals);
  for (double v : value_cost) total += v;
  return total;
}

double marginalArrivalReward(const std::vector<double>& reward,
                             const std::vector<double>& others_distribution, int certain_arrivals) {
  double total = 0.0;
  for (size_t n = 0; n < others_distribution.size(); ++n) {
    const int k = static_cast<int>(n) + certain_arrivals;
    total +=
        others_distribution[n] * (rewardForArrivals(reward, k + 1) - rewardForArrivals(reward, k));
  }
  return total;
}

}  // namespace dtpp
