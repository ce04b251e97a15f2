#include "core/nlp/variable_block.h"

#include <limits>

namespace wbp {

VariableBlock VariableBlock::Free(std::string name, int size, const Eigen::VectorXd& initial) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  VariableBlock block;
  block.name = std::move(name);
  block.lower = Eigen::VectorXd::Constant(size, -kInf);
  block.upper = Eigen::VectorXd::Constant(size, kInf);
  block.initial = initial.size() == size ? initial : Eigen::VectorXd::Zero(size);
  return block;
}

VariableBlock VariableBlock::Bounded(std::string name, const Eigen::VectorXd& lower,
                                     const Eigen::VectorXd& upper, const Eigen::VectorXd& initial) {
  VariableBlock block;
  block.name = std::move(name);
  block.lower = lower;
  block.upper = upper;
  block.initial = initial.cwiseMax(lower).cwiseMin(upper);
  return block;
}

}  // namespace wbp
