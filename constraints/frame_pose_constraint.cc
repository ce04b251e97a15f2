#include "constraints/frame_pose_constraint.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "constraints/factory_support.h"
#include "constraints/orientation_constraint.h"
#include "constraints/rotation_error.h"
#include "constraints/spec_reader.h"

namespace wbp {
namespace {

// y = [p_WP, f_1, f_2, f_3 (, p_WR, r_1, r_2, r_3)] with f_k, r_a the axes of F and R.
template <bool kRelative, typename T>
void FramePoseRows(const Vec3<T>* y, const Eigen::Vector3d& p_target,
                   const Eigen::Matrix3d& R_target, double tolerance, T* out) {
  Vec3<T> t[3];
  if constexpr (kRelative) {
    const Vec3<T> p_RP_W = y[0] - y[4];
    for (int a = 0; a < 3; ++a) out[a] = Dot(y[5 + a], p_RP_W) - p_target[a];
    for (int k = 0; k < 3; ++k) {
      t[k] = Scaled(R_target(0, k), y[5]) + Scaled(R_target(1, k), y[6]) +
             Scaled(R_target(2, k), y[7]);
    }
  } else {
    for (int a = 0; a < 3; ++a) out[a] = y[0][a] - p_target[a];
    for (int k = 0; k < 3; ++k) t[k] = Constant3<T>(R_target.col(k));
  }
  const RotationError<T> error = RelativeRotation(t, y + 1);
  if (tolerance > 0.0) {
    out[3] = ConeRow(RotationAngleSquared(error), tolerance);
    return;
  }
  const Vec3<T> log = RotationLog(error);
  out[3] = log.x;
  out[4] = log.y;
  out[5] = log.z;
}

}  // namespace

FramePoseConstraint::FramePoseConstraint(std::string name, std::shared_ptr<const Model> model_ptr,
                                         int frame, const Eigen::Vector3d& p_FP, int relative_to,
                                         const Eigen::Vector3d& p_target,
                                         const Eigen::Matrix3d& R_target,
                                         const Eigen::Vector3d& position_tolerance,
                                         double orientation_tolerance)
    : PostureConstraint(name, model_ptr, orientation_tolerance == 0.0 ? 6 : 4,
                        CheckedFrameDependencies(model_ptr, name, {frame}, {relative_to})),
      relative_to_(relative_to),
      p_target_(p_target),
      R_target_(R_target),
      exact_orientation_(orientation_tolerance == 0.0),
      orientation_tolerance_(orientation_tolerance) {
  if (!(orientation_tolerance >= 0.0 && orientation_tolerance <= M_PI)) {
    throw std::invalid_argument(this->name() + ": orientation tolerance must be in [0, pi] rad");
  }
  if (!((position_tolerance.array() >= 0.0).all() && position_tolerance.allFinite())) {
    throw std::invalid_argument(this->name() + ": position tolerance must be finite and >= 0");
  }
  std::vector<KinematicInput> inputs = {KinematicInput::Point(frame, p_FP)};
  for (int k = 0; k < 3; ++k) {
    inputs.push_back(KinematicInput::FrameVector(frame, Eigen::Vector3d::Unit(k)));
  }
  if (relative_to_ >= 0) {
    inputs.push_back(KinematicInput::Point(relative_to_, Eigen::Vector3d::Zero()));
    for (int a = 0; a < 3; ++a) {
      inputs.push_back(KinematicInput::FrameVector(relative_to_, Eigen::Vector3d::Unit(a)));
    }
  }
  SetInputs(std::move(inputs));
  const int rows = num_rows();
  Eigen::VectorXd lower(rows), upper(rows);
  lower.head<3>() = -position_tolerance;
  upper.head<3>() = position_tolerance;
  std::vector<std::string> names = {this->name() + ".p[x]", this->name() + ".p[y]",
                                    this->name() + ".p[z]"};
  if (exact_orientation_) {
    lower.tail<3>().setZero();
    upper.tail<3>().setZero();
    for (const char* axis : {"x", "y", "z"}) {
      names.push_back(this->name() + ".log_R_TF[" + axis + "]");
    }
  } else {
    lower[3] = -std::numeric_limits<double>::infinity();
    upper[3] = orientation_tolerance;
    names.push_back(this->name() + ".cone");
  }
  SetRowBounds(lower, upper);
  SetRowNames(std::move(names));
}

void FramePoseConstraint::EvaluateTangentIn(const PostureKinematics& kinematics,
                                            TermData* workspace, Eigen::Ref<Eigen::VectorXd> g,
                                            Eigen::MatrixXd* J_tangent) const {
  auto relative = [&](const auto* y, auto* out) {
    FramePoseRows<true>(y, p_target_, R_target_, orientation_tolerance_, out);
  };
  auto world = [&](const auto* y, auto* out) {
    FramePoseRows<false>(y, p_target_, R_target_, orientation_tolerance_, out);
  };
  if (relative_to_ >= 0) {
    EvaluateInputRows<8>(kinematics, Inputs(workspace), relative, g, J_tangent);
  } else {
    EvaluateInputRows<4>(kinematics, Inputs(workspace), world, g, J_tangent);
  }
}

void FramePoseConstraint::EvaluateTangentHessianIn(const PostureKinematics& kinematics,
                                                   TermData* workspace,
                                                   const Eigen::Ref<const Eigen::VectorXd>& lambda,
                                                   Eigen::MatrixXd& H_tangent) const {
  auto relative = [&](const auto* y, auto* out) {
    FramePoseRows<true>(y, p_target_, R_target_, orientation_tolerance_, out);
  };
  auto world = [&](const auto* y, auto* out) {
    FramePoseRows<false>(y, p_target_, R_target_, orientation_tolerance_, out);
  };
  if (relative_to_ >= 0) {
    AddInputRowsHessian<8>(kinematics, Inputs(workspace), relative, lambda, H_tangent);
  } else {
    AddInputRowsHessian<4>(kinematics, Inputs(workspace), world, lambda, H_tangent);
  }
}

ConstraintType FramePoseConstraintType() {
  ConstraintType type;
  type.name = "frame_pose";
  type.summary =
      "a frame's position and orientation within tolerances or exactly (world or relative)";
  type.example_yaml = R"(type: frame_pose
name: left_foot_fixed
frame: l_foot_sole
position: [0.0, 0.1, 0.0]
rpy_deg: [0, 0, 5]
)";
  type.factory = [](const YAML::Node& node, const SpecContext& context, const KnotSet& knots,
                    Problem& problem) {
    SpecReader reader(node, context);
    const int frame = reader.RequiredFrame("frame");
    const Eigen::Vector3d point = reader.OptionalVector3("point", Eigen::Vector3d::Zero());
    const int relative_to = reader.OptionalFrameOrWorld("relative_to");
    const Eigen::Vector3d position = reader.RequiredVector3("position");
    const Eigen::Matrix3d R_target = ReadTargetRotation(reader);
    Eigen::Vector3d position_tolerance = Eigen::Vector3d::Zero();
    const YAML::Node tolerance_node = reader.Get("position_tolerance");
    if (tolerance_node.IsDefined() && !tolerance_node.IsNull()) {
      if (tolerance_node.IsScalar()) {
        position_tolerance.setConstant(reader.ReadDouble(tolerance_node, "position_tolerance"));
      } else {
        position_tolerance = reader.ReadVector3(tolerance_node, "position_tolerance");
      }
      if (!(position_tolerance.array() >= 0.0).all()) {
        throw reader.Error(tolerance_node, "position_tolerance",
                           "expected half-widths >= 0 (m): a number or [x, y, z]");
      }
    }
    const double orientation_tolerance =
        reader.OptionalAngleDeg("orientation_tolerance_deg", 0.0, 0.0, 180.0);
    reader.CheckNoUnknownFields();
    AddForEachPosture(reader.entry_name(), knots, problem, [&](const std::string& name) {
      return std::make_shared<FramePoseConstraint>(name, context.model, frame, point, relative_to,
                                                   position, R_target, position_tolerance,
                                                   orientation_tolerance);
    });
  };
  return type;
}

}  // namespace wbp
