#pragma once
/// @file
/// `duration`: the total duration of a span, sum of its time steps (docs/trajectory.md, "Time").

#include <Eigen/Core>
#include <string>
#include <vector>

#include "constraints/constraint_registry.h"
#include "core/nlp/constraint_block.h"

namespace wbp {

/// 1 row (s): min <= sum_i h_i <= max over the bound h blocks (each of size 1). Linear: ones
/// in the Jacobian, zero Hessian (provided, empty).
class DurationConstraint : public ConstraintBlock {
 public:
  /// @throws std::invalid_argument for no steps or min > max.
  DurationConstraint(std::string name, int num_steps, double min, double max);

  int num_rows() const override { return 1; }
  std::vector<int> block_sizes() const override { return std::vector<int>(num_steps_, 1); }
  Eigen::VectorXd lower_bounds() const override { return Eigen::VectorXd::Constant(1, min_); }
  Eigen::VectorXd upper_bounds() const override { return Eigen::VectorXd::Constant(1, max_); }
  /// "<name>[duration]".
  std::string row_name(int row) const override;
  std::vector<SparsityPattern> jacobian_structure() const override;
  void Evaluate(const TermContext& x, Eigen::Ref<Eigen::VectorXd> g,
                const BlockOutputs* jacobian) const override;
  bool has_hessian() const override { return true; }

 private:
  int num_steps_;
  double min_, max_;
};

/// The registry entry of `duration`: fields `min` / `max` (s, either may be absent = free) or
/// `value` (s, fixed). Sums h[k] of the span's knots that have one (k >= 1).
ConstraintType DurationConstraintType();

}  // namespace wbp
