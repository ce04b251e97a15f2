#pragma once
/// @file
/// The |q|^2 = 1 rows that the backends without manifolds (SLSQP, IPOPT) append to a problem,
/// one per unit quaternion, written once for all of them.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/nlp/problem.h"

namespace wbp {

/// Row k is the residual |q_k|^2 - 1 (dimensionless) of the unit quaternion q_k = x[o_k .. o_k+3]
/// (o_k = problem.unit_quaternion_offsets()[k]). Its Jacobian is 2 q_k' on those four columns
/// and the Hessian of mu_k (|q_k|^2 - 1) is 2 mu_k on their diagonal. Immutable; evaluation
/// writes into the caller's buffers and never allocates.
class UnitQuaternionRows {
 public:
  explicit UnitQuaternionRows(std::vector<int> offsets);
  /// The rows of `problem`'s unit quaternions.
  explicit UnitQuaternionRows(const Problem& problem);

  int num_rows() const { return static_cast<int>(offsets_.size()); }
  const std::vector<int>& offsets() const { return offsets_; }
  /// Number of Jacobian entries: 4 per row.
  int num_jacobian_entries() const { return 4 * num_rows(); }
  /// Column of Jacobian entry i (0..3) of row k.
  int jacobian_column(int k, int i) const { return offsets_[k] + i; }

  /// residuals[k] = |q_k|^2 - 1, k < num_rows().
  void Residuals(const double* x, double* residuals) const;
  /// values[4 k + i] = 2 q_k[i], the Jacobian entries in row order.
  void JacobianValues(const double* x, double* values) const;
  /// gradient += sum_k 2 mu_k q_k (the rows' part of J' mu).
  void AddTransposedJacobianTimes(const Eigen::Ref<const Eigen::VectorXd>& x,
                                  const Eigen::Ref<const Eigen::VectorXd>& mu,
                                  Eigen::Ref<Eigen::VectorXd> gradient) const;
  /// max_k ||q_k|^2 - 1| (0 without quaternions); *worst_row = its k (or -1) if non-null.
  double MaxViolation(const Eigen::Ref<const Eigen::VectorXd>& x, int* worst_row = nullptr) const;
  /// "<block>[i] |q|^2 = 1" for messages (allocates).
  std::string RowName(const Problem& problem, int k) const;

 private:
  std::vector<int> offsets_;
};

/// problem.MaxViolation(x) and the |q|^2 = 1 rows' violation, the larger of the two: the
/// max_violation every backend reports.
double MaxViolationWithQuaternions(Problem& problem, const Eigen::Ref<const Eigen::VectorXd>& x);

}  // namespace wbp
