#include "core/kinematics/kinematics_data.h"

namespace wbp {

Eigen::Matrix<double, 6, 6> WorldInertia::Matrix() const {
  Eigen::Matrix3d h_cross;
  h_cross << 0.0, -first_moment.z(), first_moment.y(), first_moment.z(), 0.0, -first_moment.x(),
      -first_moment.y(), first_moment.x(), 0.0;
  Eigen::Matrix<double, 6, 6> M;
  M << I_O, h_cross, -h_cross, mass * Eigen::Matrix3d::Identity();
  return M;
}

KinematicsData::KinematicsData(const Model& model) {
  const int n = model.num_bodies();
  const int nv = model.nv;
  X_WB.assign(n, Eigen::Isometry3d::Identity());
  num_dofs = nv + static_cast<int>(model.mimic_bodies.size());
  S_W = Matrix6Xd::Zero(6, num_dofs);
  dof_body.assign(num_dofs, -1);
  dof_coordinate.assign(num_dofs, -1);
  dof_scale.assign(num_dofs, 1.0);
  body_dof_begin.assign(n, 0);
  body_dof_end.assign(n, 0);
  for (int b = 0; b < n; ++b) {
    const Body& body = model.bodies[b];
    for (int k = 0; k < NumJointDofs(body); ++k) {
      dof_body[body.idx_v + k] = b;
      dof_coordinate[body.idx_v + k] = body.idx_v + k;
    }
    if (NumJointDofs(body) > 0) {
      body_dof_begin[b] = body.idx_v;
      body_dof_end[b] = body.idx_v + NumJointDofs(body);
    }
  }
  for (size_t m = 0; m < model.mimic_bodies.size(); ++m) {
    const int b = model.mimic_bodies[m];
    const int dof = nv + static_cast<int>(m);
    const Body& body = model.bodies[b];
    dof_body[dof] = b;
    dof_coordinate[dof] = model.bodies[body.mimic_source].idx_v;
    dof_scale[dof] = body.mimic_multiplier;
    body_dof_begin[b] = dof;
    body_dof_end[b] = dof + 1;
  }
  mimic_in_chain.assign(n, 0);
  for (int b = 0; b < n; ++b) {
    for (int j = b; j >= 0; j = model.bodies[j].parent) {
      if (model.bodies[j].is_mimic()) mimic_in_chain[b] = 1;
    }
  }
  is_ancestor_or_self.assign(n, std::vector<bool>(n, false));
  for (int b = 0; b < n; ++b) {
    for (int j = b; j >= 0; j = model.bodies[j].parent) is_ancestor_or_self[b][j] = true;
  }
  J_com = Eigen::Matrix3Xd::Zero(3, nv);
  A = Matrix6Xd::Zero(6, nv);
  dh_dq = Matrix6Xd::Zero(6, nv);
  dmomentum_origin_dq = Matrix6Xd::Zero(6, num_dofs);
  V_W = Matrix6Xd::Zero(6, n);
  p_WBcm = Eigen::Matrix3Xd::Zero(3, n);
  subtree_mass = Eigen::VectorXd::Zero(n);
  subtree_first_moment_W = Eigen::Matrix3Xd::Zero(3, n);
  subtree_momentum_W = Matrix6Xd::Zero(6, n);
  scratch6 = Matrix6Xd::Zero(6, nv);
  second_order_workspace = Eigen::MatrixXd::Zero(30, num_dofs);
  body_inertia_W.assign(n, WorldInertia());
  subtree_inertia_W.assign(n, WorldInertia());
}

}  // namespace wbp
