#pragma once
/// @file
/// The shared test problems every solver backend is tested on: small NLPs with published
/// optima (Hock-Schittkowski 6, 7, 21, 35, 71; Rosenbrock on the unit disk), a unit-quaternion
/// problem with a closed-form optimum (Wahba's problem), an infeasible problem, a problem that
/// evaluates to NaN, and a parametric pendulum swing-up trajectory (banded, for benchmarks).
/// Every term provides exact gradients, Jacobians and Hessians.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/nlp/problem.h"

namespace wbp::testing {

/// What a correct solver should report on a test problem.
enum class ExpectedOutcome {
  kOptimum,         ///< Converges to x_star / f_star within the tolerances.
  kFeasibleOnly,    ///< Optimum not published: any feasible local optimum (trajectory).
  kInfeasible,      ///< No feasible point exists.
  kNumericalError,  ///< A first step from x_initial reaches points where evaluation is NaN.
};

/// A test problem and what is known about its solution.
struct TestProblem {
  std::string name;    ///< e.g. "hs071".
  std::string source;  ///< Where the optimum is published.
  Problem problem;     ///< Built, not finalized; x_initial() is the published start.
  ExpectedOutcome expected = ExpectedOutcome::kOptimum;
  Eigen::VectorXd x_star;  ///< Published optimum (empty when unknown).
  double f_star = 0.0;     ///< Published optimal cost (valid for kOptimum).
  /// A solution is accepted when |x - x_star|_inf <= x_tolerance (quaternions up to sign, see
  /// DistanceToOptimum) and |f - f_star| <= f_tolerance * max(1, |f_star|), with f evaluated
  /// at NormalizeQuaternions(x).
  double x_tolerance = 1e-5;
  double f_tolerance = 1e-6;
};

/// Hock-Schittkowski 71: min x0 x3 (x0 + x1 + x2) + x2 s.t. x0 x1 x2 x3 >= 25,
/// sum x_i^2 = 40, 1 <= x <= 5; from (1, 5, 5, 1). f* = 17.0140173 at
/// (1, 4.74299963, 3.82114998, 1.37940829). Blocks "x01" and "x23" (two, to exercise
/// cross-block Jacobians and Hessians).
TestProblem MakeHs071();
/// HS 6: min (1 - x0)^2 s.t. 10 (x1 - x0^2) = 0; from (-1.2, 1). f* = 0 at (1, 1).
TestProblem MakeHs006();
/// HS 7: min log(1 + x0^2) - x1 s.t. (1 + x0^2)^2 + x1^2 = 4; from (2, 2). f* = -sqrt(3) at
/// (0, sqrt(3)).
TestProblem MakeHs007();
/// HS 21: min 0.01 x0^2 + x1^2 - 100 s.t. 10 x0 - x1 >= 10, 2 <= x0 <= 50, -50 <= x1 <= 50;
/// from (-1, -1) clamped into the bounds, i.e. (2, -1). f* = -99.96 at (2, 0).
TestProblem MakeHs021();
/// HS 35: min 9 - 8x0 - 6x1 - 4x2 + 2x0^2 + 2x1^2 + x2^2 + 2x0x1 + 2x0x2 s.t.
/// x0 + x1 + 2 x2 <= 3, x >= 0; from (0.5, 0.5, 0.5). f* = 1/9 at (4/3, 7/9, 4/9).
TestProblem MakeHs035();
/// Rosenbrock on the unit disk (MathWorks fmincon tutorial): min 100 (x1 - x0^2)^2 + (1 - x0)^2
/// s.t. x0^2 + x1^2 <= 1; from (0, 0). Published x* = (0.7864, 0.6177), f* = 0.0457; our
/// reference, by a 1-D golden-section search on the active circle, is
/// (0.786415154, 0.617698313), f* = 0.0456748087.
TestProblem MakeDiskRosenbrock();
/// Wahba's problem over a unit quaternion q = (w, x, y, z), block "q" (unit_quaternions {0}):
/// min sum_i w_i |R(q) a_i - b_i|^2 written as sum_i w_i (|a_i|^2 + |b_i|^2 - 2 b_i' R(q) a_i),
/// which is quadratic in q. x_star from the closed-form SVD solution (Kabsch), w >= 0.
/// The problem itself has no |q| = 1 row: solvers keep q unit (manifold or an added row).
TestProblem MakeQuaternionAlignment();
/// x0^2 + x1^2 <= 1 and x0 + x1 >= 3 (no feasible point), min x0^2 + x1^2; from (0, 0).
TestProblem MakeInfeasible();
/// min (x0 + 1)^2 s.t. sqrt(x0) >= -1 ("sqrt_domain"), from x0 = 4: the constraint is NaN
/// for x0 < 0, which the first full step (towards x0 = -1) reaches.
TestProblem MakeNanEvaluation();
/// Pendulum swing-up (l = 1 m, g = 9.81 m/s^2, unit mass) over `num_knots` knots and
/// `duration` seconds: blocks "knot_k" = (theta [rad], omega [rad/s], u [N m]), trapezoidal
/// dynamics equalities "dynamics_k" between knots k and k+1, |u| <= 15, from hanging at rest
/// (theta = omega = 0) to upright at rest (theta = pi), min sum_k dt w_k u_k^2 (trapezoid
/// weights). Banded Jacobian and Hessian; the benchmark problem. @pre num_knots >= 2.
TestProblem MakePendulumSwingUp(int num_knots = 41, double duration = 2.0);

/// Names accepted by MakeTestProblem: "hs071", "hs006", "hs007", "hs021", "hs035",
/// "disk_rosenbrock", "quaternion_alignment", "infeasible", "nan_evaluation",
/// "pendulum_swing_up".
std::vector<std::string> TestProblemNames();
/// The problem with this name. @throws std::invalid_argument listing the names.
TestProblem MakeTestProblem(const std::string& name);

/// x with every unit quaternion of the problem normalized. Compare costs at this point: on
/// Wahba's problem the raw cost scales with |q|^2, so a solver's |q|^2 - 1 of 1e-9 (well within
/// any feasibility tolerance) moves the raw cost by ~2e-8.
Eigen::VectorXd NormalizeQuaternions(const TestProblem& test, const Eigen::VectorXd& x);

/// |x - x_star|_inf, taking each unit quaternion of the problem up to sign (q and -q are the
/// same rotation). @pre x_star is known and x has its size.
double DistanceToOptimum(const TestProblem& test, const Eigen::VectorXd& x);

}  // namespace wbp::testing
