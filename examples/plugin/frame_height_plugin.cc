// An example constraint plugin: `frame_height` keeps a frame's origin at a given height (world
// z, m). Built as a shared library (add_library(MODULE)) and loaded at run time with
// ConstraintRegistry::LoadPlugin, e.g. `wbp ik --plugin libwbp_frame_height_plugin.so`.
//
// The plugin ABI: export `extern "C" void wbp_register_constraints(wbp::ConstraintRegistry&)`
// with default visibility, and the ABI record (WBP_DEFINE_PLUGIN_ABI(), checked before the
// registration function is called); it registers types like any built-in. The library is
// compiled against the same wbp headers and links the same libwbp_constraints.so as the host.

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
  FrameHeightConstraint(std::string name, std::shared_ptr<const wbp::Model> model, int frame,
                        double height)
      : PostureConstraint(name, model, 1, FrameDependencies(ModelOf(model, name), frame)),
        frame_(frame) {
    SetRowBounds(Eigen::VectorXd::Constant(1, height), Eigen::VectorXd::Constant(1, height));
    SetRowNames({this->name() + ".p_W[z]"});
  }

 protected:
  // Scratch space of one binding (one knot): sized once, so evaluation does not allocate.
  struct Workspace : wbp::TermData {
    Eigen::Matrix3Xd J_P;
  };
  std::unique_ptr<wbp::TermData> CreateWorkspace() const override {
    auto workspace = std::make_unique<Workspace>();
    workspace->J_P = Eigen::Matrix3Xd::Zero(3, model().nv);
    return workspace;
  }
  void EvaluateTangentIn(const wbp::PostureKinematics& kinematics, wbp::TermData* workspace,
                         Eigen::Ref<Eigen::VectorXd> g, Eigen::MatrixXd* J_tangent) const override {
    g[0] = wbp::FramePose(kinematics.model(), kinematics.data(), frame_).translation().z();
    if (!J_tangent) return;
    Eigen::Matrix3Xd& J_P = static_cast<Workspace*>(workspace)->J_P;
    wbp::PointJacobian(kinematics.model(), kinematics.data(), frame_, Eigen::Vector3d::Zero(), J_P);
    J_tangent->row(0) = J_P.row(2);
  }

 private:
  int frame_;
};

wbp::ConstraintType FrameHeightType() {
  wbp::ConstraintType type;
  type.name = "frame_height";
  type.summary = "a frame's origin at a given world height (plugin example)";
  type.example_yaml = "type: frame_height\nframe: l_hand_grasp\nheight: 1.2\n";
  type.factory = [](const YAML::Node& node, const wbp::SpecContext& context,
                    const wbp::KnotSet& knots, wbp::Problem& problem) {
    wbp::SpecReader reader(node, context);
    const int frame = reader.RequiredFrame("frame");
    const double height = reader.RequiredDouble("height");
    reader.CheckNoUnknownFields();
    // One immutable evaluator bound at every knot of the span (each binding has its own
    // workspace and its knot's kinematics).
    auto constraint =
        std::make_shared<FrameHeightConstraint>(reader.entry_name(), context.model, frame, height);
    for (int i = 0; i < knots.size(); ++i) problem.AddConstraint(constraint, {knots[i].q()});
  };
  return type;
}

}  // namespace wbp_example

WBP_DEFINE_PLUGIN_ABI();

extern "C" __attribute__((visibility("default"))) void wbp_register_constraints(
    wbp::ConstraintRegistry& registry) {
  registry.Register(wbp_example::FrameHeightType());
}
