#pragma once
/// @file
/// Robot-robot collision pairs that are already within their clearance at a reference posture
/// (the spec's nominal): pairs whose joints may not move them apart (two pieces of a hip, a
/// forearm and its wrist), which make a `collision_avoidance` entry infeasible at every knot.
/// The planner warns about them before it solves (docs/plan_spec.md, "Self-collision").

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/model/model.h"
#include "core/nlp/problem.h"
#include "planning/plan.h"

namespace wbp {

/// The robot-robot pairs of every collision_avoidance block (at the knots or postures) and
/// collision_avoidance_between_knots block (with their fractions) of `problem`, as a plan
/// records them (the checker measures them; environment shapes are not part of the model, not
/// recorded). A pair in several blocks appears once, with the largest min_distance.
std::vector<PlanCollisionPair> RobotCollisionPairs(const Problem& problem);

/// A recorded collision pair and its FCL distance at the reference posture (m; 0 if they
/// overlap).
struct CloseCollisionPair {
  std::string geometry_a;
  std::string geometry_b;
  double distance = 0.0;
  double min_distance = 0.0;
};

/// The pairs of `pairs` (robot-robot, named by CollisionGeometry::name) closer than
/// min_distance + 1e-6 m at posture q (size nq), closest first. At min_distance a pair alone
/// saturates the `sum` formulation's one row. Pairs with a mesh are skipped (not measured).
/// @throws std::runtime_error if a geometry name is unknown to the model.
std::vector<CloseCollisionPair> CloseCollisionPairs(const Model& model,
                                                    const std::vector<PlanCollisionPair>& pairs,
                                                    const Eigen::VectorXd& q);

/// One line naming the pairs (at most `max_named`, then "and N more") with their distances
/// and clearances, and what to do: "... at the nominal posture; a pair that no joint moves
/// apart makes the clearance infeasible at every knot: list it under the entry's `exclude`".
std::string CloseCollisionPairsWarning(const std::vector<CloseCollisionPair>& close,
                                       const std::string& posture, int max_named = 6);

}  // namespace wbp
