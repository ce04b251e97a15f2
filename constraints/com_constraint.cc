#include "constraints/com_constraint.h"

#include "constraints/factory_support.h"
#include "constraints/spec_reader.h"

namespace wbp {

ComConstraint::ComConstraint(std::string name, std::shared_ptr<const Model> model_ptr,
                             const Eigen::Vector3d& lower, const Eigen::Vector3d& upper)
    : PostureConstraint(std::move(name), std::move(model_ptr), 3) {
  SetRowBounds(lower, upper);
  SetRowNames({this->name() + ".p_WCm[x]", this->name() + ".p_WCm[y]", this->name() + ".p_WCm[z]"});
  SetInputs({KinematicInput::CenterOfMass()});
}

void ComConstraint::EvaluateTangentHessianIn(const PostureKinematics& kinematics,
                                             TermData* workspace,
                                             const Eigen::Ref<const Eigen::VectorXd>& lambda,
                                             Eigen::MatrixXd& H_tangent) const {
  InputScratch& scratch = Inputs(workspace);
  ComputeInputs(kinematics, scratch, true);
  const Eigen::Matrix3d zero = Eigen::Matrix3d::Zero();
  AddInputHessians(kinematics, scratch, lambda.data(), zero.data(), 3, H_tangent);
}

void ComConstraint::EvaluateTangent(const PostureKinematics& kinematics,
                                    Eigen::Ref<Eigen::VectorXd> g,
                                    Eigen::MatrixXd* J_tangent) const {
  g = kinematics.data().p_WCm;
  if (J_tangent) *J_tangent = kinematics.data().J_com;
}

ConstraintType ComConstraintType() {
  ConstraintType type;
  type.name = "com";
  type.summary = "the centre of mass lies in a world box";
  type.example_yaml = R"(type: com
name: com_box
lower: [-0.1, -0.1, 0.7]
upper: [0.1, 0.1, null]
)";
  type.factory = [](const YAML::Node& node, const SpecContext& context, const KnotSet& knots,
                    Problem& problem) {
    SpecReader reader(node, context);
    const RowBounds bounds = reader.OptionalBounds("lower", "upper", 3);
    reader.CheckNoUnknownFields();
    AddForEachPosture(reader.entry_name(), knots, problem, [&](const std::string& name) {
      return std::make_shared<ComConstraint>(name, context.model, bounds.lower.head<3>(),
                                             bounds.upper.head<3>());
    });
  };
  return type;
}

}  // namespace wbp
