#pragma once
/// @file
/// `orientation`: a frame's orientation is within an angle of a target orientation.

#include <Eigen/Core>
#include <memory>
#include <string>

#include "constraints/constraint_registry.h"
#include "constraints/posture_constraint.h"

namespace wbp {

/// The angle between frame F's orientation and a target T is at most `tolerance` (rad).
/// T is R_WT = R_target (world) or R_WT = R_WR R_target (relative to frame R). Rows in rad,
/// with unit slope at their bounds for every tolerance:
/// - tolerance > 0: one row, (sqrt(tol^2 + b^2) sqrt(angle^2 + b^2) - b^2) / tol <= tol, b = 3 tol
/// with the
///   angle of R_TF = R_WT' R_WF (angle^2 = |log R_TF|^2; ConeRow in rotation_error.h), which
///   equals the tolerance with unit slope where the angle does and is smooth at angle 0
///   ("<name>.cone");
/// - tolerance = 0: three rows, the rotation vector log(R_TF) = 0 (T axes, "<name>.log_R_TF[x]"),
///   well posed (full rank) at zero error, and not met by a half turn.
/// Value, Jacobian and Hessian come from one templated row function of the frame axes
/// (rotation_error.h, KinematicInput frame vectors).
class OrientationConstraint : public PostureConstraint {
 public:
  OrientationConstraint(std::string name, std::shared_ptr<const Model> model, int frame,
                        const Eigen::Matrix3d& R_target, int relative_to, double tolerance);

 protected:
  void EvaluateTangentIn(const PostureKinematics& kinematics, TermData* workspace,
                         Eigen::Ref<Eigen::VectorXd> g, Eigen::MatrixXd* J_tangent) const override;
  bool has_tangent_hessian() const override { return true; }
  void EvaluateTangentHessianIn(const PostureKinematics& kinematics, TermData* workspace,
                                const Eigen::Ref<const Eigen::VectorXd>& lambda,
                                Eigen::MatrixXd& H_tangent) const override;

 private:
  int frame_;
  Eigen::Matrix3d R_target_;
  int relative_to_;
  bool exact_;  // tolerance 0: three log rows
  double tolerance_;
};

/// The registry entry of `orientation`. Fields: frame, target orientation as rpy_deg
/// ([roll, pitch, yaw] in deg, URDF convention R = Rz Ry Rx) or quaternion_wxyz (4 numbers,
/// normalised; not both; default identity), relative_to (frame or world; default world),
/// tolerance_deg (required, [0, 180]).
ConstraintType OrientationConstraintType();

/// Reads the target rotation of an entry from `rpy_deg` or `quaternion_wxyz` (not both;
/// identity if neither). Shared by the orientation-type factories.
class SpecReader;
Eigen::Matrix3d ReadTargetRotation(SpecReader& reader);

}  // namespace wbp
