#include "constraints/gaze_direction_constraint.h"

#include <cmath>
#include <limits>
#include <type_traits>

#include "constraints/factory_support.h"
#include "constraints/gaze_rows.h"
#include "constraints/rotation_error.h"
#include "constraints/spec_reader.h"
#include "core/kinematics/kinematics.h"

namespace wbp {

GazeDirectionConstraint::GazeDirectionConstraint(std::string name,
                                                 std::shared_ptr<const Model> model_ptr, int frame,
                                                 const Eigen::Vector3d& axis_F,
                                                 const Eigen::Vector3d& target_direction_W,
                                                 double half_angle)
    : PostureConstraint(name, model_ptr, half_angle == 0.0 ? 2 : 1,
                        CheckedFrameDependencies(model_ptr, name, {frame})),
      frame_(frame),
      axis_F_(axis_F),
      direction_W_(target_direction_W),
      exact_(half_angle == 0.0),
      half_angle_(half_angle) {
  if (axis_F_.norm() < 1e-12 || direction_W_.norm() < 1e-12) {
    throw std::invalid_argument(this->name() + ": axis and target direction must be non-zero");
  }
  if (!(half_angle >= 0.0 && half_angle <= M_PI)) {
    throw std::invalid_argument(this->name() + ": half angle must be in [0, pi] rad");
  }
  axis_F_.normalize();
  direction_W_.normalize();
  std::vector<KinematicInput> inputs = {KinematicInput::FrameVector(frame_, axis_F_)};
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

void GazeDirectionConstraint::EvaluateTangentIn(const PostureKinematics& kinematics,
                                                TermData* workspace, Eigen::Ref<Eigen::VectorXd> g,
                                                Eigen::MatrixXd* J_tangent) const {
  if (exact_) {
    EvaluateInputRows<3>(
        kinematics, Inputs(workspace),
        [&](const auto* y, auto* out) {
          using T = std::remove_reference_t<decltype(out[0])>;
          GazeOffAxisAngles(y[0], y[1], y[2], Constant3<T>(direction_W_), out);
        },
        g, J_tangent);
    return;
  }
  EvaluateInputRows<1>(
      kinematics, Inputs(workspace),
      [&](const auto* y, auto* out) {
        using T = std::remove_reference_t<decltype(out[0])>;
        out[0] = ConeRow(GazeAngleSquared(y[0], Constant3<T>(direction_W_)), half_angle_);
      },
      g, J_tangent);
}

void GazeDirectionConstraint::EvaluateTangentHessianIn(
    const PostureKinematics& kinematics, TermData* workspace,
    const Eigen::Ref<const Eigen::VectorXd>& lambda, Eigen::MatrixXd& H_tangent) const {
  if (exact_) {
    AddInputRowsHessian<3>(
        kinematics, Inputs(workspace),
        [&](const auto* y, auto* out) {
          using T = std::remove_reference_t<decltype(out[0])>;
          GazeOffAxisAngles(y[0], y[1], y[2], Constant3<T>(direction_W_), out);
        },
        lambda, H_tangent);
    return;
  }
  AddInputRowsHessian<1>(
      kinematics, Inputs(workspace),
      [&](const auto* y, auto* out) {
        using T = std::remove_reference_t<decltype(out[0])>;
        out[0] = ConeRow(GazeAngleSquared(y[0], Constant3<T>(direction_W_)), half_angle_);
      },
      lambda, H_tangent);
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
