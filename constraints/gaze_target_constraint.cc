#include "constraints/gaze_target_constraint.h"

#include <cmath>
#include <limits>

#include "constraints/factory_support.h"
#include "constraints/gaze_rows.h"
#include "constraints/rotation_error.h"
#include "constraints/spec_reader.h"
#include "core/kinematics/kinematics.h"

namespace wbp {

GazeTargetConstraint::GazeTargetConstraint(std::string name, std::shared_ptr<const Model> model_ptr,
                                           int frame, const Eigen::Vector3d& axis_F,
                                           const Eigen::Vector3d& p_FO,
                                           const Eigen::Vector3d& target_W, double half_angle)
    : PostureConstraint(name, model_ptr, half_angle == 0.0 ? 2 : 1,
                        CheckedFrameDependencies(model_ptr, name, {frame})),
      frame_(frame),
      axis_F_(axis_F),
      p_FO_(p_FO),
      target_W_(target_W),
      exact_(half_angle == 0.0),
      half_angle_(half_angle) {
  if (axis_F_.norm() < 1e-12) throw std::invalid_argument(this->name() + ": zero axis");
  if (!(half_angle >= 0.0 && half_angle <= M_PI)) {
    throw std::invalid_argument(this->name() + ": half angle must be in [0, pi] rad");
  }
  axis_F_.normalize();
  std::vector<KinematicInput> inputs = {KinematicInput::FrameVector(frame_, axis_F_),
                                        KinematicInput::Point(frame_, p_FO_)};
  if (exact_) {
    Eigen::Vector3d b1, b2;
    OrthonormalComplement(axis_F_, &b1, &b2);
    inputs.push_back(KinematicInput::FrameVector(frame_, b1));
    inputs.push_back(KinematicInput::FrameVector(frame_, b2));
    SetRowBounds(Eigen::VectorXd::Zero(2), Eigen::VectorXd::Zero(2));
    SetRowNames({this->name() + ".off_axis[1]", this->name() + ".off_axis[2]"});
  } else {
    SetRowBounds(Eigen::VectorXd::Constant(1, -std::numeric_limits<double>::infinity()),
                 Eigen::VectorXd::Constant(1, half_angle));
    SetRowNames({this->name() + ".cone"});
  }
  SetInputs(std::move(inputs));
}

namespace {

// y = [a_W, p_WO (, b1_W, b2_W)].
template <bool kExact, typename T>
void GazeTargetRows(const Vec3<T>* y, const Eigen::Vector3d& target_W, double half_angle, T* out) {
  const Vec3<T> d = Constant3<T>(target_W) - y[1];
  if constexpr (kExact) {
    GazeOffAxisAngles(y[0], y[2], y[3], d, out);
  } else {
    out[0] = ConeRow(GazeAngleSquared(y[0], d), half_angle);
  }
}

}  // namespace

void GazeTargetConstraint::EvaluateTangentIn(const PostureKinematics& kinematics,
                                             TermData* workspace, Eigen::Ref<Eigen::VectorXd> g,
                                             Eigen::MatrixXd* J_tangent) const {
  auto exact = [&](const auto* y, auto* out) {
    GazeTargetRows<true>(y, target_W_, half_angle_, out);
  };
  auto cone = [&](const auto* y, auto* out) {
    GazeTargetRows<false>(y, target_W_, half_angle_, out);
  };
  if (exact_) {
    EvaluateInputRows<4>(kinematics, Inputs(workspace), exact, g, J_tangent);
  } else {
    EvaluateInputRows<2>(kinematics, Inputs(workspace), cone, g, J_tangent);
  }
}

void GazeTargetConstraint::EvaluateTangentHessianIn(const PostureKinematics& kinematics,
                                                    TermData* workspace,
                                                    const Eigen::Ref<const Eigen::VectorXd>& lambda,
                                                    Eigen::MatrixXd& H_tangent) const {
  auto exact = [&](const auto* y, auto* out) {
    GazeTargetRows<true>(y, target_W_, half_angle_, out);
  };
  auto cone = [&](const auto* y, auto* out) {
    GazeTargetRows<false>(y, target_W_, half_angle_, out);
  };
  if (exact_) {
    AddInputRowsHessian<4>(kinematics, Inputs(workspace), exact, lambda, H_tangent);
  } else {
    AddInputRowsHessian<2>(kinematics, Inputs(workspace), cone, lambda, H_tangent);
  }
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
