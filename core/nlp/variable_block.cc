#include "core/nlp/variable_block.h"

#include <limits>
#include <stdexcept>

namespace wbp {

VariableBlock VariableBlock::Free(std::string name, int size, const Eigen::VectorXd& initial) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (size < 0)
    throw std::invalid_argument("variable block '" + name + "': negative size " +
                                std::to_string(size));
  if (initial.size() != 0 && initial.size() != size)
    throw std::invalid_argument("variable block '" + name + "': initial has size " +
                                std::to_string(initial.size()) + ", expected " +
                                std::to_string(size) + " (or empty for zeros)");
  VariableBlock block;
  block.name = std::move(name);
  block.lower = Eigen::VectorXd::Constant(size, -kInf);
  block.upper = Eigen::VectorXd::Constant(size, kInf);
  block.initial = initial.size() == size ? initial : Eigen::VectorXd::Zero(size);
  return block;
}

VariableBlock VariableBlock::Bounded(std::string name, const Eigen::VectorXd& lower,
                                     const Eigen::VectorXd& upper, const Eigen::VectorXd& initial) {
  if (lower.size() != initial.size() || upper.size() != initial.size())
    throw std::invalid_argument("variable block '" + name + "': lower (" +
                                std::to_string(lower.size()) + "), upper (" +
                                std::to_string(upper.size()) + ") and initial (" +
                                std::to_string(initial.size()) + ") must have one size");
  VariableBlock block;
  block.name = std::move(name);
  block.lower = lower;
  block.upper = upper;
  block.initial = initial.cwiseMax(lower).cwiseMin(upper);
  return block;
}

}  // namespace wbp
