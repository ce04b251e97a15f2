#pragma once
/// @file
/// Small rotation helpers shared by the orientation-type constraints.

#include <Eigen/Core>

namespace wbp {

/// [a]x: the cross-product matrix, [a]x b = a x b.
inline Eigen::Matrix3d CrossMatrix(const Eigen::Vector3d& a) {
  Eigen::Matrix3d S;
  S << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return S;
}

/// The gradient c of trace([w]x M) = c . w, i.e. c = (M23 - M32, M31 - M13, M12 - M21).
inline Eigen::Vector3d TraceCrossGradient(const Eigen::Matrix3d& M) {
  return {M(1, 2) - M(2, 1), M(2, 0) - M(0, 2), M(0, 1) - M(1, 0)};
}

}  // namespace wbp
