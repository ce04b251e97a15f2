#pragma once
/// @file
/// Kinematics algorithms on a `Model`, writing into a `KinematicsData`. Free functions in the
/// style `Algorithm(model, data, q, ...)`; none allocates. q and v follow the conventions of
/// core/model/model.h. Derivatives "with respect to q" are taken along the configuration
/// tangent: column i is d f(q (+) e_i t)/dt at t = 0, with the same (+) as Integrate, so they
/// equal velocity Jacobians. `ConfigurationTangentMap` turns them into derivatives with respect
/// to the raw coordinates of q (including the 4 quaternion coefficients).
///
/// Design for second order: all derivatives come from the world-frame joint axes S_W and the
/// identity dS_i/dq_j = S_j x S_i (j an ancestor dof of i, or any pair of floating-base dofs);
/// second-order terms of FK, CoM and A(q) v are built from the same identity: see
/// core/kinematics/second_order.h and docs/kinematics.md.

#include <Eigen/Core>

#include "core/kinematics/kinematics_data.h"
#include "core/model/model.h"

namespace wbp {

/// Fills X_WB (body poses) and S_W for configuration q (size nq; the base quaternion is
/// normalised internally, so results depend on q only through q/|q| for the quaternion). Frames
/// are not placed here: read a frame's pose with `FramePose`, so a problem pays only for the
/// frames it reads. @throws std::invalid_argument if q.size() != model.nq or `data` was built
/// for another model.
void ForwardKinematics(const Model& model, KinematicsData& data,
                       const Eigen::Ref<const Eigen::VectorXd>& q);

/// Pose X_WF of frame F in world (translation in m, world axes), X_WB of the frame's body times
/// the model's X_BF, computed from the body poses on each call (a few ns), so it is never stale.
/// @pre ForwardKinematics was called for the current q. @throws std::invalid_argument if the
/// frame index is out of range. Inline: callers that read many frames pay no call overhead.
inline Eigen::Isometry3d FramePose(const Model& model, const KinematicsData& data, int frame_index);

/// Which axes a frame Jacobian is expressed in.
enum class JacobianFrame {
  kWorld,  ///< World axes, linear part = velocity of the frame origin.
  kLocal,  ///< Frame F's own axes, linear part = velocity of the frame origin.
};

/// Jacobian of frame F (6 x nv, rows [angular; linear]) such that [w; v] = J v, where w is F's
/// angular velocity and v its origin's velocity, both in the axes of `frame`.
/// @pre ForwardKinematics was called. @throws std::invalid_argument if J is not 6 x nv or the
/// frame index is out of range.
void FrameJacobian(const Model& model, const KinematicsData& data, int frame_index,
                   JacobianFrame frame, Eigen::Ref<Matrix6Xd> J);

/// Jacobian (3 x nv) of the world position of point P, fixed on frame F at p_FP (m).
/// @pre ForwardKinematics was called. @throws std::invalid_argument if J is not 3 x nv or the
/// frame index is out of range.
void PointJacobian(const Model& model, const KinematicsData& data, int frame_index,
                   const Eigen::Vector3d& p_FP, Eigen::Ref<Eigen::Matrix3Xd> J);

/// Fills p_WCm (m, world), J_com (3 x nv) and the per-body CoMs and subtree masses/moments.
/// A welded fixed-base root is left out. @pre ForwardKinematics was called.
void CenterOfMass(const Model& model, KinematicsData& data);

/// Fills A (centroidal momentum matrix, Orin et al.; rows [linear; angular about the CoM], world
/// axes), p_WCm, J_com, the body and subtree inertias and subtree masses.
/// @pre ForwardKinematics was called.
void CentroidalMomentumMatrix(const Model& model, KinematicsData& data);

/// Fills everything CentroidalMomentumMatrix fills, plus the body twists V_W, subtree momenta,
/// h = A(q) v, dh_dq (exact, analytic, along the tangent, v fixed) and dmomentum_origin_dq.
/// O(n). @pre ForwardKinematics was called. @throws std::invalid_argument if v.size() != nv.
void CentroidalMomentumDerivatives(const Model& model, KinematicsData& data,
                                   const Eigen::Ref<const Eigen::VectorXd>& v);

namespace internal {
/// Throws the std::invalid_argument of an out-of-range frame index (kept out of line).
[[noreturn]] void ThrowFrameOutOfRange(const Model& model, int frame_index, const char* algorithm);
}  // namespace internal

inline Eigen::Isometry3d FramePose(const Model& model, const KinematicsData& data,
                                   int frame_index) {
  if (static_cast<unsigned>(frame_index) >= static_cast<unsigned>(model.num_frames())) {
    internal::ThrowFrameOutOfRange(model, frame_index, "FramePose");
  }
  const Frame& frame = model.frames[frame_index];
  const Eigen::Isometry3d& X_WB = data.X_WB[frame.body];
  if (frame.kind == Frame::Kind::kBody) return X_WB;  // X_BF is the identity
  // The 4 x 4 product (vectorised by Eigen): both last rows are exactly [0 0 0 1], so the
  // result's is too, and its blocks are R_WB R_BF and R_WB p_BF + p_WB.
  Eigen::Isometry3d X_WF;
  X_WF.matrix().noalias() = X_WB.matrix() * frame.X_BF.matrix();
  return X_WF;
}

}  // namespace wbp
