#include "planning/posture_cost.h"

#include <cmath>
#include <stdexcept>

namespace wbp {

QuadraticPostureCost::QuadraticPostureCost(std::string name, Eigen::VectorXd q_nominal,
                                           Eigen::VectorXd weights)
    : CostTerm(std::move(name)), q_nominal_(std::move(q_nominal)), weights_(std::move(weights)) {
  if (q_nominal_.size() != weights_.size()) {
    throw std::invalid_argument(this->name() + ": " + std::to_string(weights_.size()) +
                                " weights for " + std::to_string(q_nominal_.size()) +
                                " coordinates");
  }
  for (int i = 0; i < weights_.size(); ++i) {
    if (!(weights_[i] >= 0.0) || !std::isfinite(weights_[i])) {
      throw std::invalid_argument(this->name() + ": weight " + std::to_string(i) +
                                  " must be finite and >= 0");
    }
  }
  if (!q_nominal_.allFinite()) {
    throw std::invalid_argument(this->name() + ": nominal posture is not finite");
  }
}

double QuadraticPostureCost::Evaluate(const TermContext& x, const BlockOutputs* gradient) const {
  const auto q = x[0];
  double cost = 0.0;
  for (int i = 0; i < q.size(); ++i) {
    const double e = q[i] - q_nominal_[i];
    cost += weights_[i] * e * e;
  }
  if (gradient) {
    auto g = (*gradient)[0];
    for (int i = 0; i < q.size(); ++i) g[i] = 2.0 * weights_[i] * (q[i] - q_nominal_[i]);
  }
  return cost;
}

std::vector<HessianBlockPattern> QuadraticPostureCost::hessian_structure() const {
  HessianBlockPattern block;
  for (int i = 0; i < weights_.size(); ++i) block.pattern.Add(i, i);
  return {block};
}

void QuadraticPostureCost::EvaluateHessian(const TermContext& x, double sigma,
                                           const BlockOutputs& hessian) const {
  auto h = hessian[0];
  for (int i = 0; i < weights_.size(); ++i) h[i] = 2.0 * sigma * weights_[i];
}

}  // namespace wbp
