#include "constraints/gaze_target_constraint.h"

#include <cmath>
#include <limits>

#include "constraints/factory_support.h"
#include "constraints/spec_reader.h"
#include "core/kinematics/kinematics.h"

namespace wbp {

GazeTargetConstraint::GazeTargetConstraint(std::string name, std::shared_ptr<const Model> model_ptr,
                                           int frame, const Eigen::Vector3d& axis_F,
                                           const Eigen::Vector3d& p_FO,
                                           const Eigen::Vector3d& target_W, double half_angle)
    : PostureConstraint(name, model_ptr, 1, CheckedFrameDependencies(model_ptr, name, {frame})),
      frame_(frame),
      axis_F_(axis_F),
      p_FO_(p_FO),
      target_W_(target_W),
      cos_half_angle_(std::cos(half_angle)) {
  if (axis_F_.norm() < 1e-12) throw std::invalid_argument(this->name() + ": zero axis");
  if (!(half_angle >= 0.0 && half_angle <= M_PI)) {
    throw std::invalid_argument(this->name() + ": half angle must be in [0, pi] rad");
  }
  axis_F_.normalize();
  SetRowBounds(Eigen::VectorXd::Zero(1),
               Eigen::VectorXd::Constant(1, std::numeric_limits<double>::infinity()));
  SetRowNames({this->name() + ".cone_margin"});
  J_F_ = Matrix6Xd::Zero(6, model().nv);
  J_O_ = Eigen::Matrix3Xd::Zero(3, model().nv);
}

void GazeTargetConstraint::EvaluateTangent(const PostureKinematics& kinematics,
                                           Eigen::Ref<Eigen::VectorXd> g,
                                           Eigen::MatrixXd* J_tangent) const {
  const KinematicsData& data = kinematics.data();
  const Eigen::Isometry3d X_WF = FramePose(kinematics.model(), data, frame_);
  const Eigen::Vector3d a_W = X_WF.linear() * axis_F_;
  const Eigen::Vector3d d = target_W_ - X_WF * p_FO_;
  const double s = std::sqrt(d.squaredNorm() + kGazeTargetEpsilon * kGazeTargetEpsilon);
  g[0] = a_W.dot(d) - cos_half_angle_ * s;
  if (!J_tangent) return;
  FrameJacobian(kinematics.model(), data, frame_, JacobianFrame::kWorld, J_F_);
  PointJacobian(kinematics.model(), data, frame_, p_FO_, J_O_);
  const Eigen::Vector3d along = a_W - (cos_half_angle_ / s) * d;
  J_tangent->row(0).noalias() = a_W.cross(d).transpose() * J_F_.topRows<3>();
  J_tangent->row(0).noalias() -= along.transpose() * J_O_;
}

ConstraintType GazeTargetConstraintType() {
  ConstraintType type;
  type.name = "gaze_target";
  type.summary = "a frame axis from a point on the frame points at a world point (cone)";
  type.example_yaml = R"(type: gaze_target
name: look_at_box
frame: head_camera
axis: [0, 0, 1]
origin: [0, 0, 0]
target: [1.0, 0.2, 0.5]
half_angle_deg: 10
)";
  type.factory = [](const YAML::Node& node, const SpecContext& context, const KnotSet& knots,
                    Problem& problem) {
    SpecReader reader(node, context);
    const int frame = reader.RequiredFrame("frame");
    const Eigen::Vector3d axis = reader.OptionalDirection("axis", Eigen::Vector3d::UnitZ());
    const Eigen::Vector3d origin = reader.OptionalVector3("origin", Eigen::Vector3d::Zero());
    const Eigen::Vector3d target = reader.RequiredVector3("target");
    const double half_angle = reader.RequiredAngleDeg("half_angle_deg", 0.0, 180.0);
    reader.CheckNoUnknownFields();
    AddForEachPosture(reader.entry_name(), knots, problem, [&](const std::string& name) {
      return std::make_shared<GazeTargetConstraint>(name, context.model, frame, axis, origin,
                                                    target, half_angle);
    });
  };
  return type;
}

}  // namespace wbp
