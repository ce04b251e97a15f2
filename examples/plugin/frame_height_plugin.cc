// An example constraint plugin: `frame_height` keeps a frame's origin at a given height (world
// z, m). Built as a shared library (add_library(MODULE)) and loaded at run time with
// ConstraintRegistry::LoadPlugin, e.g. `wbp ik --plugin libwbp_frame_height_plugin.so`.
//
// The plugin ABI: export `extern "C" void wbp_register_constraints(wbp::ConstraintRegistry&)`
// with default visibility; it registers types like any built-in. The library is compiled
// against the same wbp headers and links the same libwbp_constraints.so as the host.

#include <memory>
#include <string>

#include "constraints/constraint_registry.h"
#include "constraints/posture_constraint.h"
#include "constraints/spec_reader.h"
#include "core/kinematics/kinematics.h"

namespace wbp_example {

/// z of frame F's origin (world, m) equals `height`: g = p_WF,z, J = row z of F's Jacobian.
class FrameHeightConstraint : public wbp::PostureConstraint {
 public:
  FrameHeightConstraint(std::string name, std::shared_ptr<const wbp::PostureKinematics> kinematics,
                        int frame, double height)
      : PostureConstraint(name, kinematics, 1, FrameDependencies(ModelOf(kinematics, name), frame)),
        frame_(frame),
        J_(Eigen::Matrix3Xd::Zero(3, model().nv)) {
    SetRowBounds(Eigen::VectorXd::Constant(1, height), Eigen::VectorXd::Constant(1, height));
    SetRowNames({this->name() + ".p_W[z]"});
  }

 protected:
  void EvaluateTangent(const wbp::PostureKinematics& kinematics, Eigen::Ref<Eigen::VectorXd> g,
                       Eigen::MatrixXd* J_tangent) const override {
    g[0] = wbp::FramePose(kinematics.model(), kinematics.data(), frame_).translation().z();
    if (!J_tangent) return;
    wbp::PointJacobian(kinematics.model(), kinematics.data(), frame_, Eigen::Vector3d::Zero(), J_);
    J_tangent->row(0) = J_.row(2);
  }

 private:
  int frame_;
  mutable Eigen::Matrix3Xd J_;  // workspace: no allocation while evaluating
};

wbp::ConstraintType FrameHeightType() {
  wbp::ConstraintType type;
  type.name = "frame_height";
  type.summary = "a frame's origin at a given world height (plugin example)";
  type.example_yaml = "type: frame_height\nframe: l_hand_grasp\nheight: 1.2\n";
  type.factory = [](const YAML::Node& node, const wbp::SpecContext& context,
                    const wbp::PostureSet& postures, wbp::Problem& problem) {
    wbp::SpecReader reader(node, context);
    const int frame = reader.RequiredFrame("frame");
    const double height = reader.RequiredDouble("height");
    reader.CheckNoUnknownFields();
    for (int i = 0; i < postures.size(); ++i) {
      const std::string name = reader.entry_name() +
                               (postures.size() > 1 ? "@" + std::to_string(postures.knots[i]) : "");
      problem.AddConstraint(
          std::make_shared<FrameHeightConstraint>(name, postures.kinematics[i], frame, height),
          {postures.q_blocks[i]});
    }
  };
  return type;
}

}  // namespace wbp_example

extern "C" __attribute__((visibility("default"))) void wbp_register_constraints(
    wbp::ConstraintRegistry& registry) {
  registry.Register(wbp_example::FrameHeightType());
}
