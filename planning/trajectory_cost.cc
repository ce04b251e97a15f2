#include "planning/trajectory_cost.h"

#include <stdexcept>

namespace wbp {

KnotRunningCost::KnotRunningCost(std::string name, std::vector<WeightedBlock> blocks)
    : CostTerm(std::move(name)), blocks_(std::move(blocks)) {
  for (std::size_t b = 0; b < blocks_.size(); ++b) {
    const WeightedBlock& block = blocks_[b];
    const std::string where = "KnotRunningCost '" + this->name() + "' block " + std::to_string(b);
    if (block.target.size() == 0 || block.target.size() != block.weights.size()) {
      throw std::invalid_argument(where + ": target and weights must be non-empty, same size");
    }
    if (!block.target.allFinite() || !block.weights.allFinite() ||
        (block.weights.array() < 0.0).any()) {
      throw std::invalid_argument(where + ": targets must be finite and weights finite, >= 0");
    }
  }
}

std::vector<int> KnotRunningCost::block_sizes() const {
  std::vector<int> sizes = {1};
  for (const WeightedBlock& block : blocks_) sizes.push_back(static_cast<int>(block.target.size()));
  return sizes;
}

double KnotRunningCost::Evaluate(const TermContext& x, const BlockOutputs* gradient) const {
  const double h = x[0][0];
  double running = 0.0;
  for (std::size_t b = 0; b < blocks_.size(); ++b) {
    const WeightedBlock& block = blocks_[b];
    const auto value = x[static_cast<int>(b) + 1];
    running += (block.weights.array() * (value - block.target).array().square()).sum();
    if (gradient) {
      (*gradient)[static_cast<int>(b) + 1] =
          2.0 * h * (block.weights.array() * (value - block.target).array()).matrix();
    }
  }
  if (gradient) (*gradient)[0][0] = running;
  return h * running;
}

std::vector<HessianBlockPattern> KnotRunningCost::hessian_structure() const {
  std::vector<HessianBlockPattern> patterns;
  for (std::size_t b = 0; b < blocks_.size(); ++b) {
    const int size = static_cast<int>(blocks_[b].target.size());
    HessianBlockPattern diagonal{static_cast<int>(b) + 1, static_cast<int>(b) + 1, {}};
    HessianBlockPattern with_h{static_cast<int>(b) + 1, 0, {}};
    for (int i = 0; i < size; ++i) {
      diagonal.pattern.Add(i, i);
      with_h.pattern.Add(i, 0);
    }
    patterns.push_back(std::move(diagonal));
    patterns.push_back(std::move(with_h));
  }
  return patterns;
}

void KnotRunningCost::EvaluateHessian(const TermContext& x, double sigma,
                                      const BlockOutputs& hessian) const {
  const double h = x[0][0];
  for (std::size_t b = 0; b < blocks_.size(); ++b) {
    const WeightedBlock& block = blocks_[b];
    const auto value = x[static_cast<int>(b) + 1];
    hessian[static_cast<int>(2 * b)] = 2.0 * sigma * h * block.weights;
    hessian[static_cast<int>(2 * b + 1)] =
        2.0 * sigma * (block.weights.array() * (value - block.target).array()).matrix();
  }
}

}  // namespace wbp
