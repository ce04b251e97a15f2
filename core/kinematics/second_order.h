#pragma once
/// @file
/// Second-order kinematics for exact Lagrangian Hessians. Derivatives are taken in the local
/// tangent chart q (+) delta at delta = 0 (the same (+) as Integrate, dt = 1), so the results are
/// symmetric Hessians in delta, ready for an NLP whose step is a tangent vector. They are built
/// from the world-frame axes S_W and the identity dS_i/dq_j = S_j x S_i (docs/kinematics.md).

#include <Eigen/Core>

#include "core/kinematics/kinematics_data.h"
#include "core/model/model.h"

namespace wbp {

/// H = sum_c weights_W[c] d^2 p_WP[c] / d delta^2 (nv x nv, symmetric, m per unit delta^2),
/// the weighted Hessian of the world position of point P (fixed on frame F at p_FP, m) with
/// respect to the tangent delta of q (+) delta at delta = 0. `weights_W` are, e.g., Lagrange
/// multipliers of a position constraint; choose a unit vector for one coordinate's Hessian.
/// Costs O(depth^2) after an O(nv^2) zero fill. @pre ForwardKinematics was called.
/// @throws std::invalid_argument if H is not nv x nv or the frame index is out of range.
void PointPositionHessian(const Model& model, const KinematicsData& data, int frame_index,
                          const Eigen::Vector3d& p_FP, const Eigen::Vector3d& weights_W,
                          Eigen::Ref<Eigen::MatrixXd> H);

/// H = sum_c weights_W[c] d^2 u_W[c] / d delta^2 (nv x nv, symmetric), the weighted Hessian of
/// the free vector u_W = R_WF u_F fixed in frame F (a direction, e.g. a gaze axis or a column of
/// R_WF) with respect to the tangent delta of q (+) delta at delta = 0. Orientation residuals
/// built from R_WF (dot products of axes, trace forms) get their Hessians from it. O(depth^2)
/// after an O(nv^2) zero fill. @pre ForwardKinematics was called.
/// @throws std::invalid_argument if H is not nv x nv or the frame index is out of range.
void FrameVectorHessian(const Model& model, const KinematicsData& data, int frame_index,
                        const Eigen::Vector3d& u_F, const Eigen::Vector3d& weights_W,
                        Eigen::Ref<Eigen::MatrixXd> H);

/// H = sum_c weights_W[c] d^2 p_WCm[c] / d delta^2 (nv x nv, symmetric), the weighted Hessian of
/// the centre of mass (world, m) with respect to the tangent delta of q (+) delta at delta = 0.
/// O(nv * depth) after an O(nv^2) zero fill. @pre CenterOfMass (or CentroidalMomentumMatrix) was
/// called after ForwardKinematics. @throws std::invalid_argument if H is not nv x nv.
void CenterOfMassHessian(const Model& model, const KinematicsData& data,
                         const Eigen::Vector3d& weights_W, Eigen::Ref<Eigen::MatrixXd> H);

/// Second derivatives of lambda . h, for h = A(q) v (centroidal momentum [linear; angular about
/// the CoM], world axes) and weights `weights` (6, e.g. the multipliers of a momentum
/// constraint), in the tangent chart q (+) delta at delta = 0:
/// H_qq (nv x nv, symmetric) = d^2 (lambda . h) / d delta^2, and
/// H_qv (nv x nv) with H_qv(k, i) = d^2 (lambda . h) / d delta_k d v_i (the v-v block is zero,
/// h being linear in v). O(nv^2); uses data.second_order_workspace. @pre
/// CentroidalMomentumDerivatives(model, data, v) was called with the same v.
/// @throws std::invalid_argument if an output is not nv x nv.
void CentroidalMomentumHessians(const Model& model, KinematicsData& data, const Vector6d& weights,
                                Eigen::Ref<Eigen::MatrixXd> H_qq, Eigen::Ref<Eigen::MatrixXd> H_qv);

}  // namespace wbp
