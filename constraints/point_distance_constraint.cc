#include "constraints/point_distance_constraint.h"

#include <limits>
#include <sstream>

#include "constraints/factory_support.h"
#include "constraints/spec_reader.h"
#include "core/kinematics/kinematics.h"

namespace wbp {

PointDistanceConstraint::PointDistanceConstraint(std::string name,
                                                 std::shared_ptr<const Model> model_ptr,
                                                 int frame_a, const Eigen::Vector3d& p_AP,
                                                 int frame_b, const Eigen::Vector3d& p_BQ,
                                                 double lower, double upper)
    : PostureConstraint(name, model_ptr, 1,
                        CheckedFrameDependencies(model_ptr, name, {frame_a, frame_b})),
      frame_a_(frame_a),
      p_AP_(p_AP),
      frame_b_(frame_b),
      p_BQ_(p_BQ) {
  if (!(lower >= 0.0 && lower <= upper)) {
    throw std::invalid_argument(this->name() + ": need 0 <= lower <= upper");
  }
  SetRowBounds(Eigen::VectorXd::Constant(1, lower * lower),
               Eigen::VectorXd::Constant(1, upper * upper));
  SetRowNames({this->name() + ".distance_squared"});
  J_P_ = Eigen::Matrix3Xd::Zero(3, model().nv);
  J_Q_ = Eigen::Matrix3Xd::Zero(3, model().nv);
}

void PointDistanceConstraint::EvaluateTangent(const PostureKinematics& kinematics,
                                              Eigen::Ref<Eigen::VectorXd> g,
                                              Eigen::MatrixXd* J_tangent) const {
  const KinematicsData& data = kinematics.data();
  const Eigen::Vector3d d = FramePose(kinematics.model(), data, frame_b_) * p_BQ_ -
                            FramePose(kinematics.model(), data, frame_a_) * p_AP_;
  g[0] = d.squaredNorm();
  if (!J_tangent) return;
  PointJacobian(kinematics.model(), data, frame_a_, p_AP_, J_P_);
  PointJacobian(kinematics.model(), data, frame_b_, p_BQ_, J_Q_);
  J_Q_ -= J_P_;
  J_tangent->row(0).noalias() = 2.0 * d.transpose() * J_Q_;
}

ConstraintType PointDistanceConstraintType() {
  ConstraintType type;
  type.name = "point_distance";
  type.summary = "distance between points on two frames in [lower, upper] (squared, smooth)";
  type.example_yaml = R"(type: point_distance
name: hands_apart
frame_a: l_hand_grasp
frame_b: r_hand_grasp
lower: 0.3
upper: 0.6
)";
  type.factory = [](const YAML::Node& node, const SpecContext& context, const KnotSet& knots,
                    Problem& problem) {
    SpecReader reader(node, context);
    const int frame_a = reader.RequiredFrame("frame_a");
    const Eigen::Vector3d point_a = reader.OptionalVector3("point_a", Eigen::Vector3d::Zero());
    const int frame_b = reader.RequiredFrame("frame_b");
    const Eigen::Vector3d point_b = reader.OptionalVector3("point_b", Eigen::Vector3d::Zero());
    const double lower = reader.OptionalNonNegative("lower", 0.0);
    const double upper =
        reader.OptionalNonNegative("upper", std::numeric_limits<double>::infinity());
    if (lower > upper) {
      std::ostringstream message;
      message << "lower = " << lower << " m exceeds upper = " << upper << " m";
      throw reader.Error("upper", message.str());
    }
    reader.CheckNoUnknownFields();
    AddForEachPosture(reader.entry_name(), knots, problem, [&](const std::string& name) {
      return std::make_shared<PointDistanceConstraint>(name, context.model, frame_a, point_a,
                                                       frame_b, point_b, lower, upper);
    });
  };
  return type;
}

}  // namespace wbp
