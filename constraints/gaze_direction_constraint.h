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
/// of the unit world direction d_W: g = a_W . d_W in [cos(half_angle), 1].
/// Derivative: dg = ((a_W x d_W) . J_wWF) v, J_wWF the world angular rows of F's Jacobian.
class GazeDirectionConstraint : public PostureConstraint {
 public:
  GazeDirectionConstraint(std::string name, std::shared_ptr<const Model> model, int frame,
                          const Eigen::Vector3d& axis_F, const Eigen::Vector3d& target_direction_W,
                          double half_angle);

 protected:
  void EvaluateTangent(const PostureKinematics& kinematics, Eigen::Ref<Eigen::VectorXd> g,
                       Eigen::MatrixXd* J_tangent) const override;

 private:
  int frame_;
  Eigen::Vector3d axis_F_;
  Eigen::Vector3d direction_W_;
  mutable Matrix6Xd J_F_;
};

/// The registry entry of `gaze_direction`. Fields: frame, axis ([x, y, z] in F, non-zero,
/// default [0, 0, 1]), target_direction ([x, y, z] in world, non-zero, required),
/// half_angle_deg (cone half-angle, [0, 180], required).
ConstraintType GazeDirectionConstraintType();

}  // namespace wbp
