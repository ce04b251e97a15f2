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

}  // namespace wbp
