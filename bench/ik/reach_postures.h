#pragma once
/// @file
/// Random reach postures of the bundled humanoid for the IK benchmarks: back (half range),
/// neck and right-arm joints drawn within their limits on the nominal posture, then the neck
/// pitch aimed so that a head frame axis points at the right hand's grasp point.

#include <Eigen/Core>
#include <random>
#include <string>
#include <vector>

#include "core/kinematics/kinematics_data.h"
#include "core/model/model.h"

namespace wbp {

/// Draws reach postures from a seeded generator.
class ReachPostureSampler {
 public:
  /// @param gaze_frame frame whose axis `gaze_axis` (0 x, 1 y, 2 z, in the frame) is aimed.
  ReachPostureSampler(const Model& model, Eigen::VectorXd q_nominal, std::string gaze_frame,
                      int gaze_axis, unsigned seed);

  /// The next posture; writes the hand's grasp point (world, m) to `target` and the angle (rad)
  /// left between the aimed axis and the target to `gaze_error`.
  Eigen::VectorXd Next(Eigen::Vector3d* target, double* gaze_error);

 private:
  const Model& model_;
  Eigen::VectorXd q_nominal_;
  int gaze_frame_;
  int gaze_axis_;
  int hand_frame_;
  int neck_body_;
  std::vector<int> bodies_;  // revolute back, neck and right-arm joints
  std::mt19937 rng_;
  KinematicsData data_;
};

}  // namespace wbp
