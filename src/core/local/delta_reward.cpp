#include "dtpp/core/local/delta_reward.hpp"

#include <stdexcept>
#include <string>

#include "dtpp/core/expected_reward.hpp"

namespace dtpp {

double localDeltaReward(const std::vector<double>& reward, const std::vector<double>& others_reach,
                        int certain_arrivals) {
  for (double p : others_reach)
    if (!(p >= 0.0 && p <= 1.0))
      throw std::invalid_argument("localDeltaReward: reach probability " + std::to_string(p) +
                                  " outside [0, 1]");
  if (certain_arrivals < 0)
    throw std::invalid_argument("localDeltaReward: negative certain_arrivals " +
                                std::to_string(certain_arrivals));
  return marginalArrivalReward(reward, arrivalDistribution(others_reach), certain_arrivals);
}

}  // namespace dtpp
