#pragma once
/// @file
/// The sagittal mirror of a floating-base model's states, and how far a model is from being
/// symmetric under it (docs/trajectory.md "Periodicity and mirror symmetry"). The mirror M
/// reflects the world through its x-z plane and swaps left and right joints: base position
/// (x, y, z) -> (x, -y, z), quaternion (w, x, y, z) -> (w, -x, y, -z), base velocity in body
/// axes (w_x, w_y, w_z, v_x, v_y, v_z) -> (-w_x, w_y, -w_z, v_x, -v_y, v_z), joint b ->
/// sign_b * joint partner(b). A symmetric model has com(M q) = M com(q) and
/// L(M q, M v) = (-L_x, L_y, -L_z) for every state; a URDF whose left and right links differ
/// (inertial origins or inertias not mirror images) does not.

#include <Eigen/Core>
#include <map>
#include <utility>

#include "core/model/model.h"

namespace wbp {

/// The joint map of a sagittal mirror: for a body index b with a coordinate joint, the body
/// whose coordinate b takes and the sign (+1 or -1). Bodies not listed take their own
/// coordinate with sign +1.
struct SagittalMirror {
  std::map<int, std::pair<int, double>> partner;
};

/// q_out = M(q), v_out = M(v) (sizes nq and nv; q_out, v_out must not alias q, v).
/// @pre model.floating_base, with the floating base as body 0.
void MirrorState(const Model& model, const SagittalMirror& mirror, const Eigen::VectorXd& q,
                 const Eigen::VectorXd& v, Eigen::VectorXd* q_out, Eigen::VectorXd* v_out);

/// The largest differences, over a fixed set of states (q, v) spread over the joint ranges,
/// between the mirrored states' centre of mass and centroidal angular momentum and the mirror
/// images of the originals'.
struct MirrorSymmetryDefect {
  double com = 0.0;                     ///< |com(M q) - M com(q)|_inf (m).
  double angular_momentum = 0.0;        ///< |L(M q, M v) - M_L L(q, v)|_inf (kg m^2/s).
  double angular_momentum_scale = 0.0;  ///< The largest |L(q, v)|_inf of the states (kg m^2/s).

  /// Rounding only: com <= 1e-9 m and angular_momentum <= 1e-9 angular_momentum_scale.
  bool symmetric() const;
};

/// Measures the defect at 4 deterministic states (joints within their limits, or within
/// [-1, 1] rad or m where unbounded; velocities within [-1, 1]). Allocates: call it when a
/// problem is built, not while it is solved. @pre model.floating_base.
MirrorSymmetryDefect MeasureMirrorSymmetryDefect(const Model& model, const SagittalMirror& mirror);

}  // namespace wbp
