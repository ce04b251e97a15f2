#include "constraints/fixed_position_constraint.h"

#include "constraints/factory_support.h"
#include "constraints/spec_reader.h"
#include "core/kinematics/kinematics.h"
#include "core/kinematics/second_order.h"

namespace wbp {

FixedPositionConstraint::FixedPositionConstraint(std::string name,
                                                 std::shared_ptr<const Model> model_ptr, int frame,
                                                 const Eigen::Vector3d& p_FP)
    : TwoPostureConstraint(name, model_ptr, 3, CheckedFrameDependencies(model_ptr, name, {frame}),
                           CheckedFrameDependencies(model_ptr, name, {frame})),
      frame_(frame),
      p_FP_(p_FP) {
  SetRowNames({this->name() + ".dp_W[x]", this->name() + ".dp_W[y]", this->name() + ".dp_W[z]"});
}

void FixedPositionConstraint::EvaluateTangent(const PostureKinematics& a,
                                              const PostureKinematics& b, Scratch& scratch,
                                              Eigen::Ref<Eigen::VectorXd> g, Eigen::MatrixXd* J_a,
                                              Eigen::MatrixXd* J_b) const {
  g = FramePose(b.model(), b.data(), frame_) * p_FP_ -
      FramePose(a.model(), a.data(), frame_) * p_FP_;
  if (!J_a) return;
  PointJacobian(a.model(), a.data(), frame_, p_FP_, scratch.point_jacobian);
  *J_a = -scratch.point_jacobian;
  PointJacobian(b.model(), b.data(), frame_, p_FP_, scratch.point_jacobian);
  *J_b = scratch.point_jacobian;
}

void FixedPositionConstraint::EvaluateTangentHessian(
    const PostureKinematics& a, const PostureKinematics& b, Scratch& scratch,
    const Eigen::Ref<const Eigen::VectorXd>& lambda, Eigen::MatrixXd& H_aa, Eigen::MatrixXd& H_bb,
    Eigen::MatrixXd& /*H_ba*/) const {
  // lambda . (p_b - p_a): no term couples the two postures.
  const Eigen::Vector3d l = lambda.head<3>();
  PointPositionHessian(a.model(), a.data(), frame_, p_FP_, l, scratch.hessian);
  H_aa -= scratch.hessian;
  PointPositionHessian(b.model(), b.data(), frame_, p_FP_, l, scratch.hessian);
  H_bb += scratch.hessian;
}

ConstraintType FixedPositionConstraintType() {
  ConstraintType type;
  type.name = "fixed_position";
  type.summary = "a point on a frame keeps its world position across the time span";
  type.example_yaml = R"(type: fixed_position
name: left_foot_stance
frame: l_foot_sole
point: [0, 0, 0]
)";
  type.factory = [](const YAML::Node& node, const SpecContext& context, const KnotSet& knots,
                    Problem& problem) {
    SpecReader reader(node, context);
    const int frame = reader.RequiredFrame("frame");
    const Eigen::Vector3d point = reader.OptionalVector3("point", Eigen::Vector3d::Zero());
    reader.CheckNoUnknownFields();
    AddForEachLaterPosture(reader, knots, problem, [&](const std::string& name) {
      return std::make_shared<FixedPositionConstraint>(name, context.model, frame, point);
    });
  };
  return type;
}

}  // namespace wbp
