#pragma once
/// @file
/// `fixed_position`: a point on a frame stays at the same world position across a time span.

#include <Eigen/Core>
#include <memory>
#include <string>

#include "constraints/constraint_registry.h"
#include "constraints/two_posture_constraint.h"

namespace wbp {

/// Point P fixed on frame F at p_FP (m) has the same world position at postures a and b:
/// g = p_WP(q_b) - p_WP(q_a) = 0 (3 rows "<name>.dp_W[x]"); J_a = -J_WP(q_a), J_b = J_WP(q_b).
class FixedPositionConstraint : public TwoPostureConstraint {
 public:
  FixedPositionConstraint(std::string name, std::shared_ptr<const Model> model, int frame,
                          const Eigen::Vector3d& p_FP);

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
  Eigen::Vector3d p_FP_;
};

/// The registry entry of `fixed_position`: binds (first posture of the span, each later one).
/// Fields: frame, point ([x, y, z] in F, m, default origin). Needs >= 2 postures in the span.
ConstraintType FixedPositionConstraintType();

}  // namespace wbp
