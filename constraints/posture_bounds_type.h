#pragma once
/// @file
/// `posture`: per-joint position bounds (a JointBoundsConstraint per posture). Not named
/// posture_constraint.h: that is the base class of all posture constraints.

#include "constraints/constraint_registry.h"

namespace wbp {

/// The registry entry of `posture`. Fields: joints (map joint name -> [lower, upper] in the
/// joint's SI unit, rad or m) and/or joints_deg (map revolute joint name -> [lower, upper] in
/// deg); each bound may be null (= the URDF limit). Bounds are intersected with the URDF
/// limits; an empty intersection is an error. A mimic joint is refused with a message naming
/// its source joint (bound the source instead).
ConstraintType PostureBoundsConstraintType();

}  // namespace wbp
