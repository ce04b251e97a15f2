#pragma once
/// @file
/// The Ceres feasibility backend: finds x within its bounds that satisfies every constraint
/// row, by nonlinear least squares on the rows' violations (the cost is ignored). Ceres headers
/// stay inside ceres_feasibility_solver.cc.

#include <string>

#include "solvers/solver.h"

namespace wbp {

/// Options of the Ceres feasibility backend (on top of the common ones; optimality_tolerance
/// is not used).
struct CeresFeasibilityOptions : CommonSolverOptions {
  /// Weight w of the optional pull residuals w * (x - x0), which keep the answer near the seed
  /// when the constraints leave freedom. 0 (the default) turns the pull off: the
  /// identity-damped Levenberg steps are already minimum-norm corrections, so the answer stays
  /// near the seed anyway, and the pull's tiny curvature w^2 slows convergence. With w > 0 a
  /// pull stage (stopped at a relative cost change of pull_function_tolerance) is followed by
  /// a pull-free "polish" stage that removes the small violation the pull leaves.
  double pull_weight = 0.0;
  double pull_function_tolerance = 1e-6;
  /// Ceres' linear solver: "sparse_normal_cholesky" (SuiteSparse, the default), "dense_qr" or
  /// "dense_normal_cholesky" (small problems).
  std::string linear_solver = "sparse_normal_cholesky";
  /// Ceres' relative convergence tolerances (Solver::Options of the same names).
  double function_tolerance = 1e-12;
  double gradient_tolerance = 1e-14;
  double parameter_tolerance = 1e-12;
  /// The solve stops early once the worst violation is below
  /// stop_fraction * feasibility_tolerance (Gauss-Newton gains digits fast near the answer).
  double stop_fraction = 1e-2;
  /// Levenberg damping lambda * I (true, the default) instead of Marquardt's
  /// lambda * diag(J'J) (false): see docs/solvers.md for why feasibility needs it.
  bool identity_damping = true;
  /// Print Ceres' per-iteration progress to stdout.
  bool verbose = false;

  /// Fills `error` and returns false if an option (common or Ceres') is out of range.
  bool Validate(std::string* error) const;
};

/// Feasibility by Levenberg-Marquardt (Ceres): equality rows give residuals g - target,
/// inequality rows one-sided residuals (max(0, g - upper) or min(0, g - lower)), variable bounds
/// are Ceres parameter bounds and unit quaternions (w, x, y, z) live on
/// ceres::QuaternionManifold. Status: kSolved iff the final worst violation is within
/// feasibility_tolerance (the cost is reported but not minimised). Warm start: x only. No
/// multipliers (the cost is not part of the problem Ceres solves): MultiplierSource::kNone.
class CeresFeasibilitySolver : public Solver {
 public:
  /// With default options.
  CeresFeasibilitySolver();
  explicit CeresFeasibilitySolver(CeresFeasibilityOptions options);
  std::string name() const override { return "ceres"; }
  const CeresFeasibilityOptions& options() const { return options_; }
  CeresFeasibilityOptions& mutable_options() { return options_; }

 protected:
  SolveResult DoSolve(Problem& problem, const WarmStart& start, const SolveLimits& limits) override;

 private:
  CeresFeasibilityOptions options_;
};

}  // namespace wbp
