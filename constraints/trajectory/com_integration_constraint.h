#pragma once
/// @file
/// The centre-of-mass rows of `integration` (docs/trajectory.md, "Integration").

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/nlp/constraint_block.h"

namespace wbp {

/// 6 rows, world axes:
///   rows 0-2 (m), trapezoidal:      r[k] - r[k-1] - (r'[k] + r'[k-1]) h[k] / 2
///   rows 3-5 (m/s), backward Euler: r'[k] - r'[k-1] - r''[k] h[k]
/// Bound to [r[k-1], r[k], r'[k-1], r'[k], r''[k], h[k]]. Bilinear: constant Hessian.
class ComIntegrationConstraint : public ConstraintBlock {
 public:
  explicit ComIntegrationConstraint(std::string name) : ConstraintBlock(std::move(name)) {}

  int num_rows() const override { return 6; }
  std::vector<int> block_sizes() const override { return {3, 3, 3, 3, 3, 1}; }
  Eigen::VectorXd lower_bounds() const override { return Eigen::VectorXd::Zero(6); }
  Eigen::VectorXd upper_bounds() const override { return Eigen::VectorXd::Zero(6); }
  /// "<name>[com_x]" .. "<name>[com_velocity_z]".
  std::string row_name(int row) const override;
  std::vector<SparsityPattern> jacobian_structure() const override;
  void Evaluate(const TermContext& x, Eigen::Ref<Eigen::VectorXd> g,
                const BlockOutputs* jacobian) const override;
  bool has_hessian() const override { return true; }
  /// Pairs (h, r'[k-1]), (h, r'[k]): -lambda_r / 2; (h, r''[k]): -lambda_r'.
  std::vector<HessianBlockPattern> hessian_structure() const override;
  void EvaluateHessian(const TermContext& x, const Eigen::Ref<const Eigen::VectorXd>& lambda,
                       const BlockOutputs& hessian) const override;
};

}  // namespace wbp
