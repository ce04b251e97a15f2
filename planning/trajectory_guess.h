#pragma once
/// @file
/// The postures of a trajectory's initial guess: at each knot, IK on the nominal posture moved
/// along the commanded path, with every contact point on its foothold (docs/plan_spec.md
/// "Initial guess").

#include <Eigen/Core>
#include <vector>

#include "constraints/constraint_registry.h"
#include "planning/trajectory_spec.h"

namespace wbp {

/// Where each point of each scheduled contact should be at each knot (m, world): during a
/// stance span, its position at the span's middle time on the nominal path, projected onto
/// the surface; between two spans, linearly interpolated in time and lifted by the contact's
/// clearance along the surface normal; before the first or after the last span, the nominal
/// position projected (and lifted). Contacts on the same frame (a foot that changes surface)
/// share one timeline: at each knot only one of them has targets (the one in stance, else the
/// one of the next stance, else of the last), and a swing from one surface to another is
/// interpolated between the two footholds and lifted to at least each one's clearance above
/// both. Free-schedule contacts and knots without a target get empty lists.
/// Indexed [contact][knot][point].
std::vector<std::vector<std::vector<Eigen::Vector3d>>> ContactTargets(
    const TrajectorySpec& spec, const std::vector<double>& times);

/// One posture per knot: IK (Ceres, from the previous knot's posture) for the nominal posture
/// at times[k] with every scheduled contact point on its ContactTargets target. Where IK does
/// not converge, its best point is used (a guess needs no feasibility).
std::vector<Eigen::VectorXd> GuessPostures(const TrajectorySpec& spec,
                                           const ConstraintRegistry& registry,
                                           const std::vector<double>& times);

}  // namespace wbp
