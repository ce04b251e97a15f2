#include "constraints/trajectory/angular_momentum_integration_constraint.h"

#include <stdexcept>

namespace wbp {
namespace {
constexpr int kPrev = 0, kNext = 1, kRate = 2, kH = 3;
}  // namespace

AngularMomentumIntegrationConstraint::AngularMomentumIntegrationConstraint(std::string name,
                                                                           double weight)
    : ConstraintBlock(std::move(name)), weight_(weight) {
  if (!(weight_ > 0.0)) throw std::invalid_argument(this->name() + ": weight must be positive");
}

std::string AngularMomentumIntegrationConstraint::row_name(int row) const {
  static const char* names[] = {"angular_momentum_x", "angular_momentum_y", "angular_momentum_z"};
  if (row < 0 || row >= 3) return ConstraintBlock::row_name(row);
  return name() + "[" + names[row] + "]";
}

std::vector<SparsityPattern> AngularMomentumIntegrationConstraint::jacobian_structure() const {
  std::vector<SparsityPattern> patterns(4);
  for (int i = 0; i < 3; ++i) {
    patterns[kPrev].Add(i, i);
    patterns[kNext].Add(i, i);
    patterns[kRate].Add(i, i);
    patterns[kH].Add(i, 0);
  }
  return patterns;
}

void AngularMomentumIntegrationConstraint::Evaluate(const TermContext& x,
                                                    Eigen::Ref<Eigen::VectorXd> g,
                                                    const BlockOutputs* jacobian) const {
  const double h = x[kH][0];
  g = (x[kNext] - x[kPrev] - h * x[kRate]) / weight_;
  if (!jacobian) return;
  for (int i = 0; i < 3; ++i) {
    (*jacobian)[kPrev][i] = -1.0 / weight_;
    (*jacobian)[kNext][i] = 1.0 / weight_;
    (*jacobian)[kRate][i] = -h / weight_;
    (*jacobian)[kH][i] = -x[kRate][i] / weight_;
  }
}

std::vector<HessianBlockPattern> AngularMomentumIntegrationConstraint::hessian_structure() const {
  HessianBlockPattern pair;
  pair.block_a = kH;
  pair.block_b = kRate;
  for (int i = 0; i < 3; ++i) pair.pattern.Add(0, i);
  return {pair};
}

void AngularMomentumIntegrationConstraint::EvaluateHessian(
    const TermContext&, const Eigen::Ref<const Eigen::VectorXd>& lambda,
    const BlockOutputs& hessian) const {
  for (int i = 0; i < 3; ++i) hessian[0][i] = -lambda[i] / weight_;
}

}  // namespace wbp
