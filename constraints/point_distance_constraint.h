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
/// upper (m, upper may be +inf). Smooth formulation on the squared distance:
/// g = |p_WQ - p_WP|^2 in [lower^2, upper^2], dg = 2 (p_WQ - p_WP)^T (J_WQ - J_WP) v.
class PointDistanceConstraint : public PostureConstraint {
 public:
  PointDistanceConstraint(std::string name, std::shared_ptr<const Model> model, int frame_a,
                          const Eigen::Vector3d& p_AP, int frame_b, const Eigen::Vector3d& p_BQ,
                          double lower, double upper);

 protected:
  void EvaluateTangent(const PostureKinematics& kinematics, Eigen::Ref<Eigen::VectorXd> g,
                       Eigen::MatrixXd* J_tangent) const override;

 private:
  int frame_a_;
  Eigen::Vector3d p_AP_;
  int frame_b_;
  Eigen::Vector3d p_BQ_;
  mutable Eigen::Matrix3Xd J_P_;
  mutable Eigen::Matrix3Xd J_Q_;
};

/// The registry entry of `point_distance`. Fields: frame_a, point_a ([x, y, z] in A, m,
/// default origin), frame_b, point_b (in B, default origin), lower (m, >= 0, default 0),
/// upper (m, default / null = unbounded).
ConstraintType PointDistanceConstraintType();

}  // namespace wbp
