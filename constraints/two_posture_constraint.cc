#include "constraints/two_posture_constraint.h"

#include <stdexcept>

namespace wbp {
namespace {

const Model& CheckedModel(const std::shared_ptr<const PostureKinematics>& a,
                          const std::shared_ptr<const PostureKinematics>& b,
                          const std::string& name) {
  if (!a || !b) throw std::invalid_argument(name + ": null PostureKinematics");
  if (a->model().nq != b->model().nq || a->model().nv != b->model().nv) {
    throw std::invalid_argument(name + ": the two postures have different models");
  }
  return a->model();
}

}  // namespace

TwoPostureConstraint::TwoPostureConstraint(std::string name,
                                           std::shared_ptr<const PostureKinematics> kinematics_a,
                                           std::shared_ptr<const PostureKinematics> kinematics_b,
                                           int num_rows, std::vector<int> dependencies_a,
                                           std::vector<int> dependencies_b)
    : ConstraintBlock(std::move(name)),
      kinematics_a_(std::move(kinematics_a)),
      kinematics_b_(std::move(kinematics_b)),
      num_rows_(num_rows),
      map_a_(CheckedModel(kinematics_a_, kinematics_b_, this->name()), num_rows,
             std::move(dependencies_a), this->name()),
      map_b_(kinematics_b_->model(), num_rows, std::move(dependencies_b), this->name()) {
  J_a_ = Eigen::MatrixXd::Zero(num_rows_, model().nv);
  J_b_ = Eigen::MatrixXd::Zero(num_rows_, model().nv);
  lower_ = upper_ = Eigen::VectorXd::Zero(num_rows_);
}

std::vector<int> TwoPostureConstraint::block_sizes() const { return {model().nq, model().nq}; }

std::vector<SparsityPattern> TwoPostureConstraint::jacobian_structure() const {
  return {map_a_.Pattern(), map_b_.Pattern()};
}

void TwoPostureConstraint::Evaluate(const BlockValues& x, Eigen::Ref<Eigen::VectorXd> g,
                                    const BlockOutputs* jacobian) const {
  if (!jacobian) {
    EvaluateTangent(*kinematics_a_, *kinematics_b_, g, nullptr, nullptr);
    return;
  }
  J_a_.setZero();
  J_b_.setZero();
  EvaluateTangent(*kinematics_a_, *kinematics_b_, g, &J_a_, &J_b_);
  map_a_.Convert(J_a_, kinematics_a_->tangent_map(), (*jacobian)[0]);
  map_b_.Convert(J_b_, kinematics_b_->tangent_map(), (*jacobian)[1]);
}

void TwoPostureConstraint::SetRowBounds(const Eigen::VectorXd& lower,
                                        const Eigen::VectorXd& upper) {
  if (lower.size() != num_rows_ || upper.size() != num_rows_ ||
      (lower.array() > upper.array()).any()) {
    throw std::invalid_argument(name() + ": bounds need " + std::to_string(num_rows_) +
                                " rows with lower <= upper");
  }
  lower_ = lower;
  upper_ = upper;
}

void TwoPostureConstraint::SetRowNames(std::vector<std::string> names) {
  if (static_cast<int>(names.size()) != num_rows_) {
    throw std::invalid_argument(name() + ": expected " + std::to_string(num_rows_) + " row names");
  }
  row_names_ = std::move(names);
}

std::string TwoPostureConstraint::row_name(int row) const {
  if (row >= 0 && row < static_cast<int>(row_names_.size())) return row_names_[row];
  return ConstraintBlock::row_name(row);
}

}  // namespace wbp
