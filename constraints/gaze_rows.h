#pragma once
/// @file
/// The rows of the gaze constraints, in rad, templated on the scalar (double, Jet1, Jet2).

#include <Eigen/Core>
#include <cmath>

#include "constraints/second_order_jet.h"

namespace wbp {

/// The squared angle (rad^2) between the axis a and the direction d (neither need be unit),
/// from angle = atan2(|a x d|, a . d) as (angle / |a x d|)^2 |a x d|^2, with angle / |a x d|
/// evaluated by its series near the axis: smooth there (no kink). Opposite directions read pi^2
/// (derivatives 0: not differentiable there).
template <typename T>
T GazeAngleSquared(const Vec3<T>& a, const Vec3<T>& d) {
  const Vec3<T> n = Cross(a, d);
  const T s2 = Dot(n, n);
  const T c = Dot(a, d);
  const double cv = ValueOf(c);
  if (cv > 0.0 && ValueOf(s2) < 1e-8 * cv * cv) {
    const T x2 = s2 / (c * c);
    const T k = (1.0 - x2 * (1.0 / 3.0 - x2 * (1.0 / 5.0 - x2 * (1.0 / 7.0)))) / c;
    return k * k * s2;
  }
  if (!(ValueOf(s2) > 0.0)) return T(cv > 0.0 ? 0.0 : M_PI * M_PI);
  const T s = Sqrt(s2);
  const T angle = Atan2(s, c);
  return angle * angle;
}

/// The two off-axis angles (rad) of d seen from a frame with axis a and unit normals b1, b2
/// (an orthonormal triad): atan2(b_i . d, a . d). Both are 0 exactly when d points along +a
/// (a half turn gives pi), smooth there with unit slope: the rows of a zero-angle cone.
template <typename T>
void GazeOffAxisAngles(const Vec3<T>& a, const Vec3<T>& b1, const Vec3<T>& b2, const Vec3<T>& d,
                       T* out) {
  const T along = Dot(a, d);
  out[0] = Atan2(Dot(b1, d), along);
  out[1] = Atan2(Dot(b2, d), along);
}

/// Two unit vectors completing the unit `axis` to a right-handed orthonormal triad.
inline void OrthonormalComplement(const Eigen::Vector3d& axis, Eigen::Vector3d* b1,
                                  Eigen::Vector3d* b2) {
  const Eigen::Vector3d seed =
      std::abs(axis.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  *b1 = axis.cross(seed).normalized();
  *b2 = axis.cross(*b1);
}

}  // namespace wbp
