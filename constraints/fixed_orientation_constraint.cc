#include "constraints/fixed_orientation_constraint.h"

#include "constraints/factory_support.h"
#include "constraints/spec_reader.h"
#include "core/kinematics/kinematics.h"

namespace wbp {

FixedOrientationConstraint::FixedOrientationConstraint(std::string name,
                                                       std::shared_ptr<const Model> model_ptr,
                                                       int frame)
    : TwoPostureConstraint(name, model_ptr, 3, CheckedFrameDependencies(model_ptr, name, {frame}),
                           CheckedFrameDependencies(model_ptr, name, {frame})),
      frame_(frame) {
  SetRowNames({this->name() + ".dR[x]", this->name() + ".dR[y]", this->name() + ".dR[z]"});
  J_F_ = Matrix6Xd::Zero(6, model().nv);
}

void FixedOrientationConstraint::EvaluateTangent(const PostureKinematics& a,
                                                 const PostureKinematics& b,
                                                 Eigen::Ref<Eigen::VectorXd> g,
                                                 Eigen::MatrixXd* J_a, Eigen::MatrixXd* J_b) const {
  const Eigen::Matrix3d R_a = FramePose(a.model(), a.data(), frame_).linear();
  const Eigen::Matrix3d M = R_a.transpose() * FramePose(b.model(), b.data(), frame_).linear();
  g[0] = 0.5 * (M(2, 1) - M(1, 2));
  g[1] = 0.5 * (M(0, 2) - M(2, 0));
  g[2] = 0.5 * (M(1, 0) - M(0, 1));
  if (!J_a) return;
  const Eigen::Matrix3d D = 0.5 * (M.trace() * Eigen::Matrix3d::Identity() - M) * R_a.transpose();
  FrameJacobian(a.model(), a.data(), frame_, JacobianFrame::kWorld, J_F_);
  J_a->noalias() = -D * J_F_.topRows<3>();
  FrameJacobian(b.model(), b.data(), frame_, JacobianFrame::kWorld, J_F_);
  J_b->noalias() = D * J_F_.topRows<3>();
}

ConstraintType FixedOrientationConstraintType() {
  ConstraintType type;
  type.name = "fixed_orientation";
  type.summary = "a frame keeps its world orientation across the time span";
  type.example_yaml = R"(type: fixed_orientation
name: left_foot_stance_orientation
frame: l_foot_sole
)";
  type.factory = [](const YAML::Node& node, const SpecContext& context, const KnotSet& knots,
                    Problem& problem) {
    SpecReader reader(node, context);
    const int frame = reader.RequiredFrame("frame");
    reader.CheckNoUnknownFields();
    AddForEachLaterPosture(reader, knots, problem, [&](const std::string& name) {
      return std::make_shared<FixedOrientationConstraint>(name, context.model, frame);
    });
  };
  return type;
}

}  // namespace wbp
