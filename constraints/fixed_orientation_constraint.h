#pragma once
/// @file
/// `fixed_orientation`: a frame keeps the same world orientation across a time span.

#include <Eigen/Core>
#include <memory>
#include <string>

#include "constraints/constraint_registry.h"
#include "constraints/two_posture_constraint.h"

namespace wbp {

/// Frame F has the same world orientation at postures a and b. With M = R_WF(q_a)' R_WF(q_b)
/// (the rotation from F at a to F at b): g = log(M), the rotation vector (rad, in F at a;
/// 3 rows "<name>.log_R_ab[x]") = 0. Unit slope and full rank at angle 0, and a half turn
/// has |g| = pi, so a flipped frame does not meet it (rotation_error.h). Derivative: with
/// u_k the columns of R_WF at a and b and d g / d u_k from the templated log map,
/// dg = sum_k (u_k x d g / d u_k) . w (w the world angular velocity of F at that posture).
class FixedOrientationConstraint : public TwoPostureConstraint {
 public:
  FixedOrientationConstraint(std::string name, std::shared_ptr<const Model> model, int frame);

 protected:
  void EvaluateTangent(const PostureKinematics& a, const PostureKinematics& b, Scratch& scratch,
                       Eigen::Ref<Eigen::VectorXd> g, Eigen::MatrixXd* J_a,
                       Eigen::MatrixXd* J_b) const override;
  bool has_tangent_hessian() const override { return true; }
  void EvaluateTangentHessian(const PostureKinematics& a, const PostureKinematics& b,
                              Scratch& scratch, const Eigen::Ref<const Eigen::VectorXd>& lambda,
                              Eigen::MatrixXd& H_aa, Eigen::MatrixXd& H_bb,
                              Eigen::MatrixXd& H_ba) const override;

 private:
  int frame_;
};

/// The registry entry of `fixed_orientation`: binds (first posture of the span, each later
/// one). Fields: frame. Needs >= 2 postures in the span.
ConstraintType FixedOrientationConstraintType();

}  // namespace wbp
