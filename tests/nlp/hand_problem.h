#pragma once
/// @file
/// A small hand-written problem with known Jacobian and Hessian structure, used by the Problem
/// unit tests: blocks a (size 2) and b (size 3, bounded), two constraints and one cost.
///   c1(a, b) = [a0 * b1, a1^2 + b2]                       (bound to (a, b))
///   c2(b, a) = [b0 * a1]                                  (bound to (b, a))
///   f(a, b)  = a0^2 + a0 a1 + a1^2 + b0^2                 (bound to (a, b))

#include <memory>

#include "core/nlp/problem.h"

namespace wbp::testing {

/// c1 = [a0 b1, a1^2 + b2] with bounds [0, 1] x [-inf, 2].
class HandConstraint1 : public ConstraintBlock {
 public:
  HandConstraint1() : ConstraintBlock("c1") {}
  int num_rows() const override { return 2; }
  std::vector<int> block_sizes() const override { return {2, 3}; }
  Eigen::VectorXd lower_bounds() const override;
  Eigen::VectorXd upper_bounds() const override;
  std::vector<SparsityPattern> jacobian_structure() const override;
  void Evaluate(const TermContext& x, Eigen::Ref<Eigen::VectorXd> g,
                const BlockOutputs* jacobian) const override;
  bool has_hessian() const override { return true; }
  std::vector<HessianBlockPattern> hessian_structure() const override;
  void EvaluateHessian(const TermContext& x, const Eigen::Ref<const Eigen::VectorXd>& lambda,
                       const BlockOutputs& hessian) const override;
};

/// c2 = [b0 a1] == 0.5, bound to (b, a); its Hessian pattern is declared as (a, b) so that it
/// maps to an upper-triangular global position and must be transposed.
class HandConstraint2 : public ConstraintBlock {
 public:
  HandConstraint2() : ConstraintBlock("c2") {}
  int num_rows() const override { return 1; }
  std::vector<int> block_sizes() const override { return {3, 2}; }
  Eigen::VectorXd lower_bounds() const override;
  Eigen::VectorXd upper_bounds() const override;
  std::string row_name(int row) const override { return "c2_product"; }
  std::vector<SparsityPattern> jacobian_structure() const override;
  void Evaluate(const TermContext& x, Eigen::Ref<Eigen::VectorXd> g,
                const BlockOutputs* jacobian) const override;
  bool has_hessian() const override { return true; }
  std::vector<HessianBlockPattern> hessian_structure() const override;
  void EvaluateHessian(const TermContext& x, const Eigen::Ref<const Eigen::VectorXd>& lambda,
                       const BlockOutputs& hessian) const override;
};

/// f = a0^2 + a0 a1 + a1^2 + b0^2.
class HandCost : public CostTerm {
 public:
  HandCost() : CostTerm("hand_cost") {}
  std::vector<int> block_sizes() const override { return {2, 3}; }
  double Evaluate(const TermContext& x, const BlockOutputs* gradient) const override;
  bool has_hessian() const override { return true; }
  std::vector<HessianBlockPattern> hessian_structure() const override;
  void EvaluateHessian(const TermContext& x, double sigma,
                       const BlockOutputs& hessian) const override;
};

/// The assembled (not yet finalized) hand problem.
Problem MakeHandProblem();

}  // namespace wbp::testing
