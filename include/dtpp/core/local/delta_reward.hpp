#pragma once
// delta R of the local resolution problem (paper Section IV, eq. for loc_res): the expected reward
// difference one robot's arrival makes to the task it is committed to, given the other committed
// robots' arrival distribution.

#include <vector>

namespace dtpp {

/// delta R = sum_n P_others(n) (r_{n+1} - r_n), where P_others is the Poisson-binomial arrival
/// distribution of the *other* robots committed to the same task (their reach probabilities
/// V_G, each in [0, 1]) and `certain_arrivals` robots have already arrived. `reward` is the
/// compact form [r_0, r_1, ...] (counts past its end take the last entry). Unitless like the
/// rewards. Throws std::invalid_argument for a reach probability outside [0, 1] or a negative
/// `certain_arrivals`.
double localDeltaReward(const std::vector<double>& reward, const std::vector<double>& others_reach,
                        int certain_arrivals = 0);

}  // namespace dtpp
