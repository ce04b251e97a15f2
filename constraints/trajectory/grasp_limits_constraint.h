#pragma once
/// @file
/// `grasp_limits`: the force of a grasp is bounded in norm and its torque per axis of the
/// grasping frame (docs/trajectory.md, "Contacts"), at every knot where the contact has a
/// force block. Rows in N / W_g and N m / W_g (= m).

#include <Eigen/Core>

#include "constraints/constraint_registry.h"
#include "constraints/second_order_jet.h"

namespace wbp {

/// |F| <= F_max in the smooth form (|F|^2 - F_max^2) / (2 F_max W_g) <= 0 (locals [F]): it
/// reads (|F| - F_max) / W_g to first order near the bound (N / W_g), has the constant Hessian
/// I / (F_max W_g) and no kink at F = 0.
struct GraspForceRows {
  static constexpr int kMaxLocals = 3;
  double force_max = 1.0;
  double inv_weight = 1.0;
  template <typename T>
  void operator()(const T* y, T* out) const {
    const Vec3<T> F{y[0], y[1], y[2]};
    out[0] = (Dot(F, F) - force_max * force_max) * (0.5 * inv_weight / force_max);
  }
};

/// R_WF^T tau / W_g (3 rows, m; bounds +-tau_max / W_g): locals [R_WF e_x, R_WF e_y, R_WF e_z
/// (the frame's axes at the knot's posture), tau (N m, world)].
struct GraspTorqueRows {
  static constexpr int kMaxLocals = 12;
  double inv_weight = 1.0;
  template <typename T>
  void operator()(const T* y, T* out) const {
    const Vec3<T> tau{y[9], y[10], y[11]};
    for (int a = 0; a < 3; ++a) {
      out[a] = Dot(Vec3<T>{y[3 * a], y[3 * a + 1], y[3 * a + 2]}, tau) * inv_weight;
    }
  }
};

/// The registry entry of `grasp_limits`. Fields: contact, frame, force_max (N, > 0),
/// torque_max ([x, y, z], N m, >= 0, frame axes; used where the contact has a torque block).
ConstraintType GraspLimitsConstraintType();

}  // namespace wbp
