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
/// point t_W within `half_angle` (rad). With d = t_W - p_WO, rows in rad with unit slope at
/// their bounds (as gaze_direction, gaze_rows.h):
/// - half_angle > 0: one row, the cone row (ConeRow, rotation_error.h) <= half_angle of the angle
/// atan2(|a_W x d|, a_W . d) ("<name>.cone");
/// - half_angle = 0: two rows, the off-axis angles atan2(b_i . d, a_W . d) = 0
///   ("<name>.off_axis[1|2]").
/// At d = 0 (the target at the origin O) the angle is undefined and reads pi.
class GazeTargetConstraint : public PostureConstraint {
 public:
  GazeTargetConstraint(std::string name, std::shared_ptr<const Model> model, int frame,
                       const Eigen::Vector3d& axis_F, const Eigen::Vector3d& p_FO,
                       const Eigen::Vector3d& target_W, double half_angle);

 protected:
  void EvaluateTangentIn(const PostureKinematics& kinematics, TermData* workspace,
                         Eigen::Ref<Eigen::VectorXd> g, Eigen::MatrixXd* J_tangent) const override;
  bool has_tangent_hessian() const override { return true; }
  void EvaluateTangentHessianIn(const PostureKinematics& kinematics, TermData* workspace,
                                const Eigen::Ref<const Eigen::VectorXd>& lambda,
                                Eigen::MatrixXd& H_tangent) const override;

 private:
  int frame_;
  Eigen::Vector3d axis_F_;
  Eigen::Vector3d p_FO_;
  Eigen::Vector3d target_W_;
  bool exact_;  // half angle 0: two off-axis rows
  double half_angle_;
};

/// The registry entry of `gaze_target`. Fields: frame, axis ([x, y, z] in F, default
/// [0, 0, 1]), origin ([x, y, z] in F, m, default [0, 0, 0]), target ([x, y, z] in world, m,
/// required), half_angle_deg ([0, 180], required).
ConstraintType GazeTargetConstraintType();

}  // namespace wbp
