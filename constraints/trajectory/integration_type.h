#pragma once
/// @file
/// `integration`: the time-integration rows between consecutive knots (docs/trajectory.md,
/// "Integration"): ConfigurationIntegrationConstraint, AngularMomentumIntegrationConstraint,
/// ComIntegrationConstraint.

#include "constraints/constraint_registry.h"

namespace wbp {

/// The registry entry of `integration`. For every pair of consecutive knots (k-1, k) both in
/// the span, one block per part: field `parts` (optional list of `configuration`,
/// `angular_momentum`, `com`; default all three). Block names "<name>@<k>.<part>".
ConstraintType IntegrationConstraintType();

}  // namespace wbp
