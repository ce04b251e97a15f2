#pragma once
/// @file
/// Independent verification of an IK posture against its spec: recomputes each constraint
/// entry from forward kinematics (and FCL distances for collision avoidance) with code of its
/// own, not through the constraint blocks the solver saw. Used by tests, the benchmark and
/// `wbp ik` to confirm a reported solution.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "planning/ik_spec.h"

namespace wbp {

/// The check of one spec entry at one posture. `violation` is in the entry's natural unit:
/// m for position, frame_pose's position, com, point_distance, quasi_static (distance of the
/// CoM ground projection outside the shrunk support polygon) and collision_avoidance (how far
/// the closest pair is below min_distance); rad for orientation, frame_pose's orientation and
/// gaze (angle beyond the tolerance); rad or m for posture (the joint's unit).
struct EntryCheck {
  std::string name;
  std::string type;
  bool checked = false;  ///< false: a type this checker does not know (see `detail`).
  double violation = 0.0;
  std::string detail;  ///< Where the worst violation is, e.g. "z = 0.0012 above 0".
};

/// The check of a whole posture.
struct PostureCheck {
  std::vector<EntryCheck> entries;
  double quaternion_norm_error = 0.0;  ///< | |quaternion| - 1 | (0 for a fixed base).
  double joint_limit_violation = 0.0;  ///< rad or m beyond the model's limits.
  /// The largest violation over checked entries, joint limits and the quaternion norm.
  double worst() const;
  /// True if every entry was checked and worst() <= tolerance.
  bool ok(double tolerance) const;
};

/// Checks posture q (size nq) of sample `sample` of the spec (entries whose `knots`/`time`
/// span excludes that sample are skipped). Known types: position, orientation, frame_pose,
/// gaze_target, gaze_direction, com, quasi_static, point_distance, posture, collision_avoidance,
/// joint_limits (the model's limits). Others (fixed_position and fixed_orientation, which
/// relate two postures, and plugin types) are listed with checked = false.
/// @throws SpecError for an entry it cannot read.
PostureCheck CheckIkPosture(const IkSpec& spec, const Eigen::VectorXd& q, int sample = 0);

}  // namespace wbp
