#pragma once
/// @file
/// Collision avoidance on one posture: every checked pair of collision shapes (on two bodies,
/// or a body and the environment) stays at least `min_distance` apart.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "constraints/collision/collision_shapes.h"
#include "constraints/posture_constraint.h"

namespace wbp {

/// One checked pair of shapes (indices into CollisionShapes; `b` may be an environment shape).
struct CollisionPair {
  int a = 0;
  int b = 0;
};

/// Which pairs are checked and how.
struct CollisionAvoidanceOptions {
  /// Smallest allowed signed distance between two shapes (m).
  double min_distance = 0.01;
  /// Pairs farther apart than this (m) contribute nothing; must exceed min_distance.
  double influence_distance = 0.06;
  /// Check pairs of shapes on two bodies of the robot.
  bool self_collision = true;
  /// Skip pairs whose bodies are adjacent in the collision tree: one body is the nearest
  /// ancestor with collision geometry of the other (parent-child, skipping geometry-less links
  /// such as the small links between the axes of a multi-axis hip).
  bool exclude_adjacent = true;
  /// Body index pairs never checked (either order).
  std::vector<std::pair<int, int>> excluded_body_pairs;
  /// One row per pair (true) or one row for the sum of all pairs' penalties (false).
  bool one_row_per_pair = false;
  /// Exponent k >= 2 of the penalty phi(s) = s^k (see CollisionAvoidanceConstraint); 8 for
  /// the sum, 2 is enough per pair.
  double exponent = 8.0;
};

/// The pairs CollisionAvoidanceConstraint checks: robot-robot pairs on two different bodies
/// (if self_collision) that are neither adjacent (if exclude_adjacent) nor excluded, and every
/// robot-environment pair whose robot body can move. Ordered by (a, b).
std::vector<CollisionPair> SelectCollisionPairs(const Model& model, const CollisionShapes& shapes,
                                                const CollisionAvoidanceOptions& options);

/// Collision avoidance as a smooth inequality of fixed structure. For each pair with signed
/// distance d (FCL), the scaled penetration of the influence zone
///   s = (d_influence - d) / (d_influence - d_min)
/// (0 at the influence distance, 1 at the minimum distance) enters the hinge penalty
/// phi(s) = s^k for 0 < s <= 1, 0 for s <= 0 (k >= 2, so phi is C1 at the influence
/// boundary) and its tangent line 1 + k (s - 1) for s > 1 (inside the forbidden zone, so deep
/// overlaps neither blow up the value nor amplify FCL's penetration-depth noise), and
/// the rows are either phi <= 1, one per pair (exactly d >= d_min), or sum phi <= 1, one row
/// for all pairs. Each row is scaled by (d_influence - d_min) / k, so its slope at d = d_min is
/// -1 per m and inside the forbidden zone it reads exactly d_min - d beyond its bound (m): a
/// feasibility tolerance of 1e-6 is 1e-6 m of distance. The sum implies d >= d_min for every pair
/// and is conservative when several pairs are inside the influence zone at once: with m pairs at
/// the same s it needs s <= m^(-1/k), so a large k (8) makes it close to the exact per-pair set
/// (two pairs: each must stay 9% of (d_influence - d_min) above d_min) while k = 2 is the plain
/// squared hinge. Why this form: the set of rows never changes; a pair beyond the influence
/// distance has value and gradient exactly 0, so its FCL query is skipped after a bounding-sphere
/// test; phi is C1, which SQP line searches need; and the one-row form keeps dense solvers (SLSQP)
/// fast on models with hundreds of candidate pairs. Gradient from the witness points: dd/dv = n'
/// (J_A(p_A) - J_B(p_B)) with n = (p_A - p_B) / d, J_X(p) the Jacobian of the world point p fixed
/// on X's body. FCL allocates internally, so this constraint's evaluation is not allocation-free.
class CollisionAvoidanceConstraint : public PostureConstraint {
 public:
  /// @throws std::invalid_argument if min_distance is not finite, influence_distance is not
  /// greater than it, exponent < 2, or `pairs` is empty or indexes outside `shapes`.
  CollisionAvoidanceConstraint(std::string name, std::shared_ptr<const Model> model,
                               std::shared_ptr<const CollisionShapes> shapes,
                               std::vector<CollisionPair> pairs,
                               const CollisionAvoidanceOptions& options);

  const CollisionShapes& shapes() const { return *shapes_; }
  const std::vector<CollisionPair>& pairs() const { return pairs_; }
  /// The row scale (d_influence - d_min) / k (m) and upper bound of every row.
  double RowScale() const;
  const CollisionAvoidanceOptions& options() const { return options_; }

  /// World pose of shape i at the kinematics' current configuration.
  Eigen::Isometry3d ShapePose(const KinematicsData& data, int shape) const;
  /// Exact signed distance of every pair (m) at the kinematics of `data` (no influence-zone
  /// shortcut; allocates; for reports and tests).
  std::vector<double> PairDistances(const KinematicsData& data) const;
  /// "<shape a>|<shape b>" for pair i.
  std::string PairName(int i) const;

 protected:
  void EvaluateTangent(const PostureKinematics& kinematics, Eigen::Ref<Eigen::VectorXd> g,
                       Eigen::MatrixXd* J_tangent) const override;

 private:
  static std::vector<int> Dependencies(const Model& model, const CollisionShapes& shapes,
                                       const std::vector<CollisionPair>& pairs);

  std::shared_ptr<const CollisionShapes> shapes_;
  std::vector<CollisionPair> pairs_;
  CollisionAvoidanceOptions options_;
  mutable Eigen::Matrix3Xd J_a_;  // workspaces, 3 x nv
  mutable Eigen::Matrix3Xd J_b_;
};

}  // namespace wbp
