#pragma once
/// @file
/// The `collision_avoidance` constraint type of the registry (spec reading for
/// CollisionAvoidanceConstraint). Spec fields, see docs/ik.md:
/// ```yaml
/// - type: collision_avoidance
///   name: no_self_collision        # optional
///   min_distance: 0.01             # m, default 0.01
///   influence_distance: 0.06       # m, > min_distance, default min_distance + 0.05
///   self_collision: true           # robot-robot pairs, default true
///   exclude_adjacent: true         # skip parent-child pairs (collision tree), default true
///   exclude: [[l_uleg, r_uleg]]    # body/link/frame name pairs never checked
///   formulation: sum               # sum (one row, default) or per_pair (one row per pair)
///   exponent: 2                    # penalty s^k; default 2 per_pair, 8 sum
///   environment:                   # shapes fixed in world
///     - {name: table, box: [0.6, 1.0, 0.05], xyz: [0.6, 0, 0.7], rpy_deg: [0, 0, 0]}
///     - {name: ball, sphere: 0.1, xyz: [0.5, 0.2, 1.0]}
///     - {cylinder: {radius: 0.05, length: 1.0}, xyz: [..]}   # also capsule
///     - {mesh: rock.stl, scale: [1, 1, 1], xyz: [..]}       # path relative to the spec
/// ```

#include "constraints/constraint_registry.h"

namespace wbp {

/// The registry entry of `collision_avoidance` (factory, summary, humanoid example).
ConstraintType CollisionAvoidanceConstraintType();

/// The registry entry of `collision_avoidance_between_knots`: the same fields, plus
/// `fractions: [alpha, ...]` (each in (0, 1), default [0.5]); for every two consecutive knots
/// k-1, k of the span the rows of `collision_avoidance` at q[k-1] (+) alpha h[k] v[k]
/// (InterpolatedPostureConstraint on [q[k-1], v[k], h[k]]). Trajectory problems only.
ConstraintType CollisionAvoidanceBetweenKnotsConstraintType();

}  // namespace wbp
