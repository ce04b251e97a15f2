#include "constraints/orientation_constraint.h"

#include <cmath>
#include <limits>

#include "constraints/factory_support.h"
#include "constraints/rotation_math.h"
#include "constraints/spec_reader.h"
#include "core/kinematics/kinematics.h"
#include "core/model/rpy.h"

namespace wbp {
OrientationConstraint::OrientationConstraint(std::string name,
                                             std::shared_ptr<const Model> model_ptr, int frame,
                                             const Eigen::Matrix3d& R_target, int relative_to,
                                             double tolerance)
    : PostureConstraint(name, model_ptr, 1,
                        CheckedFrameDependencies(model_ptr, name, {frame}, {relative_to})),
      frame_(frame),
      R_target_(R_target),
      relative_to_(relative_to) {
  if (!(tolerance >= 0.0 && tolerance <= M_PI)) {
    throw std::invalid_argument(this->name() + ": tolerance must be in [0, pi] rad");
  }
  SetRowBounds(Eigen::VectorXd::Constant(1, 1.0 + 2.0 * std::cos(tolerance)),
               Eigen::VectorXd::Constant(1, 3.0));
  SetRowNames({this->name() + ".trace(R_TF)"});
  J_F_ = Matrix6Xd::Zero(6, model().nv);
  J_R_ = Matrix6Xd::Zero(6, model().nv);
}

void OrientationConstraint::EvaluateTangent(const PostureKinematics& kinematics,
                                            Eigen::Ref<Eigen::VectorXd> g,
                                            Eigen::MatrixXd* J_tangent) const {
  const Model& m = kinematics.model();
  const KinematicsData& data = kinematics.data();
  const Eigen::Matrix3d R_WF = FramePose(m, data, frame_).linear();
  const Eigen::Matrix3d R_WT =
      relative_to_ >= 0 ? Eigen::Matrix3d(FramePose(m, data, relative_to_).linear() * R_target_)
                        : R_target_;
  const Eigen::Matrix3d M = R_WF * R_WT.transpose();
  g[0] = M.trace();
  if (!J_tangent) return;
  const Eigen::Vector3d c = TraceCrossGradient(M);
  FrameJacobian(m, data, frame_, JacobianFrame::kWorld, J_F_);
  J_tangent->row(0).noalias() = c.transpose() * J_F_.topRows<3>();
  if (relative_to_ >= 0) {
    FrameJacobian(m, data, relative_to_, JacobianFrame::kWorld, J_R_);
    J_tangent->row(0).noalias() -= c.transpose() * J_R_.topRows<3>();
  }
}

Eigen::Matrix3d ReadTargetRotation(SpecReader& reader) {
  const YAML::Node rpy = reader.Get("rpy_deg");
  const YAML::Node quaternion = reader.Get("quaternion_wxyz");
  const bool has_rpy = rpy.IsDefined() && !rpy.IsNull();
  const bool has_quaternion = quaternion.IsDefined() && !quaternion.IsNull();
  if (has_rpy && has_quaternion) {
    throw reader.Error(quaternion, "quaternion_wxyz", "give either rpy_deg or quaternion_wxyz");
  }
  if (has_rpy) return RotationFromRpy(reader.ReadVector3(rpy, "rpy_deg") * (M_PI / 180.0));
  if (has_quaternion) {
    if (!quaternion.IsSequence() || quaternion.size() != 4) {
      throw reader.Error(quaternion, "quaternion_wxyz", "expected 4 numbers [w, x, y, z]");
    }
    Eigen::Vector4d wxyz;
    for (int i = 0; i < 4; ++i) {
      wxyz[i] = reader.ReadDouble(quaternion[i], "quaternion_wxyz[" + std::to_string(i) + "]");
    }
    if (wxyz.norm() < 1e-9) {
      throw reader.Error(quaternion, "quaternion_wxyz", "the quaternion must not be zero");
    }
    wxyz.normalize();
    return Eigen::Quaterniond(wxyz[0], wxyz[1], wxyz[2], wxyz[3]).toRotationMatrix();
  }
  return Eigen::Matrix3d::Identity();
}

ConstraintType OrientationConstraintType() {
  ConstraintType type;
  type.name = "orientation";
  type.summary = "a frame's orientation within tolerance_deg of a target (world or relative)";
  type.example_yaml = R"(type: orientation
name: left_foot_flat
frame: l_foot_sole
rpy_deg: [0, 0, 10]
tolerance_deg: 5
)";
  type.factory = [](const YAML::Node& node, const SpecContext& context, const KnotSet& knots,
                    Problem& problem) {
    SpecReader reader(node, context);
    const int frame = reader.RequiredFrame("frame");
    const Eigen::Matrix3d R_target = ReadTargetRotation(reader);
    const int relative_to = reader.OptionalFrameOrWorld("relative_to");
    const double tolerance = reader.RequiredAngleDeg("tolerance_deg", 0.0, 180.0);
    reader.CheckNoUnknownFields();
    AddForEachPosture(reader.entry_name(), knots, problem, [&](const std::string& name) {
      return std::make_shared<OrientationConstraint>(name, context.model, frame, R_target,
                                                     relative_to, tolerance);
    });
  };
  return type;
}

}  // namespace wbp
