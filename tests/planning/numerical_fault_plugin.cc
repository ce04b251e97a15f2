// A test plugin for numerical faults (issue 13): type `numerical_fault` evaluates to NaN or
// +Inf (field `value`: nan | inf) wherever the coordinate of joint `joint` (rad or m) lies
// outside [lower, upper], and to that coordinate, unconstrained, inside. So a spec chooses the
// points where the problem stops evaluating: an empty band (lower > upper is allowed here)
// faults at the seed, a narrow band around the seed as soon as the solver moves the joint.
// Stateless (no counters): the value depends on the point only.
#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "constraints/constraint_registry.h"
#include "constraints/posture_constraint.h"
#include "constraints/spec_reader.h"

namespace wbp_test {

/// g = q_joint inside [lower, upper], NaN or +Inf outside; bounds (-inf, inf); dg/dq_joint = 1
/// (NaN outside).
class NumericalFaultConstraint : public wbp::PostureConstraint {
 public:
  NumericalFaultConstraint(std::string name, std::shared_ptr<const wbp::Model> model, int body,
                           double lower, double upper, double fault)
      : PostureConstraint(name, model, 1, {model->bodies[body].idx_v}),
        idx_q_(model->bodies[body].idx_q),
        idx_v_(model->bodies[body].idx_v),
        lower_(lower),
        upper_(upper),
        fault_(fault) {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    SetRowBounds(Eigen::VectorXd::Constant(1, -kInf), Eigen::VectorXd::Constant(1, kInf));
    SetRowNames({this->name() + ".q"});
  }

 protected:
  void EvaluateTangentIn(const wbp::PostureKinematics& kinematics, wbp::TermData*,
                         Eigen::Ref<Eigen::VectorXd> g, Eigen::MatrixXd* J) const override {
    const double q = kinematics.q()[idx_q_];
    const bool inside = q >= lower_ && q <= upper_;
    g[0] = inside ? q : fault_;
    if (J) {
      J->row(0).setZero();
      (*J)(0, idx_v_) = inside ? 1.0 : std::numeric_limits<double>::quiet_NaN();
    }
  }

 private:
  int idx_q_, idx_v_;
  double lower_, upper_, fault_;
};

wbp::ConstraintType NumericalFaultType() {
  wbp::ConstraintType type;
  type.name = "numerical_fault";
  type.summary = "NaN or Inf wherever a joint leaves [lower, upper] (test plugin)";
  type.example_yaml = "type: numerical_fault\njoint: elbow\nlower: 1.1\nupper: 1.3\nvalue: nan\n";
  type.factory = [](const YAML::Node& node, const wbp::SpecContext& context,
                    const wbp::KnotSet& knots, wbp::Problem& problem) {
    wbp::SpecReader reader(node, context);
    const std::string joint = reader.RequiredString("joint");
    const auto body = context.model->FindJoint(joint);
    if (!body) throw reader.Error("joint", "no joint '" + joint + "' with a coordinate");
    const double lower = reader.RequiredDouble("lower");
    const double upper = reader.RequiredDouble("upper");
    const std::string value = reader.OptionalString("value", "nan");
    if (value != "nan" && value != "inf") throw reader.Error("value", "expected nan or inf");
    reader.CheckNoUnknownFields();
    const double fault = value == "nan" ? std::numeric_limits<double>::quiet_NaN()
                                        : std::numeric_limits<double>::infinity();
    auto constraint = std::make_shared<NumericalFaultConstraint>(reader.entry_name(), context.model,
                                                                 *body, lower, upper, fault);
    for (int i = 0; i < knots.size(); ++i) problem.AddConstraint(constraint, {knots[i].q()});
  };
  return type;
}

}  // namespace wbp_test

WBP_DEFINE_PLUGIN_ABI();

extern "C" __attribute__((visibility("default"))) void wbp_register_constraints(
    wbp::ConstraintRegistry& registry) {
  registry.Register(wbp_test::NumericalFaultType());
}
