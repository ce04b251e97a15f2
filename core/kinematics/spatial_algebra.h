#pragma once
/// @file
/// Small inline helpers for Plücker spatial vectors in world axes, [angular (3); linear (3)]:
/// motion cross product (m1 x m2), force cross product (m x* f), the velocity of a point under
/// a twist, and skew matrices. Used by the kinematics algorithms and their derivatives.

#include <Eigen/Core>

namespace wbp {

/// [a]x: the matrix with [a]x b = a x b.
inline Eigen::Matrix3d Skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d m;
  m << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return m;
}

/// Motion cross product m1 x m2 = [w1 x w2; w1 x v2 + v1 x w2] (the Lie bracket of twists):
/// the rate of change of twist m2 when everything it is attached to moves with twist m1.
template <typename A, typename B>
inline Eigen::Matrix<double, 6, 1> MotionCross(const Eigen::MatrixBase<A>& m1,
                                               const Eigen::MatrixBase<B>& m2) {
  Eigen::Matrix<double, 6, 1> out;
  const Eigen::Vector3d w1 = m1.template head<3>();
  const Eigen::Vector3d v1 = m1.template tail<3>();
  const Eigen::Vector3d w2 = m2.template head<3>();
  const Eigen::Vector3d v2 = m2.template tail<3>();
  out.head<3>() = w1.cross(w2);
  out.tail<3>() = w1.cross(v2) + v1.cross(w2);
  return out;
}

/// Force cross product m x* f = [w x n + v x f; w x f] for force/momentum f = [n; f]: the rate of
/// change of a momentum attached to bodies that move with twist m.
template <typename A, typename B>
inline Eigen::Matrix<double, 6, 1> ForceCross(const Eigen::MatrixBase<A>& m,
                                              const Eigen::MatrixBase<B>& f) {
  Eigen::Matrix<double, 6, 1> out;
  const Eigen::Vector3d w = m.template head<3>();
  const Eigen::Vector3d v = m.template tail<3>();
  const Eigen::Vector3d n = f.template head<3>();
  const Eigen::Vector3d l = f.template tail<3>();
  out.head<3>() = w.cross(n) + v.cross(l);
  out.tail<3>() = w.cross(l);
  return out;
}

/// Velocity of the point at p (world) under twist m about the world origin: v + w x p.
template <typename A>
inline Eigen::Vector3d PointVelocity(const Eigen::MatrixBase<A>& m, const Eigen::Vector3d& p) {
  return m.template tail<3>() + m.template head<3>().cross(p);
}

}  // namespace wbp
