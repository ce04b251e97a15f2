#include "constraints/point_distance_constraint.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "constraints/factory_support.h"
#include "constraints/rotation_error.h"
#include "constraints/spec_reader.h"
#include "core/kinematics/kinematics.h"

namespace wbp {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

PointDistanceConstraint::PointDistanceConstraint(std::string name,
                                                 std::shared_ptr<const Model> model_ptr,
                                                 int frame_a, const Eigen::Vector3d& p_AP,
                                                 int frame_b, const Eigen::Vector3d& p_BQ,
                                                 double lower, double upper)
    : PostureConstraint(name, model_ptr, upper == 0.0 ? 3 : 1,
                        CheckedFrameDependencies(model_ptr, name, {frame_a, frame_b})),
      frame_a_(frame_a),
      p_AP_(p_AP),
      frame_b_(frame_b),
      p_BQ_(p_BQ),
      coincident_(upper == 0.0),
      cone_upper_(lower == 0.0 && upper > 0.0 && std::isfinite(upper) ? upper : 0.0) {
  if (!(lower >= 0.0 && lower <= upper)) {
    throw std::invalid_argument(this->name() + ": need 0 <= lower <= upper");
  }
  if (coincident_) {
    SetRowBounds(Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(3));
    SetRowNames(
        {this->name() + ".p_PQ_W[x]", this->name() + ".p_PQ_W[y]", this->name() + ".p_PQ_W[z]"});
  } else {
    SetRowBounds(Eigen::VectorXd::Constant(1, cone_upper_ > 0.0 ? -kInf : lower),
                 Eigen::VectorXd::Constant(1, upper));
    SetRowNames({this->name() + (cone_upper_ > 0.0 ? ".ball" : ".distance")});
  }
  SetInputs({KinematicInput::Point(frame_a_, p_AP_), KinematicInput::Point(frame_b_, p_BQ_)});
}

namespace {

template <typename T>
void PointDistanceRows(const Vec3<T>* y, bool coincident, double cone_upper, T* out) {
  const Vec3<T> d = y[1] - y[0];
  if (coincident) {
    out[0] = d.x;
    out[1] = d.y;
    out[2] = d.z;
    return;
  }
  const T d2 = Dot(d, d);
  if (cone_upper > 0.0) {
    out[0] = ConeRow(d2, cone_upper);
    return;
  }
  out[0] = ValueOf(d2) > 0.0 ? Sqrt(d2) : T(0.0);
}

}  // namespace

void PointDistanceConstraint::EvaluateTangentIn(const PostureKinematics& kinematics,
                                                TermData* workspace, Eigen::Ref<Eigen::VectorXd> g,
                                                Eigen::MatrixXd* J_tangent) const {
  EvaluateInputRows<2>(
      kinematics, Inputs(workspace),
      [&](const auto* y, auto* out) { PointDistanceRows(y, coincident_, cone_upper_, out); }, g,
      J_tangent);
}

void PointDistanceConstraint::EvaluateTangentHessianIn(
    const PostureKinematics& kinematics, TermData* workspace,
    const Eigen::Ref<const Eigen::VectorXd>& lambda, Eigen::MatrixXd& H_tangent) const {
  AddInputRowsHessian<2>(
      kinematics, Inputs(workspace),
      [&](const auto* y, auto* out) { PointDistanceRows(y, coincident_, cone_upper_, out); },
      lambda, H_tangent);
}

ConstraintType PointDistanceConstraintType() {
  ConstraintType type;
  type.name = "point_distance";
  type.summary = "distance between points on two frames in [lower, upper] (m)";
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
