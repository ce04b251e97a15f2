#pragma once
/// @file
/// Test models built programmatically (no URDF), and finite-difference helpers that perturb the
/// configuration on the manifold, q (+) e_i t, for the kinematics tests.

#include <Eigen/Core>
#include <functional>

#include "core/model/model.h"

namespace wbp::testing {

/// A floating base and 8 jointed bodies in two branches (one branching again), revolute and
/// prismatic joints with tilted axes, non-trivial offsets and full inertias, plus a user frame
/// "tool" on body "hand_b". nq = 15, nv = 14.
Model MakeFloatingTree();

/// A fixed-base chain: a welded root with mass (left out of mass and momentum) and five moving
/// bodies (four revolute about +z, -y and tilted axes, one prismatic), plus a user frame
/// "flange". nq = nv = 5.
Model MakeFixedChain();

/// Central finite difference of f along the configuration tangent:
/// column i = (f(q (+) e_i h) - f(q (+) -e_i h)) / 2h. f returns a vector of fixed size m.
Eigen::MatrixXd TangentFiniteDifference(
    const Model& model, const Eigen::VectorXd& q,
    const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& f, double h = 1e-6);

/// Largest |a - b| relative to max(1, |b|max).
double RelativeError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b);

/// A random velocity vector with entries uniform in [-1, 1].
Eigen::VectorXd RandomVelocity(const Model& model, unsigned seed);

}  // namespace wbp::testing
