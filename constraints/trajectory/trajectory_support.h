#pragma once
/// @file
/// Helpers shared by the trajectory constraint types (docs/trajectory.md): the weight W_g that
/// scales force and momentum rows, checked access to a knot's blocks by role, per-knot entry
/// names, and the conversion of tangent derivatives of q to raw-q derivatives (the tangent map
/// G of PostureKinematics plus the curvature of the quaternion chart), with caller-provided
/// workspaces.

#include <Eigen/Core>
#include <string>

#include "constraints/constraint_registry.h"
#include "constraints/spec_reader.h"
#include "core/model/model.h"

namespace wbp {

/// W_g = m |g| (N): the divisor of every force / momentum row. @throws std::invalid_argument
/// (naming `owner`) if it is not positive.
double TrajectoryWeight(const Model& model, const std::string& owner);

/// The block of `role` at `knot`. @throws SpecError (from `reader`) saying that the type needs
/// the trajectory blocks (constraints/trajectory/trajectory_knots.h) if the knot has none.
BlockId TrajectoryBlock(const SpecReader& reader, const Knot& knot, const std::string& role);

/// "<entry>@<knot>": the name of an entry's constraint block at one knot.
std::string KnotEntryName(const std::string& entry_name, int knot_index);

/// J_raw = J_tangent G (rows x nq): raw-q Jacobian of rows whose tangent Jacobian (rows x nv)
/// is given, G the PostureKinematics tangent map (nv x nq). Allocation-free.
void TangentToRawJacobian(const Eigen::MatrixXd& J_tangent, const Eigen::MatrixXd& G,
                          Eigen::Ref<Eigen::MatrixXd> J_raw);

/// The raw-q Hessian (nq x nq, full symmetric) of F(q) = f(q (+) delta(q)) from the tangent
/// Hessian H_tangent (nv x nv) and tangent gradient of f at the raw q: G' H G plus, on the
/// quaternion block of a floating base, -(a r_hat' + r_hat a') / |r| with a = G_w' g_w (see
/// constraints/tangent_hessian_map.h for the derivation). `HG` is an nv x nq workspace.
/// Allocation-free.
void TangentToRawHessian(const Model& model, const Eigen::MatrixXd& H_tangent,
                         const Eigen::VectorXd& gradient_tangent,
                         const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::MatrixXd& G,
                         Eigen::MatrixXd& HG, Eigen::Ref<Eigen::MatrixXd> H_raw);

}  // namespace wbp
