#include "constraints/posture_kinematics.h"

#include "core/kinematics/configuration.h"
#include "core/kinematics/kinematics.h"

namespace wbp {

PostureKinematics::PostureKinematics(std::shared_ptr<const Model> model)
    : model_(std::move(model)),
      data_(*model_),
      q_(model_->NeutralConfiguration()),
      G_(Eigen::MatrixXd::Zero(model_->nv, model_->nq)) {
  UpdateFromConfiguration(q_);
}

void PostureKinematics::Update(const BlockValues& x, DerivativeLevel level) {
  const Eigen::Map<const Eigen::VectorXd> q = x[0];
  if (!(q == q_) || !has_values_) {
    q_ = q;
    ForwardKinematics(*model_, data_, q_);
    CenterOfMass(*model_, data_);
    has_values_ = true;
    has_tangent_map_ = false;
  }
  if (level != DerivativeLevel::kValues && !has_tangent_map_) {
    ConfigurationTangentMap(*model_, q_, G_);
    has_tangent_map_ = true;
  }
}

void PostureKinematics::UpdateFromConfiguration(const Eigen::Ref<const Eigen::VectorXd>& q) {
  q_ = q;
  ForwardKinematics(*model_, data_, q_);
  CenterOfMass(*model_, data_);
  ConfigurationTangentMap(*model_, q_, G_);
  has_values_ = has_tangent_map_ = true;
}

}  // namespace wbp
