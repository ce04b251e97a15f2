#pragma once
/// @file
/// The angular momentum rows of `integration` (docs/trajectory.md, "Integration").

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/nlp/constraint_block.h"

namespace wbp {

/// 3 rows (m s, world axes), backward Euler: (L[k] - L[k-1] - L'[k] h[k]) / W_g, W_g = m |g|
/// (N). Bound to [L[k-1], L[k], L'[k], h[k]]. Bilinear in L' and h: constant Hessian.
class AngularMomentumIntegrationConstraint : public ConstraintBlock {
 public:
  /// @param weight W_g (N). @throws std::invalid_argument if not positive.
  AngularMomentumIntegrationConstraint(std::string name, double weight);

  int num_rows() const override { return 3; }
  std::vector<int> block_sizes() const override { return {3, 3, 3, 1}; }
  Eigen::VectorXd lower_bounds() const override { return Eigen::VectorXd::Zero(3); }
  Eigen::VectorXd upper_bounds() const override { return Eigen::VectorXd::Zero(3); }
  /// "<name>[angular_momentum_x|y|z]".
  std::string row_name(int row) const override;
  std::vector<SparsityPattern> jacobian_structure() const override;
  void Evaluate(const TermContext& x, Eigen::Ref<Eigen::VectorXd> g,
                const BlockOutputs* jacobian) const override;
  bool has_hessian() const override { return true; }
  /// Pair (h, L'): -lambda / W_g.
  std::vector<HessianBlockPattern> hessian_structure() const override;
  void EvaluateHessian(const TermContext& x, const Eigen::Ref<const Eigen::VectorXd>& lambda,
                       const BlockOutputs& hessian) const override;

 private:
  double weight_;
};

}  // namespace wbp
