#pragma once
/// @file
/// `fixed_orientation`: a frame keeps the same world orientation across a time span.

#include <Eigen/Core>
#include <memory>
#include <string>

#include "constraints/constraint_registry.h"
#include "constraints/two_posture_constraint.h"

namespace wbp {

/// Frame F has the same world orientation at postures a and b. With M = R_WF(q_a)^T R_WF(q_b)
/// (the rotation from F at a to F at b): g = vee(M - M^T) / 2 = sin(angle) * axis = 0 (3 rows
/// "<name>.dR[x]", in F at a). Smooth and well-posed near angle 0 (its Jacobian there has full
/// rank 3); it also vanishes at angle pi, a point the solver only reaches from a far start.
/// Derivative: with u = R_WF(q_a)^T (w_b - w_a) (world angular velocities of F), dM = [u]x M and
/// dg = (trace(M) I - M) u / 2.
class FixedOrientationConstraint : public TwoPostureConstraint {
 public:
  FixedOrientationConstraint(std::string name, std::shared_ptr<const Model> model, int frame);

 protected:
  void EvaluateTangent(const PostureKinematics& a, const PostureKinematics& b,
                       Eigen::Ref<Eigen::VectorXd> g, Eigen::MatrixXd* J_a,
                       Eigen::MatrixXd* J_b) const override;

 private:
  int frame_;
  mutable Matrix6Xd J_F_;
};

/// The registry entry of `fixed_orientation`: binds (first posture of the span, each later
/// one). Fields: frame. Needs >= 2 postures in the span.
ConstraintType FixedOrientationConstraintType();

}  // namespace wbp
