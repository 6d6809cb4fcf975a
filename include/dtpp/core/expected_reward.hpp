#pragma once
// Expected pure reward of a task given the agents committed to it (paper eq. for E[R]).
// The number of arrivals is Poisson-binomial in the agents' reach probabilities V_G. Since V_J is
// the expected *negative* cost, E[R] = sum_i r_i P_c[i] + sum_j V_J(j).

#include <vector>

namespace dtpp {

/// P_c[i] = probability that exactly i of the independent events with probabilities `p` happen.
/// O(n^2) recursion; the result has size p.size() + 1 and sums to one.
std::vector<double> arrivalDistribution(const std::vector<double>& p);

/// r_n for a reward vector [r_0, r_1, ...]; counts past the end take the last entry (more robots
/// than the vector lists add nothing). An empty vector gives 0.
double rewardForArrivals(const std::vector<double>& reward, int arrivals);

/// sum_i r_{i + certain} P_c[i] + sum_j value_cost[j], with `certain` agents that have already
/// arrived (and cost nothing more). `reach` and `value_cost` are per committed agent.
double expectedPureReward(const std::vector<double>& reward, const std::vector<double>& reach,
                          const std::vector<double>& value_cost, int certain_arrivals = 0);

/// sum_n P(n) (r_{n+1} - r_n) for an arrival distribution P of the other agents: the expected
/// reward difference one more arrival makes (the local resolution's delta R).
double marginalArrivalReward(const std::vector<double>& reward,
                             const std::vector<double>& others_distribution,
                             int certain_arrivals = 0);

}  // namespace dtpp
