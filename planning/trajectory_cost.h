#pragma once
/// @file
/// The running cost of one trajectory knot (docs/trajectory.md "Cost"):
/// f = h * sum_b sum_i w_bi (x_bi - target_bi)^2 over the blocks b it is bound to after the
/// time step h, e.g. q (about the moving nominal, raw coordinates), v, r'' and each contact's
/// force and torque. The h factor makes the sum over knots a quadrature of the running cost.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/nlp/constraint_block.h"

namespace wbp {

/// One weighted block of a KnotRunningCost: the target value and diagonal weights (both of the
/// block's size; weights >= 0, in 1 / (unit of the block)^2 per second).
struct WeightedBlock {
  Eigen::VectorXd target;
  Eigen::VectorXd weights;
};

/// f(h, x_1..x_n) = h sum_b sum_i w_bi (x_bi - t_bi)^2, bound to [h, x_1, ..., x_n] (h of size
/// 1). Exact gradient and Hessian (d2f/dx_b2 = 2 h diag(w_b), d2f/dh dx_b = 2 w_b (x_b - t_b),
/// d2f/dh2 = 0).
class KnotRunningCost : public CostTerm {
 public:
  /// @throws std::invalid_argument on empty blocks, size mismatches or negative or non-finite
  /// weights or targets.
  KnotRunningCost(std::string name, std::vector<WeightedBlock> blocks);

  std::vector<int> block_sizes() const override;
  double Evaluate(const TermContext& x, const BlockOutputs* gradient) const override;
  bool has_hessian() const override { return true; }
  std::vector<HessianBlockPattern> hessian_structure() const override;
  void EvaluateHessian(const TermContext& x, double sigma,
                       const BlockOutputs& hessian) const override;

 private:
  std::vector<WeightedBlock> blocks_;
};

}  // namespace wbp
