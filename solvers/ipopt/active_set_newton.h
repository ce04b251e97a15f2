#pragma once
/// @file
/// The IPOPT backend's re-solve step: Newton's method on the KKT conditions of a problem, from
/// a primal-dual start that solved a nearby problem (a re-plan after a small change of its
/// goal), starting with the start's active set. An interior-point method has to pull such a
/// start back into the interior and drive its barrier parameter down again (12-13 IPOPT
/// iterations even from the exact answer); this step works on the active set instead and
/// converges quadratically once that set is right. It either ends at a point that meets the KKT
/// conditions to the solver's tolerances, with the inertia of a minimum, or says why it
/// stopped, and the backend then runs IPOPT from the original start.

#include <Eigen/Core>
#include <string>

#include "core/nlp/problem.h"
#include "solvers/solve_run.h"
#include "solvers/solver.h"

namespace wbp {

/// (1e-9)^(1/4): mu^(1/4) at the barrier parameter IPOPT ends with, by which IPOPT scales its
/// constraint regularisation (delta_c = jacobian_regularization_value * mu^(1/4)).
inline constexpr double kFinalBarrierFourthRoot = 5.623413251903491e-3;

/// Options of ActiveSetNewton.
struct ActiveSetNewtonOptions {
  /// Newton iterations at most (factorisations of the KKT matrix: up to 4 more per iteration
  /// when its inertia is wrong). > 0.
  int max_iterations = 20;
  /// Every constraint row and variable bound within this at the answer (its units).
  double feasibility_tolerance = 1e-6;
  /// Stationarity |grad f + J' lambda - z_L + z_U|, each entry times its variable's typical
  /// magnitude (Problem::x_scale), at most this times IPOPT's s_d (max(1, mean |multiplier| /
  /// 100)): IPOPT's dual infeasibility test with user scaling.
  double optimality_tolerance = 1e-8;
  /// The -delta_c on the diagonal of the constraint rows: IPOPT's jacobian_regularization
  /// (1e-8) times mu^(1/4) at its final mu of about 1e-9 (kFinalBarrierFourthRoot). The
  /// problems' redundant rows (held contacts, periodic CoM rows; docs/benchmarks.md) make the
  /// KKT matrix singular without it. > 0.
  double constraint_regularization = 1e-8 * kFinalBarrierFourthRoot;
  /// Bounds with |value| >= this are infinite (IpoptOptions::infinite_bound).
  double infinite_bound = 1e19;
  /// Fills `error` and returns false if an option is out of range.
  bool Validate(std::string* error) const;
};

/// What ActiveSetNewton did.
struct ActiveSetNewtonReport {
  bool converged = false;
  /// Why it stopped, e.g. "converged in 3 iterations (42 rows and 7 bounds active, 2 rows
  /// added to the active set)" or "the KKT residual did not decrease along the Newton step at
  /// iteration 4 (|F| 1.2e-3)".
  std::string reason;
  int iterations = 0;
  int factorizations = 0;
  int rows_added = 0;    ///< Inactive rows or bounds the iterate violated, made active.
  int rows_dropped = 0;  ///< Active rows or bounds whose multiplier had the wrong sign.
};

/// Solves the KKT conditions of `problem` (the IPOPT backend's view: one |q|^2 = 1 row per unit
/// quaternion, multipliers in SolveResult's sign convention) by Newton's method from `start`
/// (x and every multiplier; missing multipliers count as 0).
///
/// The active set starts as the start's: equality rows and fixed variables always; an
/// inequality row or a variable bound where its multiplier exceeds its slack (|lambda| > s: at
/// an interior-point answer lambda s = mu, so the two are separated at sqrt(mu)). Active rows
/// hold as equalities, active bounds pin their variables, inactive rows keep a zero multiplier.
/// Each iteration factorises
///   [ W + delta_w I   J_A'       ] [ dx      ]     [ grad f + J_A' lambda_A ]
///   [ J_A             -delta_c I ] [ dlambda ] = - [ g_A(x) - b_A           ]
/// with wbp's LDL^T (AMD ordering, analysed once; inactive rows and pinned variables keep
/// their places with a unit diagonal), delta_w = 0 first and larger where the inertia is wrong,
/// and halves the step until the KKT residual's norm decreases. Then the active set follows
/// the iterate (a primal-dual active-set method): an inactive row or bound that it violates
/// joins, an active one whose multiplier has the wrong sign leaves (not one that joined at this
/// iterate). Converged: every row and bound within feasibility_tolerance (the active rows
/// within a hundredth of it), stationarity within optimality_tolerance, every multiplier of the
/// right sign, and the inertia of a minimum with delta_w at most 1e-8 at the last iterate
/// (curvature >= -1e-8 on the active rows' null space: not a saddle or a maximum). `result`
/// gets x and the multipliers (kSolver), cost, max violation and iterations; the caller sets its
/// status. Uses `run` for the deadline and the iteration callback (one call per iteration).
/// Allocates once, before the first iteration.
ActiveSetNewtonReport ActiveSetNewton(Problem& problem, const WarmStart& start,
                                      const ActiveSetNewtonOptions& options, SolveRun& run,
                                      SolveResult* result);

}  // namespace wbp
