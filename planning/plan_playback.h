#pragma once
/// @file
/// Playback of a plan: the configuration at any time, consistent with the backward-Euler rule
/// the plan satisfies (docs/trajectory.md): on [t[k-1], t[k]],
/// q(t) = q[k-1] (+) v[k] (t - t[k-1]), so q(t[k]) = q[k] exactly when the plan is integrated.

#include <Eigen/Core>

#include "core/model/model.h"
#include "planning/plan.h"

namespace wbp {

/// Writes q(t) (size nq) for time t (s). Before t[0] gives q[0], after t[N-1] gives q[N-1].
/// O(log N) to find the interval.
/// @throws std::invalid_argument if q_out is not of size model.nq or the plan has no knots.
void InterpolateConfiguration(const Model& model, const Plan& plan, double t,
                              Eigen::Ref<Eigen::VectorXd> q_out);

}  // namespace wbp
