#include "constraints/orientation_constraint.h"

#include <cmath>
#include <limits>

#include "constraints/factory_support.h"
#include "constraints/rotation_error.h"
#include "constraints/spec_reader.h"
#include "core/kinematics/kinematics.h"
#include "core/model/rpy.h"

namespace wbp {
namespace {

// Rows of the rotation error: the angle (1 row) or the log map (3 rows). y holds the columns
// of R_WF, then (relative) the columns of R_WT; `R_WT` gives them when the target is fixed.
template <bool kRelative, typename T>
void OrientationRows(const Vec3<T>* y, const Eigen::Matrix3d& R_WT, double tolerance, T* out) {
  Vec3<T> t[3];
  for (int k = 0; k < 3; ++k) {
    if constexpr (kRelative) {
      t[k] = y[3 + k];
    } else {
      t[k] = Constant3<T>(R_WT.col(k));
    }
  }
  const RotationError<T> error = RelativeRotation(t, y);
  if (tolerance > 0.0) {
    out[0] = ConeRow(RotationAngleSquared(error), tolerance);
    return;
  }
  const Vec3<T> log = RotationLog(error);
  out[0] = log.x;
  out[1] = log.y;
  out[2] = log.z;
}

}  // namespace

OrientationConstraint::OrientationConstraint(std::string name,
                                             std::shared_ptr<const Model> model_ptr, int frame,
                                             const Eigen::Matrix3d& R_target, int relative_to,
                                             double tolerance)
    : PostureConstraint(name, model_ptr, tolerance == 0.0 ? 3 : 1,
                        CheckedFrameDependencies(model_ptr, name, {frame}, {relative_to})),
      frame_(frame),
      R_target_(R_target),
      relative_to_(relative_to),
      exact_(tolerance == 0.0),
      tolerance_(tolerance) {
  if (!(tolerance >= 0.0 && tolerance <= M_PI)) {
    throw std::invalid_argument(this->name() + ": tolerance must be in [0, pi] rad");
  }
  std::vector<KinematicInput> inputs;
  for (int k = 0; k < 3; ++k)
    inputs.push_back(KinematicInput::FrameVector(frame_, Eigen::Vector3d::Unit(k)));
  if (relative_to_ >= 0) {
    for (int k = 0; k < 3; ++k)
      inputs.push_back(KinematicInput::FrameVector(relative_to_, R_target_.col(k)));
  }
  SetInputs(std::move(inputs));
  if (exact_) {
    SetRowBounds(Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(3));
    SetRowNames({this->name() + ".log_R_TF[x]", this->name() + ".log_R_TF[y]",
                 this->name() + ".log_R_TF[z]"});
  } else {
    SetRowBounds(Eigen::VectorXd::Constant(1, -std::numeric_limits<double>::infinity()),
                 Eigen::VectorXd::Constant(1, tolerance));
    SetRowNames({this->name() + ".cone"});
  }
}

void OrientationConstraint::EvaluateTangentIn(const PostureKinematics& kinematics,
                                              TermData* workspace, Eigen::Ref<Eigen::VectorXd> g,
                                              Eigen::MatrixXd* J_tangent) const {
  auto relative = [&](const auto* y, auto* out) {
    OrientationRows<true>(y, R_target_, tolerance_, out);
  };
  auto world = [&](const auto* y, auto* out) {
    OrientationRows<false>(y, R_target_, tolerance_, out);
  };
  if (relative_to_ >= 0) {
    EvaluateInputRows<6>(kinematics, Inputs(workspace), relative, g, J_tangent);
  } else {
    EvaluateInputRows<3>(kinematics, Inputs(workspace), world, g, J_tangent);
  }
}

void OrientationConstraint::EvaluateTangentHessianIn(
    const PostureKinematics& kinematics, TermData* workspace,
    const Eigen::Ref<const Eigen::VectorXd>& lambda, Eigen::MatrixXd& H_tangent) const {
  auto relative = [&](const auto* y, auto* out) {
    OrientationRows<true>(y, R_target_, tolerance_, out);
  };
  auto world = [&](const auto* y, auto* out) {
    OrientationRows<false>(y, R_target_, tolerance_, out);
  };
  if (relative_to_ >= 0) {
    AddInputRowsHessian<6>(kinematics, Inputs(workspace), relative, lambda, H_tangent);
  } else {
    AddInputRowsHessian<3>(kinematics, Inputs(workspace), world, lambda, H_tangent);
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
