#pragma once
/// @file
/// The quadratic posture cost of IK: (q - q_nom)' diag(w) (q - q_nom) on raw coordinates.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/nlp/constraint_block.h"

namespace wbp {

/// f(q) = sum_i w_i (q_i - q_nom_i)^2 over one block of raw coordinates (units of q squared
/// times the weight), with exact gradient 2 w .* (q - q_nom) and constant diagonal Hessian 2 w.
class QuadraticPostureCost : public CostTerm {
 public:
  /// @throws std::invalid_argument if sizes differ or a weight is negative or not finite.
  QuadraticPostureCost(std::string name, Eigen::VectorXd q_nominal, Eigen::VectorXd weights);

  std::vector<int> block_sizes() const override { return {static_cast<int>(q_nominal_.size())}; }
  double Evaluate(const TermContext& x, const BlockOutputs* gradient) const override;
  bool has_hessian() const override { return true; }
  std::vector<HessianBlockPattern> hessian_structure() const override;
  void EvaluateHessian(const TermContext& x, double sigma,
                       const BlockOutputs& hessian) const override;

 private:
  Eigen::VectorXd q_nominal_;
  Eigen::VectorXd weights_;
};

}  // namespace wbp
