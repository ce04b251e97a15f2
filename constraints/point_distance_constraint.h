#pragma once
/// @file
/// `point_distance`: the distance between points on two frames lies in an interval.

#include <Eigen/Core>
#include <memory>
#include <string>

#include "constraints/constraint_registry.h"
#include "constraints/posture_constraint.h"

namespace wbp {

/// P fixed on frame A at p_AP and Q fixed on frame B at p_BQ (m): lower <= |p_WQ - p_WP| <=
/// upper (m, upper may be +inf). Rows in m with unit slope at their bounds:
/// - lower > 0 (or upper infinite): one row, the distance |p_WQ - p_WP| in [lower, upper]
///   ("<name>.distance"; its kink at distance 0 is outside the bounds);
/// - lower = 0 < upper < inf: one row the cone row of |d| (ConeRow) <= upper ("<name>.ball"),
///   which equals upper with unit slope where the distance does and is smooth at d = 0;
/// - upper = 0: three rows p_WQ - p_WP = 0 ("<name>.p_PQ_W[x|y|z]"), smooth.
class PointDistanceConstraint : public PostureConstraint {
 public:
  PointDistanceConstraint(std::string name, std::shared_ptr<const Model> model, int frame_a,
                          const Eigen::Vector3d& p_AP, int frame_b, const Eigen::Vector3d& p_BQ,
                          double lower, double upper);

 protected:
  void EvaluateTangentIn(const PostureKinematics& kinematics, TermData* workspace,
                         Eigen::Ref<Eigen::VectorXd> g, Eigen::MatrixXd* J_tangent) const override;
  bool has_tangent_hessian() const override { return true; }
  void EvaluateTangentHessianIn(const PostureKinematics& kinematics, TermData* workspace,
                                const Eigen::Ref<const Eigen::VectorXd>& lambda,
                                Eigen::MatrixXd& H_tangent) const override;

 private:
  int frame_a_;
  Eigen::Vector3d p_AP_;
  int frame_b_;
  Eigen::Vector3d p_BQ_;
  bool coincident_;    // upper = 0: three rows
  double cone_upper_;  // > 0: the smooth ball row for lower = 0
};

/// The registry entry of `point_distance`. Fields: frame_a, point_a ([x, y, z] in A, m,
/// default origin), frame_b, point_b (in B, default origin), lower (m, >= 0, default 0),
/// upper (m, default / null = unbounded).
ConstraintType PointDistanceConstraintType();

}  // namespace wbp
