#include "constraints/posture_constraint.h"

#include <stdexcept>

#include "core/kinematics/kinematics.h"
#include "core/kinematics/second_order.h"

namespace wbp {
namespace {

const Model& CheckedModel(const std::shared_ptr<const Model>& model, const std::string& name) {
  if (!model) throw std::invalid_argument(name + ": null model");
  return *model;
}

}  // namespace

PostureConstraint::PostureConstraint(std::string name, std::shared_ptr<const Model> model,
                                     int num_rows, std::vector<int> tangent_dependencies)
    : ConstraintBlock(std::move(name)),
      model_(std::move(model)),
      num_rows_(num_rows),
      jacobian_map_(CheckedModel(model_, this->name()), num_rows, std::move(tangent_dependencies),
                    this->name()),
      hessian_map_(*model_, jacobian_map_.raw_columns()) {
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
}

void PostureConstraint::SizeInputScratch(InputScratch& scratch) const {
  const int nv = model_->nv;
  const int size = 3 * static_cast<int>(inputs_.size());
  scratch.values = Eigen::VectorXd::Zero(size);
  scratch.jacobian = Eigen::MatrixXd::Zero(size, nv);
  scratch.row_jacobian = Eigen::MatrixXd::Zero(num_rows_, size);
  scratch.input_hessian = Eigen::MatrixXd::Zero(nv, nv);
  scratch.gamma_jacobian = Eigen::MatrixXd::Zero(size, nv);
  scratch.gradient = Eigen::VectorXd::Zero(size);
  scratch.curvature = Eigen::MatrixXd::Zero(size, size);
  scratch.J_frame = Matrix6Xd::Zero(6, nv);
  scratch.J_point = Eigen::Matrix3Xd::Zero(3, nv);
}

std::unique_ptr<TermData> PostureConstraint::CreateWorkspace() const {
  if (inputs_.empty()) return nullptr;
  auto scratch = std::make_unique<InputScratch>();
  SizeInputScratch(*scratch);
  return scratch;
}

void PostureConstraint::ComputeInputs(const PostureKinematics& kinematics, InputScratch& scratch,
                                      bool jacobian) const {
  const Model& m = kinematics.model();
  const KinematicsData& data = kinematics.data();
  for (size_t k = 0; k < inputs_.size(); ++k) {
    const KinematicInput& input = inputs_[k];
    const int row = 3 * static_cast<int>(k);
    switch (input.kind) {
      case KinematicInput::Kind::kPoint:
        scratch.values.segment<3>(row) = FramePose(m, data, input.frame) * input.vector_F;
        if (jacobian) {
          PointJacobian(m, data, input.frame, input.vector_F, scratch.J_point);
          scratch.jacobian.middleRows<3>(row) = scratch.J_point;
        }
        break;
      case KinematicInput::Kind::kFrameVector: {
        const Eigen::Vector3d u_W = FramePose(m, data, input.frame).linear() * input.vector_F;
        scratch.values.segment<3>(row) = u_W;
        if (jacobian) {
          // du_W = w x u_W = -[u_W]x w.
          FrameJacobian(m, data, input.frame, JacobianFrame::kWorld, scratch.J_frame);
          for (int c = 0; c < m.nv; ++c) {
            scratch.jacobian.block<3, 1>(row, c) = scratch.J_frame.block<3, 1>(0, c).cross(u_W);
          }
        }
        break;
      }
      case KinematicInput::Kind::kCenterOfMass:
        scratch.values.segment<3>(row) = data.p_WCm;
        if (jacobian) scratch.jacobian.middleRows<3>(row) = data.J_com;
        break;
    }
  }
}

void PostureConstraint::AddInputHessians(const PostureKinematics& kinematics, InputScratch& scratch,
                                         const double* gamma, const double* Gamma, int size,
                                         Eigen::MatrixXd& H) const {
  const Model& m = kinematics.model();
  const KinematicsData& data = kinematics.data();
  for (size_t k = 0; k < inputs_.size(); ++k) {
    const KinematicInput& input = inputs_[k];
    const Eigen::Vector3d weights(gamma[3 * k], gamma[3 * k + 1], gamma[3 * k + 2]);
    if (weights.isZero(0.0)) continue;
    switch (input.kind) {
      case KinematicInput::Kind::kPoint:
        PointPositionHessian(m, data, input.frame, input.vector_F, weights, scratch.input_hessian);
        break;
      case KinematicInput::Kind::kFrameVector:
        FrameVectorHessian(m, data, input.frame, input.vector_F, weights, scratch.input_hessian);
        break;
      case KinematicInput::Kind::kCenterOfMass:
        CenterOfMassHessian(m, data, weights, scratch.input_hessian);
        break;
    }
    H += scratch.input_hessian;
  }
  const Eigen::Map<const Eigen::MatrixXd> Gamma_map(Gamma, size, size);
  scratch.gamma_jacobian.noalias() = Gamma_map * scratch.jacobian;
  H.noalias() += scratch.jacobian.transpose() * scratch.gamma_jacobian;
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

const Model& PostureConstraint::ModelOf(const std::shared_ptr<const Model>& model,
                                        const std::string& owner) {
  return CheckedModel(model, owner);
}

std::vector<SharedInput> PostureConstraint::shared_inputs() const {
  return {SharedInput::Of<PostureKinematics>({0})};
}

std::unique_ptr<TermData> PostureConstraint::CreateData() const {
  auto data = std::make_unique<Data>();
  const int nv = model_->nv;
  data->J_tangent = Eigen::MatrixXd::Zero(num_rows_, nv);
  data->H_tangent = Eigen::MatrixXd::Zero(nv, nv);
  data->g_scratch = Eigen::VectorXd::Zero(num_rows_);
  data->gradient_tangent = Eigen::VectorXd::Zero(nv);
  data->workspace = CreateWorkspace();
  return data;
}

void PostureConstraint::EvaluateTangent(const PostureKinematics&, Eigen::Ref<Eigen::VectorXd>,
                                        Eigen::MatrixXd*) const {
  throw std::logic_error(name() + ": a PostureConstraint must override EvaluateTangent or " +
                         "EvaluateTangentIn");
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

Eigen::MatrixXd PostureConstraint::TangentHessian(
    const PostureKinematics& kinematics, const Eigen::Ref<const Eigen::VectorXd>& lambda) const {
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(model_->nv, model_->nv);
  if (has_tangent_hessian()) {
    const std::unique_ptr<TermData> workspace = CreateWorkspace();
    EvaluateTangentHessianIn(kinematics, workspace.get(), lambda, H);
  }
  return H;
}

void PostureConstraint::EvaluateHessian(const TermContext& x,
                                        const Eigen::Ref<const Eigen::VectorXd>& lambda,
                                        const BlockOutputs& hessian) const {
  if (!has_tangent_hessian()) return;
  const PostureKinematics& kinematics = x.shared<PostureKinematics>(0);
  Data& data = x.data<Data>();
  data.H_tangent.setZero();
  EvaluateTangentHessianIn(kinematics, data.workspace.get(), lambda, data.H_tangent);
  // The chart curvature term needs the tangent gradient of lambda . g.
  data.J_tangent.setZero();
  EvaluateTangentIn(kinematics, data.workspace.get(), data.g_scratch, &data.J_tangent);
  data.gradient_tangent.noalias() = data.J_tangent.transpose() * lambda;
  hessian_map_.Convert(data.H_tangent, data.gradient_tangent, kinematics.q(),
                       kinematics.tangent_map(), hessian[0]);
}

std::vector<SparsityPattern> PostureConstraint::jacobian_structure() const {
  return {jacobian_map_.Pattern()};
}

void PostureConstraint::Evaluate(const TermContext& x, Eigen::Ref<Eigen::VectorXd> g,
                                 const BlockOutputs* jacobian) const {
  const PostureKinematics& kinematics = x.shared<PostureKinematics>(0);
  Data& data = x.data<Data>();
  if (!jacobian) {
    EvaluateTangentIn(kinematics, data.workspace.get(), g, nullptr);
    return;
  }
  data.J_tangent.setZero();
  EvaluateTangentIn(kinematics, data.workspace.get(), g, &data.J_tangent);
  jacobian_map_.Convert(data.J_tangent, kinematics.tangent_map(), (*jacobian)[0]);
}

}  // namespace wbp
