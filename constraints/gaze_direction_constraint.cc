#include "constraints/gaze_direction_constraint.h"

#include <cmath>
#include <limits>

#include "constraints/factory_support.h"
#include "constraints/spec_reader.h"
#include "core/kinematics/kinematics.h"

namespace wbp {

GazeDirectionConstraint::GazeDirectionConstraint(std::string name,
                                                 std::shared_ptr<const Model> model_ptr, int frame,
                                                 const Eigen::Vector3d& axis_F,
                                                 const Eigen::Vector3d& target_direction_W,
                                                 double half_angle)
    : PostureConstraint(name, model_ptr, 1, CheckedFrameDependencies(model_ptr, name, {frame})),
      frame_(frame),
      axis_F_(axis_F),
      direction_W_(target_direction_W) {
  if (axis_F_.norm() < 1e-12 || direction_W_.norm() < 1e-12) {
    throw std::invalid_argument(this->name() + ": axis and target direction must be non-zero");
  }
  if (!(half_angle >= 0.0 && half_angle <= M_PI)) {
    throw std::invalid_argument(this->name() + ": half angle must be in [0, pi] rad");
  }
  axis_F_.normalize();
  direction_W_.normalize();
  SetRowBounds(Eigen::VectorXd::Constant(1, std::cos(half_angle)),
               Eigen::VectorXd::Constant(1, 1.0));
  SetRowNames({this->name() + ".cos_angle"});
  J_F_ = Matrix6Xd::Zero(6, model().nv);
}

void GazeDirectionConstraint::EvaluateTangent(const PostureKinematics& kinematics,
                                              Eigen::Ref<Eigen::VectorXd> g,
                                              Eigen::MatrixXd* J_tangent) const {
  const KinematicsData& data = kinematics.data();
  const Eigen::Vector3d a_W = FramePose(kinematics.model(), data, frame_).linear() * axis_F_;
  g[0] = a_W.dot(direction_W_);
  if (!J_tangent) return;
  FrameJacobian(kinematics.model(), data, frame_, JacobianFrame::kWorld, J_F_);
  J_tangent->row(0).noalias() = a_W.cross(direction_W_).transpose() * J_F_.topRows<3>();
}

ConstraintType GazeDirectionConstraintType() {
  ConstraintType type;
  type.name = "gaze_direction";
  type.summary = "a frame axis within a cone of half_angle_deg around a world direction";
  type.example_yaml = R"(type: gaze_direction
name: look_down
frame: head_camera
axis: [0, 0, 1]
target_direction: [1, 0, -1]
half_angle_deg: 20
)";
  type.factory = [](const YAML::Node& node, const SpecContext& context, const KnotSet& knots,
                    Problem& problem) {
    SpecReader reader(node, context);
    const int frame = reader.RequiredFrame("frame");
    const Eigen::Vector3d axis = reader.OptionalDirection("axis", Eigen::Vector3d::UnitZ());
    const Eigen::Vector3d direction = reader.RequiredDirection("target_direction");
    const double half_angle = reader.RequiredAngleDeg("half_angle_deg", 0.0, 180.0);
    reader.CheckNoUnknownFields();
    AddForEachPosture(reader.entry_name(), knots, problem, [&](const std::string& name) {
      return std::make_shared<GazeDirectionConstraint>(name, context.model, frame, axis, direction,
                                                       half_angle);
    });
  };
  return type;
}

}  // namespace wbp
