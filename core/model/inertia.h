#pragma once
/// @file
/// Operations on body mass properties (BodyInertia of core/model/model.h): expressing a link's
/// inertia in a body frame, combining two inertias (parallel-axis theorem) and classifying
/// inertias that are physically impossible or degenerate.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

#include "core/model/model.h"

namespace wbp {

/// The inertia of a link whose frame L sits at X_BL in body frame B, expressed in B:
/// centre of mass X_BL p_LLcm, rotational inertia R_BL I_Lcm R_BL^T (still about the CoM).
BodyInertia TransformInertia(const BodyInertia& inertia_L, const Eigen::Isometry3d& X_BL);

/// Mass properties of the union of two rigid parts, both expressed in the same frame B: masses
/// add, the CoM is the mass-weighted mean, and each part's inertia is moved to the common CoM by
/// the parallel-axis theorem. Two massless parts give CoM 0 and the sum of the inertias.
BodyInertia CombineInertias(const BodyInertia& a, const BodyInertia& b);

/// What is wrong with a rotational inertia I (kg m^2), if anything.
enum class InertiaProblem {
  kNone,
  kNegativeEigenvalue,  ///< Not positive semi-definite beyond round-off: physically impossible.
  kZeroEigenvalue,      ///< Singular (a line or point mass): degenerate but common.
  kTriangleInequality,  ///< Principal moments violate I1 + I2 >= I3: degenerate but common.
};

/// Classifies I (its symmetric part). A principal moment within `round_off` (kg m^2, >= 0) of
/// zero counts as zero, as does one within 1e-9 (1e-6 for a negative one) of the largest moment;
/// an inertia whose moments are all zero in that sense is kNone (a massless or point-like link).
InertiaProblem ClassifyRotationalInertia(const Eigen::Matrix3d& I, double round_off = 0.0);

/// The principal moments of I (ascending), for messages.
Eigen::Vector3d PrincipalMoments(const Eigen::Matrix3d& I);

}  // namespace wbp
