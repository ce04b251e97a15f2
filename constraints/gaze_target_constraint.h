#pragma once
/// @file
/// `gaze_target`: a frame axis from a point on the frame points at a world target point.

#include <Eigen/Core>
#include <memory>
#include <string>

#include "constraints/constraint_registry.h"
#include "constraints/posture_constraint.h"

namespace wbp {

/// The ray from O (fixed on frame F at p_FO, m) along a_W = R_WF a_F (unit) points at the world
/// point t_W within `half_angle` (rad). With d = t_W - p_WO and the smoothed length
/// s = sqrt(d . d + eps^2), eps = kGazeTargetEpsilon: g = a_W . d - cos(half_angle) s >= 0.
/// eps keeps g smooth at d = 0 (where g = -cos(half_angle) eps < 0 for half_angle < 90 deg:
/// an eye cannot look at its own position); it shifts the cone by < eps in distance.
/// Derivative: dg = ((a_W x d) . J_wWF - (a_W - cos(half_angle) d / s) . J_WO) v.
class GazeTargetConstraint : public PostureConstraint {
 public:
  static constexpr double kGazeTargetEpsilon = 1e-6;  ///< m

  GazeTargetConstraint(std::string name, std::shared_ptr<const Model> model, int frame,
                       const Eigen::Vector3d& axis_F, const Eigen::Vector3d& p_FO,
                       const Eigen::Vector3d& target_W, double half_angle);

 protected:
  void EvaluateTangent(const PostureKinematics& kinematics, Eigen::Ref<Eigen::VectorXd> g,
                       Eigen::MatrixXd* J_tangent) const override;

 private:
  int frame_;
  Eigen::Vector3d axis_F_;
  Eigen::Vector3d p_FO_;
  Eigen::Vector3d target_W_;
  double cos_half_angle_;
  mutable Matrix6Xd J_F_;
  mutable Eigen::Matrix3Xd J_O_;
};

/// The registry entry of `gaze_target`. Fields: frame, axis ([x, y, z] in F, default
/// [0, 0, 1]), origin ([x, y, z] in F, m, default [0, 0, 0]), target ([x, y, z] in world, m,
/// required), half_angle_deg ([0, 180], required).
ConstraintType GazeTargetConstraintType();

}  // namespace wbp
