#include "core/kinematics/second_order.h"

#include <stdexcept>
#include <string>

#include "core/kinematics/spatial_algebra.h"

namespace wbp {

namespace {

void CheckHessianSize(const Model& model, const char* function, Eigen::Index rows,
                      Eigen::Index cols) {
  if (rows != model.nv || cols != model.nv) {
    throw std::invalid_argument(
        std::string(function) + ": H is " + std::to_string(rows) + " x " + std::to_string(cols) +
        ", expected nv x nv = " + std::to_string(model.nv) + " x " + std::to_string(model.nv));
  }
}

// Fills H(i, j) = H(j, i) for dof i and every dof j at or above it (same body or an ancestor):
// weights . (w_j x J_i), where J_i is the first-order column of the quantity (a point velocity
// or a CoM Jacobian column) and w_j the angular part of S_j. d/d delta_j of J_i is w_u x J_l
// for the upper dof u and the lower dof l of the pair, by the identity dS_l/dq_u = S_u x S_l
// and the Jacobi identity. Between the base's own rotation dofs the chart's curvature adds
// -1/2 J(e_a x e_b), which symmetrises the block to 1/2 (w_a x J_b + w_b x J_a); pairs with a
// base translation vanish.
template <typename Column>
void FillUpwardPairs(const Model& model, const KinematicsData& data, int i,
                     const Eigen::Vector3d& weights_W, const Column& J,
                     Eigen::Ref<Eigen::MatrixXd> H) {
  const int b_i = data.dof_body[i];
  const Body& body_i = model.bodies[b_i];
  const Eigen::Vector3d J_i = J(i);
  const Eigen::Vector3d w_i = data.S_W.col(i).head<3>();
  for (int b_j = b_i; b_j >= 0; b_j = model.bodies[b_j].parent) {
    const Body& body_j = model.bodies[b_j];
    for (int j = body_j.idx_v; j < body_j.idx_v + NumJointDofs(body_j); ++j) {
      if (b_j == b_i && j > i) continue;  // each same-body pair once
      const Eigen::Vector3d w_j = data.S_W.col(j).head<3>();
      double value = 0.0;
      if (body_i.joint_type == JointType::kFloating && b_j == b_i) {
        if (i - body_i.idx_v < 3 && j - body_i.idx_v < 3) {
          value = 0.5 * weights_W.dot(w_j.cross(J_i) + w_i.cross(J(j)));
        }
      } else {
        value = weights_W.dot(w_j.cross(J_i));
      }
      H(i, j) = value;
      H(j, i) = value;
    }
  }
}

}  // namespace

void PointPositionHessian(const Model& model, const KinematicsData& data, int frame_index,
                          const Eigen::Vector3d& p_FP, const Eigen::Vector3d& weights_W,
                          Eigen::Ref<Eigen::MatrixXd> H) {
  if (frame_index < 0 || frame_index >= model.num_frames()) {
    throw std::invalid_argument("PointPositionHessian: frame index " + std::to_string(frame_index) +
                                " out of range for model '" + model.name + "'");
  }
  CheckHessianSize(model, "PointPositionHessian", H.rows(), H.cols());
  H.setZero();
  const Eigen::Vector3d p_WP = data.X_WF[frame_index] * p_FP;
  const auto point_velocity = [&](int k) { return PointVelocity(data.S_W.col(k), p_WP); };
  for (int b = model.frames[frame_index].body; b >= 0; b = model.bodies[b].parent) {
    const Body& body = model.bodies[b];
    for (int i = body.idx_v; i < body.idx_v + NumJointDofs(body); ++i) {
      FillUpwardPairs(model, data, i, weights_W, point_velocity, H);
    }
  }
}

void CenterOfMassHessian(const Model& model, const KinematicsData& data,
                         const Eigen::Vector3d& weights_W, Eigen::Ref<Eigen::MatrixXd> H) {
  CheckHessianSize(model, "CenterOfMassHessian", H.rows(), H.cols());
  H.setZero();
  // The CoM Jacobian column of dof l is the mean velocity of l's subtree mass, which moves like
  // a point under every dof above l; pairs on different branches do not interact.
  const auto com_column = [&](int k) { return Eigen::Vector3d(data.J_com.col(k)); };
  for (int i = 0; i < model.nv; ++i) FillUpwardPairs(model, data, i, weights_W, com_column, H);
}

void CentroidalMomentumHessians(const Model& model, const KinematicsData& data,
                                const Vector6d& weights, Eigen::Ref<Eigen::MatrixXd> H_qq,
                                Eigen::Ref<Eigen::MatrixXd> H_qv) {
  CheckHessianSize(model, "CentroidalMomentumHessians (H_qq)", H_qq.rows(), H_qq.cols());
  CheckHessianSize(model, "CentroidalMomentumHessians (H_qv)", H_qv.rows(), H_qv.cols());
  const Eigen::Vector3d& c = data.p_WCm;
  const Eigen::Vector3d P = data.h.head<3>();
  const Eigen::Vector3d lambda_P = weights.head<3>();
  const Eigen::Vector3d lambda_L = weights.tail<3>();
  // lambda . [dP; dL_O - c x dP] = Lambda . dH_O with Lambda = [lambda_L; lambda_P + c x lambda_L].
  Vector6d Lambda;
  Lambda << lambda_L, lambda_P + c.cross(lambda_L);
  const auto parent_twist = [&](int body) {
    const int p = model.bodies[body].parent;
    return p >= 0 ? Vector6d(data.V_W.col(p)) : Vector6d::Zero();
  };
  // d/d delta_j of the CoM Jacobian column k (unsymmetrised): w_u x J_com,l for related dofs.
  const auto com_column_derivative = [&](int k, int j, bool j_at_or_above_k) {
    if (j_at_or_above_k) return Eigen::Vector3d(data.S_W.col(j).head<3>().cross(data.J_com.col(k)));
    return Eigen::Vector3d(data.S_W.col(k).head<3>().cross(data.J_com.col(j)));
  };
  const int base = model.floating_base ? model.bodies[0].idx_v : -1;
  for (int k = 0; k < model.nv; ++k) {
    const int d_k = data.dof_body[k];
    const auto S_k = data.S_W.col(k);
    const WorldInertia& I_k = data.subtree_inertia_W[d_k];
    const Vector6d dH_k = data.dmomentum_origin_dq.col(k);
    const Eigen::Vector3d dP_k = dH_k.tail<3>();
    const Eigen::Vector3d J_k = data.J_com.col(k);
    const Vector6d W_k = MotionCross(S_k, parent_twist(d_k));
    for (int j = 0; j < model.nv; ++j) {
      const int d_j = data.dof_body[j];
      const auto S_j = data.S_W.col(j);
      const bool j_above = data.is_ancestor_or_self[d_k][d_j];  // j at or above k
      const bool k_above = !j_above && data.is_ancestor_or_self[d_j][d_k];
      Vector6d ddH = Vector6d::Zero();  // d/d delta_j of dH_O/d delta_k
      Eigen::Vector3d dJ_k = Eigen::Vector3d::Zero();
      if (j_above) {
        // Everything in the formula of column k moves with S_j; only the parent twist of j's
        // body stays behind.
        const Vector6d U_j = MotionCross(S_j, parent_twist(d_j));
        ddH = ForceCross(S_j, dH_k) - ForceCross(S_k, I_k.Momentum(U_j)) +
              I_k.Momentum(MotionCross(S_k, U_j));
        dJ_k = com_column_derivative(k, j, true);
      } else if (k_above) {
        // Only the subtree of j moves: it changes the subtree momentum by dH_j and the
        // composite inertia by the transport of I_sub(j).
        const WorldInertia& I_j = data.subtree_inertia_W[d_j];
        ddH = ForceCross(S_k, data.dmomentum_origin_dq.col(j)) -
              ForceCross(S_j, I_j.Momentum(W_k)) + I_j.Momentum(MotionCross(S_j, W_k));
        dJ_k = com_column_derivative(k, j, false);
      }
      const Eigen::Vector3d J_j = data.J_com.col(j);
      const Eigen::Vector3d dP_j = data.dmomentum_origin_dq.col(j).tail<3>();
      double value =
          Lambda.dot(ddH) - lambda_L.dot(dJ_k.cross(P) + J_k.cross(dP_j) + J_j.cross(dP_k));
      // Chart curvature between base dofs: j a rotation a, k a rotation b (-1/2 g(e_a x e_b))
      // or a translation b (-g_translation(e_a x e_b)), with g = lambda . dh/dq.
      if (base >= 0 && d_k == 0 && d_j == 0 && j - base < 3) {
        const int a = j - base, b = (k - base) % 3;
        const bool k_rotation = k - base < 3;
        const Eigen::Vector3d e = Eigen::Vector3d::Unit(a).cross(Eigen::Vector3d::Unit(b));
        const int offset = base + (k_rotation ? 0 : 3);
        for (int m = 0; m < 3; ++m) {
          if (e[m] == 0.0) continue;
          const double g = weights.dot(data.dh_dq.col(offset + m));
          value -= (k_rotation ? 0.5 : 1.0) * e[m] * g;
        }
      }
      H_qq(k, j) = value;
    }
    // Mixed block: d/d delta_k of lambda . A_i.
    for (int i = 0; i < model.nv; ++i) {
      const int d_i = data.dof_body[i];
      const auto S_i = data.S_W.col(i);
      Vector6d dH = Vector6d::Zero();
      if (data.is_ancestor_or_self[d_i][d_k]) {  // k at or above i
        dH = ForceCross(S_k, data.subtree_inertia_W[d_i].Momentum(S_i));
      } else if (data.is_ancestor_or_self[d_k][d_i]) {  // i strictly above k
        dH = ForceCross(S_k, I_k.Momentum(S_i)) - I_k.Momentum(MotionCross(S_k, S_i));
      }
      const Eigen::Vector3d P_i = data.A.col(i).head<3>();
      H_qv(k, i) = Lambda.dot(dH) - lambda_L.dot(J_k.cross(P_i));
    }
  }
}

}  // namespace wbp
