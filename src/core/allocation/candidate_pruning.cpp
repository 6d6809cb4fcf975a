#include "dtpp/core/allocation/candidate_pruning.hpp"

#include <algorithm>

#include "dtpp/core/expected_reward.hpp"

namespace dtpp {

AllocationProblem pruneCandidates(const AllocationProblem& problem, const PruningParams& params,
                                  PruningStats* stats) {
  AllocationProblem out = problem;
  sortProblem(out);
  PruningStats counts;
  for (AllocationTask& task : out.tasks) {
    const int certain = static_cast<int>(task.arrived.size());
    double r_max = rewardForArrivals(task.reward, certain);
    for (int n = certain; n < static_cast<int>(task.reward.size()); ++n)
      r_max = std::max(r_max, rewardForArrivals(task.reward, n));
    const double headroom = r_max - rewardForArrivals(task.reward, certain);

    std::vector<AllocationCandidate> kept;
    for (const AllocationCandidate& c : task.candidates) {
      if (std::binary_search(task.arrived.begin(), task.arrived.end(), c.agent)) {
        ++counts.already_arrived;
      } else if (c.reach_probability <= params.min_reach) {
        ++counts.below_threshold;
      } else {
        kept.push_back(c);
      }
    }
    if (params.max_candidates > 0 && static_cast<int>(kept.size()) > params.max_candidates) {
      auto score = [headroom](const AllocationCandidate& c) {
        return c.reach_probability * headroom + c.value_cost;
      };
      std::stable_sort(kept.begin(), kept.end(),
                       [&](const AllocationCandidate& a, const AllocationCandidate& b) {
                         const double sa = score(a), sb = score(b);
                         if (sa != sb) return sa > sb;
                         if (a.reach_probability != b.reach_probability)
                           return a.reach_probability > b.reach_probability;
                         return a.agent < b.agent;
                       });
      counts.over_cap += static_cast<int>(kept.size()) - params.max_candidates;
      kept.resize(params.max_candidates);
      std::sort(kept.begin(), kept.end(),
                [](const AllocationCandidate& a, const AllocationCandidate& b) {
                  return a.agent < b.agent;
                });
    }
    task.candidates = std::move(kept);
  }
  if (stats) *stats = counts;
  return out;
}

}  // namespace dtpp
