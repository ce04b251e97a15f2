#include "constraints/posture_constraint.h"

#include <stdexcept>

#include "core/kinematics/kinematics.h"
#include "core/kinematics/second_order.h"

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
                    std::move(tangent_dependencies), this->name()),
      hessian_map_(kinematics_->model(), jacobian_map_.raw_columns()) {
  const int nv = kinematics_->model().nv;
  J_tangent_ = Eigen::MatrixXd::Zero(num_rows_, nv);
  H_tangent_ = Eigen::MatrixXd::Zero(nv, nv);
  g_scratch_ = Eigen::VectorXd::Zero(num_rows_);
  gradient_tangent_ = Eigen::VectorXd::Zero(nv);
  input_hessian_ = Eigen::MatrixXd::Zero(nv, nv);
  J_frame_ = Matrix6Xd::Zero(6, nv);
  J_point_ = Eigen::Matrix3Xd::Zero(3, nv);
  lower_ = upper_ = Eigen::VectorXd::Zero(num_rows_);
}

void PostureConstraint::SetInputs(std::vector<KinematicInput> inputs) {
  const Model& m = model();
  for (const KinematicInput& input : inputs) {
    if (input.kind != KinematicInput::Kind::kCenterOfMass) {
      CheckFrameIndex(m, input.frame, false, name());
    }
  }
  inputs_ = std::move(inputs);
  const int size = 3 * static_cast<int>(inputs_.size());
  input_values_ = Eigen::VectorXd::Zero(size);
  input_jacobian_ = Eigen::MatrixXd::Zero(size, m.nv);
  row_jacobian_ = Eigen::MatrixXd::Zero(num_rows_, size);
  gamma_jacobian_ = Eigen::MatrixXd::Zero(size, m.nv);
  input_gradient_ = Eigen::VectorXd::Zero(size);
  input_curvature_ = Eigen::MatrixXd::Zero(size, size);
}

void PostureConstraint::ComputeInputs(const PostureKinematics& kinematics, bool jacobian) const {
  const Model& m = kinematics.model();
  const KinematicsData& data = kinematics.data();
  for (size_t k = 0; k < inputs_.size(); ++k) {
    const KinematicInput& input = inputs_[k];
    const int row = 3 * static_cast<int>(k);
    switch (input.kind) {
      case KinematicInput::Kind::kPoint:
        input_values_.segment<3>(row) = data.X_WF[input.frame] * input.vector_F;
        if (jacobian) {
          PointJacobian(m, data, input.frame, input.vector_F, J_point_);
          input_jacobian_.middleRows<3>(row) = J_point_;
        }
        break;
      case KinematicInput::Kind::kFrameVector: {
        const Eigen::Vector3d u_W = data.X_WF[input.frame].linear() * input.vector_F;
        input_values_.segment<3>(row) = u_W;
        if (jacobian) {
          // du_W = w x u_W = -[u_W]x w.
          FrameJacobian(m, data, input.frame, JacobianFrame::kWorld, J_frame_);
          for (int c = 0; c < m.nv; ++c) {
            input_jacobian_.block<3, 1>(row, c) = J_frame_.block<3, 1>(0, c).cross(u_W);
          }
        }
        break;
      }
      case KinematicInput::Kind::kCenterOfMass:
        input_values_.segment<3>(row) = data.p_WCm;
        if (jacobian) input_jacobian_.middleRows<3>(row) = data.J_com;
        break;
    }
  }
}

void PostureConstraint::AddInputHessians(const PostureKinematics& kinematics, const double* gamma,
                                         const double* Gamma, int size, Eigen::MatrixXd& H) const {
  const Model& m = kinematics.model();
  const KinematicsData& data = kinematics.data();
  for (size_t k = 0; k < inputs_.size(); ++k) {
    const KinematicInput& input = inputs_[k];
    const Eigen::Vector3d weights(gamma[3 * k], gamma[3 * k + 1], gamma[3 * k + 2]);
    if (weights.isZero(0.0)) continue;
    switch (input.kind) {
      case KinematicInput::Kind::kPoint:
        PointPositionHessian(m, data, input.frame, input.vector_F, weights, input_hessian_);
        break;
      case KinematicInput::Kind::kFrameVector:
        FrameVectorHessian(m, data, input.frame, input.vector_F, weights, input_hessian_);
        break;
      case KinematicInput::Kind::kCenterOfMass:
        CenterOfMassHessian(m, data, weights, input_hessian_);
        break;
    }
    H += input_hessian_;
  }
  const Eigen::Map<const Eigen::MatrixXd> Gamma_map(Gamma, size, size);
  gamma_jacobian_.noalias() = Gamma_map * input_jacobian_;
  H.noalias() += input_jacobian_.transpose() * gamma_jacobian_;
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

std::vector<HessianBlockPattern> PostureConstraint::hessian_structure() const {
  if (!has_tangent_hessian()) return {};
  HessianBlockPattern block;
  block.pattern = hessian_map_.Pattern();
  return {block};
}

const Eigen::MatrixXd& PostureConstraint::TangentHessian(
    const Eigen::Ref<const Eigen::VectorXd>& lambda) const {
  H_tangent_.setZero();
  if (has_tangent_hessian()) EvaluateTangentHessian(*kinematics_, lambda, H_tangent_);
  return H_tangent_;
}

void PostureConstraint::EvaluateHessian(const BlockValues& x,
                                        const Eigen::Ref<const Eigen::VectorXd>& lambda,
                                        const BlockOutputs& hessian) const {
  if (!has_tangent_hessian()) return;
  H_tangent_.setZero();
  EvaluateTangentHessian(*kinematics_, lambda, H_tangent_);
  // The chart curvature term needs the tangent gradient of lambda . g.
  J_tangent_.setZero();
  EvaluateTangent(*kinematics_, g_scratch_, &J_tangent_);
  gradient_tangent_.noalias() = J_tangent_.transpose() * lambda;
  hessian_map_.Convert(H_tangent_, gradient_tangent_, kinematics_->q(), kinematics_->tangent_map(),
                       hessian[0]);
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
