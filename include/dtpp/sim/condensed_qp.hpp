#pragma once
// A condensed (state-eliminated) convex QP of an MPC problem. The dynamics equalities are solved
// forward, so the predicted trajectory is an affine function x = S u + s of the stacked inputs u
// and only the inputs remain as decision variables:
//
//   minimize   0.5 u' H u + f' u  +  sum_g (l1_g t_g + l2_g t_g^2)
//   subject to x_lo <= S u + s <= x_hi   (entry i of group g >= 0 is softened to
//                                          x_lo_i - t_g <= (S u + s)_i <= x_hi_i + t_g, t_g >= 0)
//              u_lo <= u <= u_hi
//
// H must be positive definite (the MPC's input and rate weights make it so). Soft groups are the
// exact-penalty slacks of the position boxes: one slack t_g per group, shared by its entries.
// Rows are numbered: x entry i is row i, input j is row S.rows() + j (working sets use these).

#include <Eigen/Core>
#include <vector>

namespace dtpp {

struct SoftGroup {
  double l1 =
      0.0;  ///< Linear penalty per unit of slack (exact penalty when above the multipliers).
  double l2 = 0.0;  ///< Quadratic penalty (> 0, keeps the slack's curvature positive).
};

struct CondensedQp {
  Eigen::MatrixXd H;              ///< n x n, positive definite.
  Eigen::VectorXd f;              ///< n.
  Eigen::MatrixXd S;              ///< m_x x n: predicted entries as a linear function of u.
  Eigen::VectorXd s;              ///< m_x: their offset.
  Eigen::VectorXd x_lo, x_hi;     ///< m_x bounds; +-infinity() for unbounded entries.
  std::vector<int> x_group;       ///< m_x group ids; -1 for hard rows.
  std::vector<SoftGroup> groups;  ///< Penalties of the soft groups.
  Eigen::VectorXd u_lo, u_hi;     ///< n input bounds.

  int numInputs() const { return static_cast<int>(f.size()); }
  int numStateRows() const { return static_cast<int>(s.size()); }
  int numRows() const { return numStateRows() + numInputs(); }
  /// Throws std::invalid_argument when sizes disagree or a group id is out of range.
  void validate() const;
};

}  // namespace dtpp
