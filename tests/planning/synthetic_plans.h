#pragma once
// Plans built in the tests that satisfy the formulation of docs/trajectory.md exactly (up to
// rounding): a quadruped standing still and a humanoid in ballistic flight with its joints
// fixed. Each comes with its model, loaded from models/ of the source tree.

#include <memory>
#include <string>

#include "core/model/model.h"
#include "planning/plan.h"

namespace wbp::testing {

/// A plan and the model it is for.
struct SyntheticPlan {
  std::shared_ptr<const Model> model;
  Plan plan;
};

std::string QuadrupedUrdf();
std::string HumanoidUrdf();

/// The bundled quadruped standing at its nominal posture over 5 knots (h = 0.1, 0.12, 0.08,
/// 0.1 s): q constant, v = 0, r = com(q), r' = r'' = 0, L = L' = 0, four point contacts on
/// z = 0 (front_left and front_right exact cones with mu = 0.8, hind ones linear 4-edge cones
/// with mu = 0.6) carrying vertical forces that balance m g and its moment about the CoM.
SyntheticPlan StandingQuadruped();

/// The bundled humanoid flying ballistically for 6 knots (non-uniform h): joints at nominal,
/// base orientation fixed (yawed 0.4 rad, pitched 0.1 rad), r'' = g, r' linear and r quadratic
/// in t, base positions from r, v from backward Euler, L = L' = 0. Contacts, all inactive with
/// zero force: two sole surface contacts (4 corners, clearance 0.05 m) on z = 0 with a region,
/// and a right-hand grasp on a bar.
SyntheticPlan FlyingHumanoid();

}  // namespace wbp::testing
