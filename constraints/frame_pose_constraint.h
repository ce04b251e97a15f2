#pragma once
/// @file
/// `frame_pose`: a frame's position and orientation, within tolerances or exactly, in world or
/// relative to another frame. One entry fixes a foot.

#include <Eigen/Core>
#include <memory>
#include <string>

#include "constraints/constraint_registry.h"
#include "constraints/posture_constraint.h"

namespace wbp {

/// The pose of frame F (its point P at p_FP, m, and its orientation) relative to a target pose
/// T: X_WT = (R_target, p_target) in world, or X_WT = X_WR (R_target, p_target) relative to
/// frame R. Rows, in m and rad with unit slope at their bounds for every tolerance:
/// - 3 position rows p_RP - p_target in [-position_tolerance, position_tolerance]
///   per axis, with p_RP = R_WR' (p_WP - p_WR) (p_WP in world), "<name>.p[x|y|z]" (m);
/// - orientation tolerance 0: 3 rows log(R_TF) = 0 (rotation vector, T axes,
///   "<name>.log_R_TF[x|y|z]", rad), well posed at zero error and not met by a half turn;
///   tolerance > 0: 1 row, the cone row of the angle (ConeRow) <= tol with the angle of R_TF
///   ("<name>.cone", rad: unit slope at the bound, smooth at angle 0; ConeRow).
/// Value, Jacobian and Hessian from one templated row function (rotation_error.h).
class FramePoseConstraint : public PostureConstraint {
 public:
  /// @param position_tolerance per-axis half-widths (m, >= 0). @param orientation_tolerance
  /// rad in [0, pi]. @throws std::invalid_argument for a bad frame or tolerance.
  FramePoseConstraint(std::string name, std::shared_ptr<const Model> model, int frame,
                      const Eigen::Vector3d& p_FP, int relative_to, const Eigen::Vector3d& p_target,
                      const Eigen::Matrix3d& R_target, const Eigen::Vector3d& position_tolerance,
                      double orientation_tolerance);

 protected:
  void EvaluateTangentIn(const PostureKinematics& kinematics, TermData* workspace,
                         Eigen::Ref<Eigen::VectorXd> g, Eigen::MatrixXd* J_tangent) const override;
  bool has_tangent_hessian() const override { return true; }
  void EvaluateTangentHessianIn(const PostureKinematics& kinematics, TermData* workspace,
                                const Eigen::Ref<const Eigen::VectorXd>& lambda,
                                Eigen::MatrixXd& H_tangent) const override;

 private:
  int relative_to_;
  Eigen::Vector3d p_target_;
  Eigen::Matrix3d R_target_;
  bool exact_orientation_;
  double orientation_tolerance_;
};

/// The registry entry of `frame_pose`. Fields: frame, point ([x, y, z] on the frame, m,
/// default origin), relative_to (frame or world, default world), position ([x, y, z], m,
/// required; in world or in relative_to), rpy_deg or quaternion_wxyz (target orientation,
/// default identity), position_tolerance (m, a number or [x, y, z] half-widths, >= 0,
/// default 0), orientation_tolerance_deg ([0, 180], default 0).
ConstraintType FramePoseConstraintType();

}  // namespace wbp
