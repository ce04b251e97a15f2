#include "constraints/posture_constraint.h"

#include <stdexcept>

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
                    this->name()) {
  lower_ = upper_ = Eigen::VectorXd::Zero(num_rows_);
}

std::vector<SharedInput> PostureConstraint::shared_inputs() const {
  return {SharedInput::Of<PostureKinematics>({0})};
}

std::unique_ptr<TermData> PostureConstraint::CreateData() const {
  auto data = std::make_unique<Data>();
  data->J_tangent = Eigen::MatrixXd::Zero(num_rows_, model_->nv);
  data->workspace = CreateWorkspace();
  return data;
}

void PostureConstraint::EvaluateTangent(const PostureKinematics&, Eigen::Ref<Eigen::VectorXd>,
                                        Eigen::MatrixXd*) const {
  throw std::logic_error(name() + ": a PostureConstraint must override EvaluateTangent or " +
                         "EvaluateTangentIn");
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

void PostureConstraint::Evaluate(const TermContext& x, Eigen::Ref<Eigen::VectorXd> g,
                                 const BlockOutputs* jacobian) const {
  const PostureKinematics& kinematics = x.shared<PostureKinematics>(0);
  Data& data = x.data<Data>();
  if (!jacobian) {
    EvaluateTangentIn(kinematics, data.workspace.get(), g, nullptr);
    return;
  }
  Eigen::MatrixXd& J_tangent = data.J_tangent;
  J_tangent.setZero();
  EvaluateTangentIn(kinematics, data.workspace.get(), g, &J_tangent);
  jacobian_map_.Convert(J_tangent, kinematics.tangent_map(), (*jacobian)[0]);
}

}  // namespace wbp
