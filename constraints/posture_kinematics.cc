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

void PostureKinematics::Update(const BlockValues& x) { UpdateFromConfiguration(x[0]); }

void PostureKinematics::UpdateFromConfiguration(const Eigen::Ref<const Eigen::VectorXd>& q) {
  q_ = q;
  ForwardKinematics(*model_, data_, q_);
  CenterOfMass(*model_, data_);
  ConfigurationTangentMap(*model_, q_, G_);
}

}  // namespace wbp
