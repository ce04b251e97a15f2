#pragma once
/// @file
/// Bounds on joint positions (JointBoundsConstraint) and the `joint_limits` type; the `posture`
/// type, which builds the same constraint from per-joint bounds, is in posture_bounds_type.h.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "constraints/constraint_registry.h"
#include "constraints/posture_constraint.h"

namespace wbp {

/// lower_i <= q_j(i) <= upper_i for 1-dof joints j(i) (body indices of revolute or prismatic
/// joints; rad or m). Linear: the Jacobian has a single 1 per row. Rows "<name>.<joint>".
class JointBoundsConstraint : public PostureConstraint {
 public:
  /// @throws std::invalid_argument if a body has no 1-dof joint or sizes differ.
  JointBoundsConstraint(std::string name, std::shared_ptr<const Model> model,
                        std::vector<int> joint_bodies, const Eigen::VectorXd& lower,
                        const Eigen::VectorXd& upper);

  /// All 1-dof joints with at least one finite URDF limit, with those limits (the `joint_limits`
  /// type). Returns null if no joint has a limit.
  static std::shared_ptr<JointBoundsConstraint> UrdfLimits(std::string name,
                                                           std::shared_ptr<const Model> model);
  /// True for a revolute or prismatic joint with a coordinate of its own (not a mimic joint).
  static bool IsOneDof(const Body& body);

 protected:
  void EvaluateTangent(const PostureKinematics& kinematics, Eigen::Ref<Eigen::VectorXd> g,
                       Eigen::MatrixXd* J_tangent) const override;
  /// Linear rows: the Hessian is zero.
  bool has_tangent_hessian() const override { return true; }

 private:
  std::vector<int> idx_q_;
  std::vector<int> idx_v_;
};

/// The registry entry of `joint_limits`: every joint within its URDF limits (no fields).
ConstraintType JointLimitsConstraintType();

}  // namespace wbp
