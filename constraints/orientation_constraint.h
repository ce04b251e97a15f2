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
/// T is R_WT = R_target (world) or R_WT = R_WR R_target (relative to frame R). Smooth one-row
/// formulation: g = trace(R_WT^T R_WF) = 1 + 2 cos(angle) in [1 + 2 cos(tolerance), 3].
/// Derivative: with M = R_WF R_WT^T and c = (M23 - M32, M31 - M13, M12 - M21),
/// dg = c . (w_F - w_R) (world angular velocities; w_R = 0 for world). At angle 0 the gradient
/// vanishes (g is at its maximum): use a tolerance > 0 (e.g. 0.5 deg) for a well-posed problem.
class OrientationConstraint : public PostureConstraint {
 public:
  OrientationConstraint(std::string name, std::shared_ptr<const Model> model, int frame,
                        const Eigen::Matrix3d& R_target, int relative_to, double tolerance);

 protected:
  void EvaluateTangent(const PostureKinematics& kinematics, Eigen::Ref<Eigen::VectorXd> g,
                       Eigen::MatrixXd* J_tangent) const override;

 private:
  int frame_;
  Eigen::Matrix3d R_target_;
  int relative_to_;
  mutable Matrix6Xd J_F_;
  mutable Matrix6Xd J_R_;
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
