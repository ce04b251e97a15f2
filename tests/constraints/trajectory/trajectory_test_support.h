#pragma once
/// @file
/// Shared helpers of the trajectory constraint type tests: the bundled quadruped and humanoid
/// with trajectory knot sets (AddTrajectoryBlocks), building entries from YAML and random
/// non-trivial evaluation points.

#include <Eigen/Core>
#include <memory>
#include <string>

#include "constraints/trajectory/trajectory_knots.h"
#include "core/model/model.h"
#include "core/nlp/problem.h"

namespace wbp::testing {

/// models/quadruped/quadruped.urdf with its frames (loaded once), or null if absent.
std::shared_ptr<const Model> Quadruped();

/// The humanoid's set: 3 knots at t = 0, 0.1, 0.2; `left_foot` (4 points, torque, force at
/// every knot) and `right_hand` (1 point, no torque, force at knots 1 and 2).
TrajectoryLayout HumanoidLayout();
/// The quadruped's set: 4 knots at t = 0 .. 0.3; point contacts `front_left` (force at 0, 1),
/// `front_right` (2, 3), `hind_left` (every knot) and `hind_right` (1, 2).
TrajectoryLayout QuadrupedLayout();

/// A trajectory problem and its blocks.
struct TrajectoryFixture {
  std::shared_ptr<const Model> model;
  Problem problem;
  TrajectoryBlocks blocks;
};
/// Adds the blocks of `layout` to a new problem.
std::unique_ptr<TrajectoryFixture> MakeFixture(std::shared_ptr<const Model> model,
                                               const TrajectoryLayout& layout);

/// Builds one YAML entry with the built-in registry on the fixture's knots.
/// @throws SpecError from the entry.
void BuildEntry(TrajectoryFixture& fixture, const std::string& yaml);

/// A seeded random point (finalizes the problem): each q a random configuration (base turned by at
/// most 0.8 rad, joints within limits), every other trajectory block random in [-1, 1] (m, m/s,
/// ...), contact points near the ground (|z| <= 0.05 m), forces of magnitude ~ W_g / 4 with a
/// positive z component and a smaller tangential one, torques ~ 0.05 W_g m, auxiliary blocks
/// bounded below by 0 random positive ~ W_g / 4.
Eigen::VectorXd RandomTrajectoryPoint(TrajectoryFixture& fixture, unsigned seed);

/// The example_yaml of a built-in type.
std::string Example(const std::string& type);

/// Sets block `name` of x to `value`.
void SetBlock(const Problem& problem, const std::string& name, const Eigen::VectorXd& value,
              Eigen::VectorXd& x);

}  // namespace wbp::testing
