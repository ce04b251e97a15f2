#pragma once
/// @file
/// `gaze_direction`: a frame axis lies within a cone around a world direction.

#include <Eigen/Core>
#include <memory>
#include <string>

#include "constraints/constraint_registry.h"
#include "constraints/posture_constraint.h"

namespace wbp {

/// The axis a_F (unit, in frame F) seen in world, a_W = R_WF a_F, is within `half_angle` (rad)
/// of the unit world direction d_W. Rows in rad with unit slope at their bounds:
/// - half_angle > 0: one row, the cone row of the angle (ConeRow, rotation_error.h) <= half_angle
/// with the
///   angle atan2(|a_W x d_W|, a_W . d_W) (ConeRow: unit slope at the bound, smooth on the
///   cone's axis; "<name>.cone");
/// - half_angle = 0: two rows, the off-axis angles atan2(b_i . d_W, a_W . d_W) = 0 with b_1,
///   b_2 = R_WF b_iF completing a_F to an orthonormal triad ("<name>.off_axis[1|2]"): well posed
///   at zero, and a half turn is not a solution (gaze_rows.h).
class GazeDirectionConstraint : public PostureConstraint {
 public:
  GazeDirectionConstraint(std::string name, std::shared_ptr<const Model> model, int frame,
                          const Eigen::Vector3d& axis_F, const Eigen::Vector3d& target_direction_W,
                          double half_angle);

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
  Eigen::Vector3d direction_W_;
  bool exact_;  // half angle 0: two off-axis rows
  double half_angle_;
};

/// The registry entry of `gaze_direction`. Fields: frame, axis ([x, y, z] in F, non-zero,
/// default [0, 0, 1]), target_direction ([x, y, z] in world, non-zero, required),
/// half_angle_deg (cone half-angle, [0, 180], required).
ConstraintType GazeDirectionConstraintType();

}  // namespace wbp
