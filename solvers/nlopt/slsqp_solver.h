#pragma once
/// @file
/// The NLopt SLSQP backend (Kraft's sequential least-squares QP, NLopt 2.7, nlopt::LD_SLSQP).
/// NLopt headers stay inside slsqp_solver.cc; this header only needs wbp types.
///
/// How the Problem is mapped:
/// - equality rows (g_lower == g_upper) become one vector equality constraint g - lower = 0;
/// - every finite side of the other rows becomes an inequality (lower - g <= 0, g - upper <= 0);
/// - each unit quaternion q of the problem gets an extra equality row |q|^2 - 1 = 0 (SLSQP has
///   no manifolds), named "<block>[i] |q|^2 = 1" in messages;
/// - variable bounds are NLopt bounds; the start is clamped into them;
/// - gradients are dense (n per row) filled from the sparse triplets: SLSQP is dense and its
///   cost per iteration grows with n^3, so it suits problems up to a few hundred variables.
/// Iterations: SLSQP evaluates the objective at every trial point, with the gradient at each new
/// major iterate and without it at line-search trials. wbp counts one iteration per gradient
/// evaluation at a new point (= one SLSQP major iteration): the callback runs once per
/// iteration, max_iterations stops the solve (kIterationLimit) before iteration
/// max_iterations + 1 starts, and SolveResult::function_evaluations counts every objective
/// evaluation (bounded by SlsqpOptions::max_evaluations, NLopt's maxeval).
/// Feasibility polish: NLopt 2.7's ftol/xtol stop ignores feasibility; a converged stop at an
/// infeasible point gets up to SlsqpOptions::polish_steps minimum-norm Gauss-Newton steps on
/// the violated rows (within the bounds), kept only if they end feasible (docs/nlp.md).
/// Status: converged (after a polish, if needed) and feasible -> kSolved; converged (or stopped by
/// NLopt's failure / round-off) with violation > feasibility_tolerance -> kInfeasible, naming the
/// worst rows; max_iterations or maxeval -> kIterationLimit; max_seconds or the caller's deadline
/// (NLopt's maxtime is what is left of it) -> kTimeLimit; callback false or throwing ->
/// kCancelled; a NaN or infinite value or derivative -> kNumericalError naming the term, row and
/// variable. The final point is evaluated inside a try, like everything else.
/// Warm start: x only (SLSQP has no dual start). Multipliers: NLopt 2.7 does not expose
/// SLSQP's; the result carries least-squares multipliers estimated from the KKT stationarity at
/// the final point (EstimateLeastSquaresMultipliers, MultiplierSource::kLeastSquares; rows within
/// 10 * feasibility_tolerance of a bound count as active).

#include <string>

#include "solvers/solver.h"

namespace wbp {

/// Options of the SLSQP backend (on top of the common ones; optimality_tolerance is NLopt's
/// relative cost tolerance ftol_rel, feasibility_tolerance the constraint tolerance).
struct SlsqpOptions : CommonSolverOptions {
  /// NLopt's absolute cost tolerance ftol_abs (0: off).
  double ftol_absolute = 0.0;
  /// NLopt's relative step tolerance xtol_rel (0: off).
  double xtol_relative = 0.0;
  /// NLopt's maxeval: limit on objective evaluations, line-search trials included (0: none).
  int max_evaluations = 0;
  /// NLopt 2.7 stops by ftol/xtol (or round-off) without looking at feasibility. After such a
  /// stop at a point that violates a row by more than feasibility_tolerance, up to this many
  /// minimum-norm Gauss-Newton steps on the violated rows (equalities, violated inequalities,
  /// |q|^2 = 1) move the point onto the constraints; it is kept only if it ends feasible
  /// (0: no polish).
  int polish_steps = 5;
  /// Bounds with |value| >= this are treated as infinite.
  double infinite_bound = 1e19;

  /// Fills `error` and returns false if an option (common or SLSQP's) is out of range.
  bool Validate(std::string* error) const;
};

/// Solves a Problem with NLopt's SLSQP. Each Solve creates its own nlopt::opt and buffers, so
/// one instance may be reused and two instances may solve two problems in two threads.
class SlsqpSolver : public Solver {
 public:
  /// With default options.
  SlsqpSolver();
  explicit SlsqpSolver(SlsqpOptions options);
  std::string name() const override { return "slsqp"; }
  const SlsqpOptions& options() const { return options_; }
  SlsqpOptions& mutable_options() { return options_; }

 protected:
  SolveResult DoSolve(Problem& problem, const WarmStart& start, const SolveLimits& limits) override;

 private:
  SlsqpOptions options_;
};

}  // namespace wbp
