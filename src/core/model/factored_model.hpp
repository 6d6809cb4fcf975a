#pragma once
// A MOMDP prepared for the factored PBVI backup (PbviAlgorithm::kFactored).
//
// Two facts about grid-like models make most of the work of a plain PBVI backup redundant:
// - An observation whose likelihood column O(s', ., a, o) is proportional to another's carries the
//   same information: both lead to the same posterior, so PBVI picks the same alpha vector for
//   both, and the pair contributes the projection of their summed column. Beyond the sensing
//   distance every observation has the same column, so a state's 2^N_u observations collapse into
//   one group; near an uncertain cell only the cells in range split the groups.
// - Most states share one of a few environment transition matrices (which cells may flip depends
//   only on which are within the guard distance), so those are stored once.

#include <Eigen/Core>
#include <vector>

#include "dtpp/core/momdp.hpp"

namespace dtpp::detail {

/// One successor of (s, a) with its probability in every environment.
struct Branch {
  StateId next = 0;
  Eigen::VectorXd ts;  ///< T_s(s, a, e, next) over e.
  /// The common value when ts is the same in every environment (then the branch's choice of alpha
  /// vector does not depend on the action), else 0.
  double scale = 0.0;
};

struct FactoredModel {
  int num_envs = 0, num_actions = 0;
  std::vector<Eigen::MatrixXd> env_pool;  ///< Distinct T_e matrices, (e, e') entries.
  std::vector<int> env_of;                ///< Index into env_pool per (s, a).
  /// Distinct lists of observation groups; a group is the summed likelihood column over e' of
  /// observations with proportional columns (impossible observations dropped).
  std::vector<std::vector<Eigen::VectorXd>> obs_pool;
  /// The first observation of every group, per obs_pool entry.
  std::vector<std::vector<ObsId>> obs_first;
  std::vector<int> obs_of;                    ///< Index into obs_pool per (s', a).
  std::vector<std::vector<Branch>> branches;  ///< Per (s, a), by increasing next state.
  std::vector<Eigen::VectorXd> cost;          ///< E[J | s, a, e] over e, per (s, a).

  size_t index(StateId s, ActionId a) const { return static_cast<size_t>(s) * num_actions + a; }
};

/// Builds the factored form of a finalized model.
FactoredModel buildFactoredModel(const Momdp& m);

/// Per state s', one observation per group (for collectBeliefPoints); empty when observations
/// depend on the action.
std::vector<std::vector<ObsId>> representativeObservations(const Momdp& m, const FactoredModel& f);

}  // namespace dtpp::detail
