#include "core/kinematics/second_order.h"

#include <stdexcept>
#include <string>

#include "core/kinematics/kinematics.h"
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
// base translation vanish. i and j are dofs (columns of S_W). With mimic joints a pair's value
// is added to the coordinates that drive the two dofs, times both factors (the Hessian in
// coordinates is E^T H E for the linear map E from coordinates to dofs), so H must be zero.
template <typename Column>
void FillUpwardPairs(const Model& model, const KinematicsData& data, int i,
                     const Eigen::Vector3d& weights_W, const Column& J,
                     Eigen::Ref<Eigen::MatrixXd> H) {
  const int b_i = data.dof_body[i];
  const Body& body_i = model.bodies[b_i];
  const Eigen::Vector3d J_i = J(i);
  const Eigen::Vector3d w_i = data.S_W.col(i).head<3>();
  const bool mimic = data.num_dofs > model.nv;
  for (int b_j = b_i; b_j >= 0; b_j = model.bodies[b_j].parent) {
    for (int j = data.body_dof_begin[b_j]; j < data.body_dof_end[b_j]; ++j) {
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
      if (!mimic) {
        H(i, j) = value;
        H(j, i) = value;
        continue;
      }
      const int k_i = data.dof_coordinate[i], k_j = data.dof_coordinate[j];
      const double scaled = data.dof_scale[i] * data.dof_scale[j] * value;
      H(k_i, k_j) += scaled;
      if (i != j) H(k_j, k_i) += scaled;
    }
  }
}

// The CoM Jacobian column of dof i alone (3, m per unit dof rate): the mean velocity of the
// mass of dof i's subtree moving with S_i, (m_sub v + w x c_sub) / M. Equal to J_com.col(i)
// for a coordinate that no mimic joint follows.
Eigen::Vector3d DofComColumn(const KinematicsData& data, int i) {
  const double total = data.subtree_mass.size() ? data.subtree_mass[0] : 0.0;
  if (!(total > 0.0)) return Eigen::Vector3d::Zero();
  const int d = data.dof_body[i];
  const auto S = data.S_W.col(i);
  return (data.subtree_mass[d] * S.tail<3>() +
          S.head<3>().cross(data.subtree_first_moment_W.col(d))) /
         total;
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
  const Eigen::Vector3d p_WP = FramePose(model, data, frame_index) * p_FP;
  const auto point_velocity = [&](int k) { return PointVelocity(data.S_W.col(k), p_WP); };
  for (int b = model.frames[frame_index].body; b >= 0; b = model.bodies[b].parent) {
    for (int i = data.body_dof_begin[b]; i < data.body_dof_end[b]; ++i) {
      FillUpwardPairs(model, data, i, weights_W, point_velocity, H);
    }
  }
}

void FrameVectorHessian(const Model& model, const KinematicsData& data, int frame_index,
                        const Eigen::Vector3d& u_F, const Eigen::Vector3d& weights_W,
                        Eigen::Ref<Eigen::MatrixXd> H) {
  if (frame_index < 0 || frame_index >= model.num_frames()) {
    throw std::invalid_argument("FrameVectorHessian: frame index " + std::to_string(frame_index) +
                                " out of range for model '" + model.name + "'");
  }
  CheckHessianSize(model, "FrameVectorHessian", H.rows(), H.cols());
  H.setZero();
  // A free vector turns with every dof above it, J_k = w_k x u_W, and its column derivatives
  // follow the same w_u x J_l rule as a point's (translations leave it unchanged).
  const Eigen::Vector3d u_W = FramePose(model, data, frame_index).linear() * u_F;
  const auto turning_rate = [&](int k) {
    return Eigen::Vector3d(data.S_W.col(k).head<3>().cross(u_W));
  };
  for (int b = model.frames[frame_index].body; b >= 0; b = model.bodies[b].parent) {
    for (int i = data.body_dof_begin[b]; i < data.body_dof_end[b]; ++i) {
      FillUpwardPairs(model, data, i, weights_W, turning_rate, H);
    }
  }
}

void CenterOfMassHessian(const Model& model, const KinematicsData& data,
                         const Eigen::Vector3d& weights_W, Eigen::Ref<Eigen::MatrixXd> H) {
  CheckHessianSize(model, "CenterOfMassHessian", H.rows(), H.cols());
  H.setZero();
  // The CoM Jacobian column of dof l is the mean velocity of l's subtree mass, which moves like
  // a point under every dof above l; pairs on different branches do not interact.
  // With mimic joints J_com's columns are sums over dofs: use each dof's own column.
  const bool mimic = data.num_dofs > model.nv;
  const auto com_column = [&](int k) {
    return mimic ? DofComColumn(data, k) : Eigen::Vector3d(data.J_com.col(k));
  };
  for (int i = 0; i < data.num_dofs; ++i) {
    FillUpwardPairs(model, data, i, weights_W, com_column, H);
  }
}

void CentroidalMomentumHessians(const Model& model, KinematicsData& data, const Vector6d& weights,
                                Eigen::Ref<Eigen::MatrixXd> H_qq,
                                Eigen::Ref<Eigen::MatrixXd> H_qv) {
  CheckHessianSize(model, "CentroidalMomentumHessians (H_qq)", H_qq.rows(), H_qq.cols());
  CheckHessianSize(model, "CentroidalMomentumHessians (H_qv)", H_qv.rows(), H_qv.cols());
  const Eigen::Vector3d& c = data.p_WCm;
  const Eigen::Vector3d P = data.h.head<3>();
  const Eigen::Vector3d lambda_L = weights.tail<3>();
  // lambda . [dP; dL_O - c x dP] = Lambda . dH_O with Lambda = [lambda_L; lambda_P + c x lambda_L].
  Vector6d Lambda;
  Lambda << lambda_L, weights.head<3>() + c.cross(lambda_L);
  const Eigen::Vector3d r = P.cross(lambda_L);
  // Every pair term is a dot product of per-dof vectors, by Lambda . (m x* f) = -(m x Lambda) . f
  // and f . (m x u) = -(m x* f) . u (docs/kinematics.md):
  //   a_m = S_m x Lambda, g_m = I_m a_m - S_m x* (I_m Lambda) (I_m = composite inertia of m's
  //   subtree), u_m = S_m x V_parent(m), F_m = I_m S_m, n_m = lambda_L x J_com,m,
  //   t_m = J_com,m x (P x lambda_L).
  auto& work = data.second_order_workspace;
  auto a = work.middleRows<6>(0);
  auto g = work.middleRows<6>(6);
  auto u = work.middleRows<6>(12);
  auto F = work.middleRows<6>(18);
  auto n = work.middleRows<3>(24);
  auto t = work.middleRows<3>(27);
  // Per-dof vectors are of one dof alone (a mimic joint's own motion); with mimic joints the
  // pair values are added to the driving coordinates times both factors, as in FillUpwardPairs.
  const bool mimic = data.num_dofs > model.nv;
  for (int m = 0; m < data.num_dofs; ++m) {
    const int d = data.dof_body[m];
    const int parent = model.bodies[d].parent;
    const auto S = data.S_W.col(m);
    const WorldInertia& I = data.subtree_inertia_W[d];
    const Vector6d a_m = MotionCross(S, Lambda);
    a.col(m) = a_m;
    g.col(m) = I.Momentum(a_m) - ForceCross(S, I.Momentum(Lambda));
    if (parent >= 0) {
      u.col(m) = MotionCross(S, data.V_W.col(parent));
    } else {
      u.col(m).setZero();
    }
    F.col(m) = I.Momentum(S);
    const Eigen::Vector3d J = mimic ? DofComColumn(data, m) : Eigen::Vector3d(data.J_com.col(m));
    n.col(m) = lambda_L.cross(J);
    t.col(m) = J.cross(r);
  }
  const int base = model.floating_base ? model.bodies[0].idx_v : -1;
  if (mimic) {
    H_qq.setZero();
    H_qv.setZero();
  }
  for (int k = 0; k < data.num_dofs; ++k) {
    const int d_k = data.dof_body[k];
    const auto dH_k = data.dmomentum_origin_dq.col(k);
    const auto dP_k = dH_k.tail<3>();
    for (int j = 0; j <= k; ++j) {  // H_qq is symmetric: fill (k, j) and (j, k)
      const int d_j = data.dof_body[j];
      const auto dH_j = data.dmomentum_origin_dq.col(j);
      // d/d delta_j of lambda . dh/d delta_k: the momentum part, then the CoM shift
      // -lambda_L . (dJ_com,k x P + J_com,k x dP_j + J_com,j x dP_k).
      double value = -n.col(k).dot(dH_j.tail<3>()) - n.col(j).dot(dP_k);
      if (data.is_ancestor_or_self[d_k][d_j]) {  // j at or above k
        value +=
            -a.col(j).dot(dH_k) + g.col(k).dot(u.col(j)) - data.S_W.col(j).head<3>().dot(t.col(k));
      } else if (data.is_ancestor_or_self[d_j][d_k]) {  // k strictly above j
        value +=
            -a.col(k).dot(dH_j) + g.col(j).dot(u.col(k)) - data.S_W.col(k).head<3>().dot(t.col(j));
      }
      // Chart curvature between base dofs: j a rotation a, k a rotation b (-1/2 g(e_a x e_b))
      // or a translation b (-g_translation(e_a x e_b)), with g = lambda . dh/dq.
      if (base >= 0 && d_k == 0 && d_j == 0 && j - base < 3) {
        const int axis_a = j - base, axis_b = (k - base) % 3;
        if (axis_a != axis_b) {
          const bool k_rotation = k - base < 3;
          const int axis_c = 3 - axis_a - axis_b;
          const double sign = (axis_b - axis_a + 3) % 3 == 1 ? 1.0 : -1.0;  // e_a x e_b = +-e_c
          const int offset = base + (k_rotation ? 0 : 3);
          value -= (k_rotation ? 0.5 : 1.0) * sign * weights.dot(data.dh_dq.col(offset + axis_c));
        }
      }
      if (!mimic) {
        H_qq(k, j) = value;
        H_qq(j, k) = value;
      } else {
        const double scaled = data.dof_scale[k] * data.dof_scale[j] * value;
        H_qq(data.dof_coordinate[k], data.dof_coordinate[j]) += scaled;
        if (j != k) H_qq(data.dof_coordinate[j], data.dof_coordinate[k]) += scaled;
      }
    }
    // Mixed block: d/d delta_k of lambda . A_i (A_i's linear part is F_i's: I_i S_i).
    for (int i = 0; i < data.num_dofs; ++i) {
      const int d_i = data.dof_body[i];
      double value = -n.col(k).dot(F.col(i).tail<3>());
      if (data.is_ancestor_or_self[d_i][d_k]) {  // k at or above i
        value -= a.col(k).dot(F.col(i));
      } else if (data.is_ancestor_or_self[d_k][d_i]) {  // i strictly above k
        value -= g.col(k).dot(data.S_W.col(i));
      }
      if (!mimic) {
        H_qv(k, i) = value;
      } else {
        H_qv(data.dof_coordinate[k], data.dof_coordinate[i]) +=
            data.dof_scale[k] * data.dof_scale[i] * value;
      }
    }
  }
}

}  // namespace wbp
