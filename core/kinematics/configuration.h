#pragma once
/// @file
/// Operations on configurations: integration q (+) v dt, difference q1 (-) q0, their Jacobians,
/// and the maps between the configuration tangent (size nv) and raw q coordinates (size nq).
/// Floating base: p+ = p + R_WB v_B dt, R+ = R_WB exp([w_B] dt) (quaternion exponential map).

#include <Eigen/Core>

#include "core/model/model.h"

namespace wbp {

/// q_out = q (+) v dt. @pre sizes nq, nv, nq. q_out may alias q.
void Integrate(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
               const Eigen::Ref<const Eigen::VectorXd>& v, double dt,
               Eigen::Ref<Eigen::VectorXd> q_out);

/// v_out = q1 (-) q0: the velocity that takes q0 to q1 in unit time, q0 (+) v_out = q1.
void Difference(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q0,
                const Eigen::Ref<const Eigen::VectorXd>& q1, Eigen::Ref<Eigen::VectorXd> v_out);

/// Tangent Jacobians of q+ = q (+) v dt (nv x nv each): d q+ / d q (tangent to tangent) and
/// d q+ / d v (tangent per unit v).
void IntegrateJacobians(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                        const Eigen::Ref<const Eigen::VectorXd>& v, double dt,
                        Eigen::Ref<Eigen::MatrixXd> J_q, Eigen::Ref<Eigen::MatrixXd> J_v);

/// Tangent Jacobians of d = q1 (-) q0 (nv x nv each) with respect to q0 and q1.
void DifferenceJacobians(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q0,
                         const Eigen::Ref<const Eigen::VectorXd>& q1,
                         Eigen::Ref<Eigen::MatrixXd> J_q0, Eigen::Ref<Eigen::MatrixXd> J_q1);

/// G (nv x nq): the tangent change per raw change of q, delta = G dq, for functions that
/// normalise the quaternion (as ForwardKinematics does). A tangent derivative D (m x nv)
/// becomes the raw derivative D * G (m x nq). Non-zero only on the diagonal blocks.
void ConfigurationTangentMap(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                             Eigen::Ref<Eigen::MatrixXd> G);

/// Random configuration with joints uniform within their limits (or [-pi, pi] where
/// unbounded), base position uniform in [-1, 1]^3 and a uniformly random unit quaternion.
Eigen::VectorXd RandomConfiguration(const Model& model, unsigned seed);

}  // namespace wbp
