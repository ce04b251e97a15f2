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
#include "constraints/collision/pair_distance_model.h"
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
/// fast on models with hundreds of candidate pairs. Where the distance has a smooth local form
/// (below), d, its gradient and its Hessian come from that form, FCL only choosing the closest
/// features; elsewhere d is FCL's and the gradient comes from the witness points: dd/dv = n'
/// (J_A(p_A) - J_B(p_B)) with n = (p_A - p_B) / d, J_X(p) the Jacobian of the world point p fixed
/// on X's body. FCL allocates internally, so this constraint's evaluation is not allocation-free.
///
/// Hessian: exact where the pair's signed distance is smooth (PairDistanceModel: sphere and
/// capsule pairs, overlapping or not, while their cores do not touch; a box face against a
/// sphere, capsule, cylinder or box; a box edge or vertex against a sphere or capsule; all with
/// the closest features away from a switch): the second derivative of the distance formula of
/// the closest features in the body-fixed points and unit vectors it reads, through their
/// kinematic Hessians, plus phi'' grad d grad d'. Elsewhere (features at a switch, parallel
/// features, other cylinder pairs, meshes, overlapping boxes) the distance is not twice
/// differentiable, and the Hessian returned is that of n . (p_A - p_B) with the witness points
/// fixed on their bodies and n fixed (the kinematic curvature at the witness points, no surface
/// curvature), plus phi'' grad d grad d': symmetric, consistent with the gradient, not exact.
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
  std::unique_ptr<TermData> CreateWorkspace() const override;
  void EvaluateTangentIn(const PostureKinematics& kinematics, TermData* workspace,
                         Eigen::Ref<Eigen::VectorXd> g, Eigen::MatrixXd* J_tangent) const override;
  bool has_tangent_hessian() const override { return true; }
  void EvaluateTangentHessianIn(const PostureKinematics& kinematics, TermData* workspace,
                                const Eigen::Ref<const Eigen::VectorXd>& lambda,
                                Eigen::MatrixXd& H_tangent) const override;

 private:
  /// Per-binding scratch (sized for the model).
  struct Workspace : TermData {
    Eigen::Matrix3Xd J_a, J_b;  // 3 x nv point Jacobians
    Matrix6Xd J_frame;          // 6 x nv
    Eigen::MatrixXd J_inputs;   // 18 x nv: the distance formula's inputs
    Eigen::MatrixXd Gamma_J;    // 18 x nv
    Eigen::RowVectorXd J_d;     // 1 x nv
    Eigen::MatrixXd H_input;    // nv x nv
  };
  /// One pair at the current kinematics: FCL's distance, its smooth model (if any), the
  /// distance d used (the model's where there is one) and its inputs' values y; with
  /// `jacobian`, the tangent gradient of d in w.J_d (and the inputs' Jacobians in w.J_inputs).
  struct PairState {
    ShapeDistance result;
    PairDistanceModel model;
    double d = 0.0;
    Eigen::Vector3d n = Eigen::Vector3d::UnitZ();  // no model: the witness direction
    Eigen::Matrix<double, 18, 1> y = Eigen::Matrix<double, 18, 1>::Zero();
  };
  /// False (and nothing computed) if the pair is surely beyond the influence distance.
  bool EvaluatePair(const PostureKinematics& kinematics, Workspace& w, int pair, bool jacobian,
                    PairState& state) const;

  static std::vector<int> Dependencies(const Model& model, const CollisionShapes& shapes,
                                       const std::vector<CollisionPair>& pairs);

  std::shared_ptr<const CollisionShapes> shapes_;
  std::vector<CollisionPair> pairs_;
  CollisionAvoidanceOptions options_;
};

}  // namespace wbp
