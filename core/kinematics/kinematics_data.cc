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
  S_W = Matrix6Xd::Zero(6, nv);
  dof_body.assign(nv, -1);
  for (int b = 0; b < n; ++b) {
    const Body& body = model.bodies[b];
    for (int k = 0; k < NumJointDofs(body); ++k) dof_body[body.idx_v + k] = b;
  }
  is_ancestor_or_self.assign(n, std::vector<bool>(n, false));
  for (int b = 0; b < n; ++b) {
    for (int j = b; j >= 0; j = model.bodies[j].parent) is_ancestor_or_self[b][j] = true;
  }
  J_com = Eigen::Matrix3Xd::Zero(3, nv);
  A = Matrix6Xd::Zero(6, nv);
  dh_dq = Matrix6Xd::Zero(6, nv);
  dmomentum_origin_dq = Matrix6Xd::Zero(6, nv);
  V_W = Matrix6Xd::Zero(6, n);
  p_WBcm = Eigen::Matrix3Xd::Zero(3, n);
  subtree_mass = Eigen::VectorXd::Zero(n);
  subtree_first_moment_W = Eigen::Matrix3Xd::Zero(3, n);
  subtree_momentum_W = Matrix6Xd::Zero(6, n);
  scratch6 = Matrix6Xd::Zero(6, nv);
  second_order_workspace = Eigen::MatrixXd::Zero(30, nv);
  body_inertia_W.assign(n, WorldInertia());
  subtree_inertia_W.assign(n, WorldInertia());
}

}  // namespace wbp
