#pragma once
/// @file
/// The URDF roll-pitch-yaw convention: R = Rz(yaw) Ry(pitch) Rx(roll) (fixed axes x, y, z).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace wbp {

/// Rotation matrix R_PF of URDF angles rpy = (roll, pitch, yaw) in rad.
Eigen::Matrix3d RotationFromRpy(const Eigen::Vector3d& rpy);

/// Pose X_PF of a URDF origin: translation xyz (m) and rotation RotationFromRpy(rpy).
Eigen::Isometry3d PoseFromXyzRpy(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy);

}  // namespace wbp
