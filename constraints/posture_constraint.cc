#include "constraints/posture_constraint.h"

#include <stdexcept>

namespace wbp {
namespace {

const PostureKinematics& CheckedKinematics(const std::shared_ptr<const PostureKinematics>& k,
                                           const std::string& name) {
  if (!k) throw std::invalid_argument(name + ": null PostureKinematics");
  return *k;
}

}  // namespace

PostureConstraint::PostureConstraint(std::string name,
                                     std::shared_ptr<const PostureKinematics> kinematics,
                                     int num_rows, std::vector<int> tangent_dependencies)
    : ConstraintBlock(std::move(name)),
      kinematics_(std::move(kinematics)),
      num_rows_(num_rows),
      jacobian_map_(CheckedKinematics(kinematics_, this->name()).model(), num_rows,
                    std::move(tangent_dependencies), this->name()) {
  J_tangent_ = Eigen::MatrixXd::Zero(num_rows_, kinematics_->model().nv);
  lower_ = upper_ = Eigen::VectorXd::Zero(num_rows_);
}

void PostureConstraint::SetRowBounds(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) {
  if (lower.size() != num_rows_ || upper.size() != num_rows_) {
    throw std::invalid_argument(name() + ": bounds must have " + std::to_string(num_rows_) +
                                " rows");
  }
  if ((lower.array() > upper.array()).any()) {
    throw std::invalid_argument(name() + ": a lower bound exceeds its upper bound");
  }
  lower_ = lower;
  upper_ = upper;
}

void PostureConstraint::SetRowNames(std::vector<std::string> names) {
  if (static_cast<int>(names.size()) != num_rows_) {
    throw std::invalid_argument(name() + ": expected " + std::to_string(num_rows_) + " row names");
  }
  row_names_ = std::move(names);
}

std::string PostureConstraint::row_name(int row) const {
  if (row >= 0 && row < static_cast<int>(row_names_.size())) return row_names_[row];
  return ConstraintBlock::row_name(row);
}

std::vector<int> PostureConstraint::FrameDependencies(const Model& model, int frame_index) {
  return TangentJacobianMap::FrameDependencies(model, frame_index);
}

const Model& PostureConstraint::ModelOf(const std::shared_ptr<const PostureKinematics>& kinematics,
                                        const std::string& owner) {
  return CheckedKinematics(kinematics, owner).model();
}

void PostureConstraint::CheckFrameIndex(const Model& model, int frame, bool allow_world,
                                        const std::string& owner) {
  if ((allow_world && frame == -1) || (frame >= 0 && frame < model.num_frames())) return;
  throw std::invalid_argument(owner + ": frame index " + std::to_string(frame) +
                              " out of range (model '" + model.name + "' has " +
                              std::to_string(model.num_frames()) + " frames)");
}

std::vector<SparsityPattern> PostureConstraint::jacobian_structure() const {
  return {jacobian_map_.Pattern()};
}

void PostureConstraint::Evaluate(const BlockValues& x, Eigen::Ref<Eigen::VectorXd> g,
                                 const BlockOutputs* jacobian) const {
  if (!jacobian) {
    EvaluateTangent(*kinematics_, g, nullptr);
    return;
  }
  J_tangent_.setZero();
  EvaluateTangent(*kinematics_, g, &J_tangent_);
  jacobian_map_.Convert(J_tangent_, kinematics_->tangent_map(), (*jacobian)[0]);
}

}  // namespace wbp
