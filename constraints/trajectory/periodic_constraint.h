#pragma once
/// @file
/// `periodic`: the last knot of the span is the first one shifted by a stride, or its mirror
/// image (docs/trajectory.md, "Periodicity and mirror symmetry"): q through Difference (nv rows,
/// rad or m), v (nv rows), CoM r (m), r' (m/s) and L (kg m^2/s / W_g = m s); r and L not for a
/// mirror under which the model is not symmetric (MeasureMirrorSymmetryDefect).

#include <Eigen/Core>
#include <vector>

#include "constraints/constraint_registry.h"
#include "constraints/rotation_error.h"
#include "constraints/second_order_jet.h"

namespace wbp {

/// The floating base rows of Difference(P(q_first), q_last) (6 rows: rotation log in rad, base
/// axes of P(q_first); translation R_P^T (p_last - p_P) in m): locals [p (3), quaternion
/// (w, x, y, z) of q_first, p (3), quaternion of q_last]. P: p -> M p + stride and, for a
/// mirror (M = diag(1, -1, 1)), quaternion (w, x, y, z) -> (w, -x, y, -z). Quaternions are used
/// normalised (R = R(q) / |q|^2 written with the quadratic form: no square root).
struct PeriodicBaseRows {
  static constexpr int kMaxLocals = 14;
  static constexpr int kMaxRowCount = 6;
  Eigen::Vector3d stride = Eigen::Vector3d::Zero();
  bool mirror = false;

  template <typename T>
  static void Columns(const T* quat, Vec3<T> R[3]) {
    const T &w = quat[0], &x = quat[1], &y = quat[2], &z = quat[3];
    const T inv = T(1.0) / (w * w + x * x + y * y + z * z);
    R[0] = {(w * w + x * x - y * y - z * z) * inv, 2.0 * (x * y + w * z) * inv,
            2.0 * (x * z - w * y) * inv};
    R[1] = {2.0 * (x * y - w * z) * inv, (w * w - x * x + y * y - z * z) * inv,
            2.0 * (y * z + w * x) * inv};
    R[2] = {2.0 * (x * z + w * y) * inv, 2.0 * (y * z - w * x) * inv,
            (w * w - x * x - y * y + z * z) * inv};
  }

  template <typename T>
  void operator()(const T* y, T* out) const {
    const double s = mirror ? -1.0 : 1.0;
    const Vec3<T> p0{y[0] + stride.x(), s * y[1] + stride.y(), y[2] + stride.z()};
    const T q0[4] = {y[3], s * y[4], y[5], s * y[6]};
    const Vec3<T> p1{y[7], y[8], y[9]};
    Vec3<T> R0[3], R1[3];
    Columns(q0, R0);
    Columns(y + 10, R1);
    const Vec3<T> log = RotationLog(RelativeRotation(R0, R1));
    out[0] = log.x;
    out[1] = log.y;
    out[2] = log.z;
    const Vec3<T> d = p1 - p0;
    for (int a = 0; a < 3; ++a) out[3 + a] = Dot(R0[a], d);
  }
};

/// Rows relating one entry at the last knot to one at the first: locals [first_0, last_0,
/// first_1, last_1, ...], row r = scale_r (last_r - sign_r first_r - offset_r). Affine.
struct PeriodicPairRows {
  static constexpr int kMaxLocals = 32;
  std::vector<double> sign, offset, scale;
  template <typename T>
  void operator()(const T* y, T* out) const {
    for (size_t r = 0; r < sign.size(); ++r) {
      out[r] = (y[2 * r + 1] - sign[r] * y[2 * r] - offset[r]) * scale[r];
    }
  }
};

/// The registry entry of `periodic`. Fields: stride ([x, y, z], m, default 0), mirror
/// ({joints: [[a, b, sign], ...]}, optional: the sagittal mirror with joints a and b swapped,
/// sign +-1; unlisted joints map to themselves), knots/time (the first and last knot of the
/// span are related).
ConstraintType PeriodicConstraintType();

}  // namespace wbp
