#pragma once
// One PBVI backup of (h, s) on a FactoredModel: the same result as the reference backup up to
// rounding, computed once per distinct (environment matrix, successor, observation group) instead
// of once per (action, successor, observation).

#include <Eigen/Core>

#include "alpha_vector_policy.hpp"
#include "factored_model.hpp"

namespace dtpp::detail {

class FactoredBackup {
 public:
  /// `points` holds one belief per row. References are kept: they must outlive the backup.
  FactoredBackup(const FactoredModel& model, const Eigen::MatrixXd& points, double tol,
                 double value_tol)
      : m_(model), points_(points), tol_(tol), vtol_(value_tol) {}

  /// The alpha set of state s at steps-to-go h from the sets at h - 1. Thread-safe (const).
  AlphaSet run(const AlphaVectorPolicy& policy, int h, StateId s) const;

 private:
  const FactoredModel& m_;
  const Eigen::MatrixXd& points_;
  double tol_, vtol_;
};

}  // namespace dtpp::detail
