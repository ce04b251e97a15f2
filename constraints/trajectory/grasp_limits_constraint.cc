#include "constraints/trajectory/grasp_limits_constraint.h"

#include <limits>

#include "constraints/factory_support.h"
#include "constraints/spec_reader.h"
#include "constraints/trajectory/knot_rows.h"
#include "constraints/trajectory/trajectory_entry.h"

namespace wbp {

ConstraintType GraspLimitsConstraintType() {
  ConstraintType type;
  type.name = "grasp_limits";
  type.summary = "grasp force bounded in norm, grasp torque per axis of the grasping frame";
  type.example_yaml = R"(type: grasp_limits
name: right_hand_grasp
contact: right_hand
frame: r_hand_grasp
force_max: 300
torque_max: [10, 10, 5]
)";
  type.factory = [](const YAML::Node& node, const SpecContext& context, const KnotSet& knots,
                    Problem& problem) {
    SpecReader reader(node, context);
    RequireTrajectoryKnots(reader, knots, {"q", "v"});
    const ContactBlocks contact = ReadContact(reader, knots, problem);
    const int frame = reader.RequiredFrame("frame");
    const double force_max = reader.RequiredDouble("force_max");
    if (!(force_max > 0.0)) {
      throw reader.Error("force_max", "must be > 0 N, got " + std::to_string(force_max));
    }
    const Eigen::Vector3d torque_max = reader.RequiredVector3("torque_max");
    if ((torque_max.array() < 0.0).any()) {
      throw reader.Error("torque_max", "every entry must be >= 0 N m");
    }
    reader.CheckNoUnknownFields();
    const std::string entry = reader.entry_name();
    const double inv_weight = 1.0 / TrajectoryWeight(*context.model);
    for (int i = 0; i < static_cast<int>(contact.knots.size()); ++i) {
      const ContactAtKnot& at = contact.knots[i];
      if (!at.force) continue;
      KnotRowsLayout layout;
      layout.block_sizes = {3};
      layout.entries = {{0, 0}, {0, 1}, {0, 2}};
      layout.lower = Eigen::VectorXd::Constant(1, -std::numeric_limits<double>::infinity());
      layout.upper = Eigen::VectorXd::Zero(1);
      layout.row_names = {AtKnot(entry + ".force", at.knot)};
      problem.AddConstraint(MakeKnotRows(AtKnot(entry + ".force", at.knot), std::move(layout),
                                         GraspForceRows{force_max, inv_weight}),
                            {*at.force});
      if (!at.torque) continue;
      KnotRowsLayout torque;
      torque.model = context.model;
      for (int a = 0; a < 3; ++a) {
        torque.inputs.push_back(KinematicInput::FrameVector(frame, Eigen::Vector3d::Unit(a)));
        torque.row_names.push_back(AtKnot(entry + ".torque[" + AxisName(a) + "]", at.knot));
      }
      torque.block_sizes = {3};
      torque.entries = {{0, 0}, {0, 1}, {0, 2}};
      torque.upper = torque_max * inv_weight;
      torque.lower = -torque.upper;
      problem.AddConstraint(MakeKnotRows(AtKnot(entry + ".torque", at.knot), std::move(torque),
                                         GraspTorqueRows{inv_weight}),
                            {knots[i].q(), *at.torque});
    }
  };
  return type;
}

}  // namespace wbp
