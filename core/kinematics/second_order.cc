#include "core/kinematics/second_order.h"

#include <stdexcept>
#include <string>

#include "core/kinematics/spatial_algebra.h"

namespace wbp {

void PointPositionHessian(const Model& model, const KinematicsData& data, int frame_index,
                          const Eigen::Vector3d& p_FP, const Eigen::Vector3d& weights_W,
                          Eigen::Ref<Eigen::MatrixXd> H) {
  if (frame_index < 0 || frame_index >= model.num_frames()) {
    throw std::invalid_argument("PointPositionHessian: frame index " + std::to_string(frame_index) +
                                " out of range for model '" + model.name + "'");
  }
  if (H.rows() != model.nv || H.cols() != model.nv) {
    throw std::invalid_argument("PointPositionHessian: H is " + std::to_string(H.rows()) + " x " +
                                std::to_string(H.cols()) + ", expected nv x nv = " +
                                std::to_string(model.nv) + " x " + std::to_string(model.nv));
  }
  H.setZero();
  const Eigen::Vector3d p_WP = data.X_WF[frame_index] * p_FP;
  const int leaf = model.frames[frame_index].body;
  // d/d delta_j of column i of the point Jacobian J_i = v_i + w_i x p is w_u x J_l, where u is
  // the upper (ancestor-side) dof of the pair and l the lower one. Between the base's own
  // rotation dofs the chart's curvature adds -1/2 J(e_a x e_b), which symmetrises the block to
  // 1/2 (w_a x J_b + w_b x J_a); pairs with a base translation vanish.
  for (int b_i = leaf; b_i >= 0; b_i = model.bodies[b_i].parent) {
    const Body& body_i = model.bodies[b_i];
    for (int i = body_i.idx_v; i < body_i.idx_v + NumJointDofs(body_i); ++i) {
      const auto S_i = data.S_W.col(i);
      const Eigen::Vector3d w_i = S_i.head<3>();
      const Eigen::Vector3d J_i = PointVelocity(S_i, p_WP);
      // Pairs with j at or above i: fill (i, j) and (j, i).
      for (int b_j = b_i; b_j >= 0; b_j = model.bodies[b_j].parent) {
        const Body& body_j = model.bodies[b_j];
        for (int j = body_j.idx_v; j < body_j.idx_v + NumJointDofs(body_j); ++j) {
          if (b_j == b_i && j > i) continue;  // each same-body pair once
          const auto S_j = data.S_W.col(j);
          double value;
          if (body_i.joint_type == JointType::kFloating && b_j == b_i) {
            const int a = i - body_i.idx_v, c = j - body_i.idx_v;
            if (a < 3 && c < 3) {
              const Eigen::Vector3d J_j = PointVelocity(S_j, p_WP);
              value = 0.5 * weights_W.dot(S_j.head<3>().cross(J_i) + w_i.cross(J_j));
            } else {
              value = 0.0;
            }
          } else {
            value = weights_W.dot(Eigen::Vector3d(S_j.head<3>()).cross(J_i));
          }
          H(i, j) = value;
          H(j, i) = value;
        }
      }
    }
  }
}

}  // namespace wbp
