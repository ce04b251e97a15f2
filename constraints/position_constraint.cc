#include "constraints/position_constraint.h"

#include "constraints/factory_support.h"
#include "constraints/spec_reader.h"
#include "core/kinematics/kinematics.h"
#include "core/kinematics/spatial_algebra.h"

namespace wbp {
PositionConstraint::PositionConstraint(std::string name, std::shared_ptr<const Model> model_ptr,
                                       int frame, std::vector<Eigen::Vector3d> p_FP,
                                       int relative_to, const Eigen::Vector3d& lower,
                                       const Eigen::Vector3d& upper)
    : PostureConstraint(name, model_ptr, 3 * static_cast<int>(p_FP.size()),
                        CheckedFrameDependencies(model_ptr, name, {frame}, {relative_to})),
      frame_(frame),
      p_FP_(std::move(p_FP)),
      relative_to_(relative_to) {
  if (p_FP_.empty()) throw std::invalid_argument(this->name() + ": no points");
  const Model& m = model();
  const int n = static_cast<int>(p_FP_.size());
  const std::string in = relative_to_ >= 0 ? m.frames[relative_to_].name : "W";
  Eigen::VectorXd lo(3 * n), up(3 * n);
  std::vector<std::string> names;
  for (int i = 0; i < n; ++i) {
    lo.segment<3>(3 * i) = lower;
    up.segment<3>(3 * i) = upper;
    for (int a = 0; a < 3; ++a) {
      names.push_back(this->name() + (n > 1 ? ".p" + std::to_string(i) : "") + ".p_" + in + "[" +
                      AxisName(a) + "]");
    }
  }
  SetRowBounds(lo, up);
  SetRowNames(std::move(names));
  std::vector<KinematicInput> inputs;
  for (const Eigen::Vector3d& p : p_FP_) inputs.push_back(KinematicInput::Point(frame_, p));
  if (relative_to_ >= 0) {
    inputs.push_back(KinematicInput::Point(relative_to_, Eigen::Vector3d::Zero()));
    for (int a = 0; a < 3; ++a) {
      inputs.push_back(KinematicInput::FrameVector(relative_to_, Eigen::Vector3d::Unit(a)));
    }
  }
  SetInputs(std::move(inputs));
}

std::unique_ptr<TermData> PositionConstraint::CreateWorkspace() const {
  auto workspace = std::make_unique<Workspace>();
  SizeInputScratch(*workspace);
  workspace->J_work = Eigen::Matrix3Xd::Zero(3, model().nv);
  return workspace;
}

void PositionConstraint::EvaluateTangentHessianIn(const PostureKinematics& kinematics,
                                                  TermData* workspace,
                                                  const Eigen::Ref<const Eigen::VectorXd>& lambda,
                                                  Eigen::MatrixXd& H_tangent) const {
  // lambda . g = sum_i sum_a lambda_ia r_a . (p_i - o) (world: r_a = e_a, o = 0).
  InputScratch& scratch = Inputs(workspace);
  ComputeInputs(kinematics, scratch, true);
  const Eigen::VectorXd& y = scratch.values;
  Eigen::VectorXd& gamma = scratch.gradient;
  Eigen::MatrixXd& Gamma = scratch.curvature;
  const int n = static_cast<int>(p_FP_.size());
  gamma.setZero();
  Gamma.setZero();
  if (relative_to_ < 0) {
    gamma.head(3 * n) = lambda;
  } else {
    const int o = 3 * n;  // R's origin, then its axes at o + 3 (a + 1)
    Eigen::Matrix3d R;
    for (int a = 0; a < 3; ++a) R.col(a) = y.segment<3>(o + 3 * (a + 1));
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d l = lambda.segment<3>(3 * i);
      const Eigen::Vector3d r = y.segment<3>(3 * i) - y.segment<3>(o);
      gamma.segment<3>(3 * i) = R * l;
      gamma.segment<3>(o) -= R * l;
      for (int a = 0; a < 3; ++a) {
        const int ra = o + 3 * (a + 1);
        gamma.segment<3>(ra) += l[a] * r;
        for (int c = 0; c < 3; ++c) {
          Gamma(ra + c, 3 * i + c) += l[a];
          Gamma(3 * i + c, ra + c) += l[a];
          Gamma(ra + c, o + c) -= l[a];
          Gamma(o + c, ra + c) -= l[a];
        }
      }
    }
  }
  AddInputHessians(kinematics, scratch, gamma.data(), Gamma.data(), static_cast<int>(gamma.size()),
                   H_tangent);
}

void PositionConstraint::EvaluateTangentIn(const PostureKinematics& kinematics, TermData* workspace,
                                           Eigen::Ref<Eigen::VectorXd> g,
                                           Eigen::MatrixXd* J_tangent) const {
  Workspace& w = static_cast<Workspace&>(*workspace);
  Eigen::Matrix3Xd& J_P = w.J_point;
  Eigen::Matrix3Xd& J_work = w.J_work;
  Matrix6Xd& J_R = w.J_frame;
  const Model& m = kinematics.model();
  const KinematicsData& data = kinematics.data();
  const Eigen::Isometry3d X_WF = FramePose(m, data, frame_);
  if (relative_to_ >= 0 && J_tangent) {
    FrameJacobian(m, data, relative_to_, JacobianFrame::kWorld, J_R);
  }
  for (size_t i = 0; i < p_FP_.size(); ++i) {
    const Eigen::Vector3d p_WP = X_WF * p_FP_[i];
    const int row = 3 * static_cast<int>(i);
    if (relative_to_ < 0) {
      g.segment<3>(row) = p_WP;
      if (J_tangent) {
        PointJacobian(m, data, frame_, p_FP_[i], J_P);
        J_tangent->middleRows<3>(row) = J_P;
      }
      continue;
    }
    const Eigen::Isometry3d X_WR = FramePose(m, data, relative_to_);
    const Eigen::Vector3d p_RP_W = p_WP - X_WR.translation();
    g.segment<3>(row) = X_WR.linear().transpose() * p_RP_W;
    if (J_tangent) {
      PointJacobian(m, data, frame_, p_FP_[i], J_P);
      J_work = J_P - J_R.bottomRows<3>();
      J_work.noalias() += Skew(p_RP_W) * J_R.topRows<3>();
      J_tangent->middleRows<3>(row).noalias() = X_WR.linear().transpose() * J_work;
    }
  }
}

ConstraintType PositionConstraintType() {
  ConstraintType type;
  type.name = "position";
  type.summary = "points fixed on a frame lie in a box, in world or in another frame";
  type.example_yaml = R"(type: position
name: left_hand_box
frame: l_hand_grasp
points: [[0, 0, 0]]
lower: [0.2, null, 0.9]
upper: [0.6, 0.5, 1.3]
)";
  type.factory = [](const YAML::Node& node, const SpecContext& context, const KnotSet& knots,
                    Problem& problem) {
    SpecReader reader(node, context);
    const int frame = reader.RequiredFrame("frame");
    const std::vector<Eigen::Vector3d> points =
        reader.OptionalPoints("points", {Eigen::Vector3d::Zero()});
    const int relative_to = reader.OptionalFrameOrWorld("relative_to");
    const RowBounds bounds = reader.OptionalBounds("lower", "upper", 3);
    reader.CheckNoUnknownFields();
    AddForEachPosture(reader.entry_name(), knots, problem, [&](const std::string& name) {
      return std::make_shared<PositionConstraint>(name, context.model, frame, points, relative_to,
                                                  bounds.lower.head<3>(), bounds.upper.head<3>());
    });
  };
  return type;
}

}  // namespace wbp
