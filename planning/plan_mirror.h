#pragma once
/// @file
/// A plan's mirror periodicity against its model's symmetry: the joint map of a recorded
/// `periodic` entry as a SagittalMirror, and whether its CoM and angular momentum rows apply
/// (they are left out for a model that is not mirror symmetric: docs/trajectory.md
/// "Periodicity and mirror symmetry").

#include <string>

#include "core/kinematics/mirror_symmetry.h"
#include "core/model/model.h"
#include "planning/plan.h"

namespace wbp {

/// The joint map of `periodic` (joint pairs by name) as body indices of `model`.
/// @throws std::runtime_error naming a joint without a coordinate in the model.
SagittalMirror SagittalMirrorOf(const PlanPeriodicity& periodic, const Model& model);

/// "" unless `periodic` is a mirror and the model is not mirror symmetric under its joint map;
/// then what the planner and the checker leave out and why, with the measured defect:
/// "periodic 'gait': model 'solo' is not mirror symmetric under mirror.joints (mirrored states:
/// CoM off by up to 3.5e-06 m, angular momentum by 2.2e-06 kg m^2/s): its rows relate q, v and
/// the CoM velocity, not the CoM and the angular momentum, and the plan's mirror image is a
/// motion of the model only up to that defect (a full stride without mirror is exact; a pair
/// missing from mirror.joints or a wrong sign shows the same way)".
std::string MirrorAsymmetryNote(const PlanPeriodicity& periodic, const Model& model);

}  // namespace wbp
