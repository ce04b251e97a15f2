#pragma once
/// @file
/// Small problems with known answers for the solver backend tests, built from the lambda
/// terms (the solver tests' own, alongside the shared problems of tests/nlp).

#include <memory>

#include "core/nlp/problem.h"

namespace wbp::solvers_testing {

/// Hock-Schittkowski 71: min x0 x3 (x0 + x1 + x2) + x2 s.t. x0 x1 x2 x3 >= 25,
/// |x|^2 = 40, 1 <= x <= 5, from (1, 5, 5, 1). Optimum 17.0140173 at
/// (1, 4.7429994, 3.8211503, 1.3794082). With `exact_hessian` every term has its Hessian.
Problem MakeHs71Problem(bool exact_hessian = true);
constexpr double kHs71Optimum = 17.0140173;

/// Chained Rosenbrock in n variables, min sum 100 (x_{i+1} - x_i^2)^2 + (1 - x_i)^2, with the
/// equality sum_i x_i = n - 1 (so the optimum is not the all-ones point) and bounds [-2, 2],
/// from x_i = -1.2. Exact Hessians.
Problem MakeConstrainedRosenbrockProblem(int n);

/// x0^2 + x1^2 <= 1 and x0 + x1 >= 3: no point satisfies both.
Problem MakeInfeasibleProblem();

/// A constraint log(x0) = 1 evaluated from x0 = -1 with x free: NaN at the initial point.
Problem MakeNanProblem();

/// A unit quaternion q (w, x, y, z) as one block: min |q - (2, 1, 0, 0)|^2 s.t. q_x >= 0.5.
/// Optimum q = (sqrt(0.75), 0.5, 0, 0) with cost kQuaternionOptimum. Starts at the non-unit
/// (1, 0, 0, 1).
Problem MakeQuaternionProblem();
extern const double kQuaternionOptimum;

/// Bounds only, no constraint rows: min (x0 - 3)^2 + (x1 + 1)^2 over [0, 2]^2 from (1, 1).
/// Optimum (2, 0), cost 2.
Problem MakeBoundedQuadraticProblem();

/// What the "far_bound" row of MakeSlowConvergenceProblem does, switchable during a solve (from
/// the iteration callback): evaluate normally, return NaN (value and Jacobian), or throw.
struct FaultSwitch {
  enum Mode { kNone, kNan, kThrow } mode = kNone;
};

/// min (x0 - 1)^2 + (x1 - 2)^2 s.t. exp(x0) + x1 = 3 ("exp_row") and x1 <= 100
/// ("far_bound", inactive), from (6, 0): exp(6) ~ 403 is far from 3, so every backend (Ceres
/// included) needs several iterations. `faults` (if non-null) switches "far_bound" to NaN or to
/// throwing std::runtime_error("far_bound gave up") mid-solve. Exact Hessians.
Problem MakeSlowConvergenceProblem(std::shared_ptr<const FaultSwitch> faults = nullptr);

}  // namespace wbp::solvers_testing
