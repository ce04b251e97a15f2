#include "bench/ik/reach_postures.h"

#include <algorithm>
#include <cmath>

#include "core/kinematics/kinematics.h"

namespace wbp {

ReachPostureSampler::ReachPostureSampler(const Model& model, Eigen::VectorXd q_nominal,
                                         std::string gaze_frame, int gaze_axis, unsigned seed)
    : model_(model),
      q_nominal_(std::move(q_nominal)),
      gaze_frame_(model.GetFrame(gaze_frame)),
      gaze_axis_(gaze_axis),
      hand_frame_(model.GetFrame("r_hand_grasp")),
      neck_body_(*model.FindJoint("neck_ry")),
      rng_(seed),
      data_(model) {
  for (int b = 0; b < model.num_bodies(); ++b) {
    const Body& body = model.bodies[b];
    if (body.joint_type != JointType::kRevolute) continue;
    if (body.joint_name.rfind("r_arm_", 0) == 0 || body.joint_name.rfind("back_", 0) == 0 ||
        body.joint_name.rfind("neck_", 0) == 0) {
      bodies_.push_back(b);
    }
  }
}

Eigen::VectorXd ReachPostureSampler::Next(Eigen::Vector3d* target, double* gaze_error) {
  Eigen::VectorXd q = q_nominal_;
  for (int b : bodies_) {
    const Body& body = model_.bodies[b];
    double lo = body.limits.lower, up = body.limits.upper;
    if (body.joint_name.rfind("back_", 0) == 0) lo *= 0.5, up *= 0.5;
    q[body.idx_q] = std::uniform_real_distribution<double>(lo, up)(rng_);
  }
  ForwardKinematics(model_, data_, q);
  *target = FramePose(model_, data_, hand_frame_).translation();
  // The neck pitch (within its limits, 101 samples) that best points the axis at the target.
  const Body& neck = model_.bodies[neck_body_];
  double best_angle = 1e9, best_pitch = q[neck.idx_q];
  for (int k = 0; k <= 100; ++k) {
    q[neck.idx_q] = neck.limits.lower + k * (neck.limits.upper - neck.limits.lower) / 100.0;
    ForwardKinematics(model_, data_, q);
    const Eigen::Isometry3d X_WG = FramePose(model_, data_, gaze_frame_);
    const Eigen::Vector3d to_target = (*target - X_WG.translation()).normalized();
    const double angle =
        std::acos(std::clamp(X_WG.linear().col(gaze_axis_).dot(to_target), -1.0, 1.0));
    if (angle < best_angle) best_angle = angle, best_pitch = q[neck.idx_q];
  }
  q[neck.idx_q] = best_pitch;
  *gaze_error = best_angle;
  return q;
}

}  // namespace wbp
