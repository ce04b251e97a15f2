#pragma once
/// @file
/// The kinematic 3-vectors constraint rows are written in: a point fixed on a frame, a vector
/// fixed in a frame, the centre of mass. Each has a tangent Jacobian (core/kinematics) and a
/// weighted tangent Hessian (core/kinematics/second_order.h).

#include <Eigen/Core>

namespace wbp {

/// One kinematic 3-vector, world axes: p_WP = X_WF p_FP (m), u_W = R_WF u_F (free vector,
/// unit of u_F), or p_WCm (m).
struct KinematicInput {
  enum class Kind { kPoint, kFrameVector, kCenterOfMass };
  Kind kind = Kind::kPoint;
  int frame = -1;                                      ///< Unused for the CoM.
  Eigen::Vector3d vector_F = Eigen::Vector3d::Zero();  ///< p_FP or u_F.

  static KinematicInput Point(int frame, const Eigen::Vector3d& p_FP) {
    return {Kind::kPoint, frame, p_FP};
  }
  static KinematicInput FrameVector(int frame, const Eigen::Vector3d& u_F) {
    return {Kind::kFrameVector, frame, u_F};
  }
  static KinematicInput CenterOfMass() {
    return {Kind::kCenterOfMass, -1, Eigen::Vector3d::Zero()};
  }
};

}  // namespace wbp
