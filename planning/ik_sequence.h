#pragma once
/// @file
/// Solving IK problems: one posture, or a sequence of postures (one per time sample of a
/// spec), each seeded from the previous solution, earlier solutions kept as fixed blocks.

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "constraints/constraint_registry.h"
#include "planning/constraint_violations.h"
#include "planning/ik_check.h"
#include "planning/ik_problem.h"
#include "planning/ik_spec.h"
#include "solvers/solver.h"

namespace wbp {

/// The outcome of one IK solve.
struct IkSolution {
  SolveResult result;  ///< The backend's result (status, time, iterations, x).
  Eigen::VectorXd q;   ///< The posture (size nq, unit quaternion); the seed if no point.
  /// Violation of each constraint block (and of the variable bounds) at the solution.
  std::vector<ConstraintViolation> violations;
  double time = 0.0;  ///< Sample time (s).
  int knot = 0;
  /// True if the backend reported success, every violation is within `tolerance` and, when
  /// the solve was given its spec, the independent check (`check`) passes at `tolerance`.
  bool ok = false;
  /// The independent re-check of `q` against the spec (planning/ik_check.h), in m and rad;
  /// filled when `independently_checked`.
  PostureCheck check;
  bool independently_checked = false;
  double tolerance = 0.0;
  int attempts = 1;  ///< Solves run (1 + restarts used).
};

/// Solves `problem` with `solver`; a solution counts as ok when the backend reports success,
/// every constraint row is within `tolerance` (the rows' units, m and rad for the built-in
/// types; normally the feasibility tolerance the solver was given) and, if `spec` is given,
/// the independent check of the posture (CheckIkPosture for sample problem.options().knot)
/// has its worst checked violation within `tolerance`. On failure, restarts as `restarts`
/// says; the result's wall_seconds and iterations then add up all attempts.
IkSolution SolveIk(IkProblem& problem, Solver& solver, double tolerance,
                   const IkRestartOptions& restarts = {}, const IkSpec* spec = nullptr);

/// Solves the spec's postures in sample order. Sample k is seeded with the solution of k-1
/// (the spec's seed for k = 0) and sees samples 0..k-1 as fixed postures. Stops at the first
/// failed sample (its solution is the last entry). Every posture is re-checked independently
/// (SolveIk with the spec). The registry must already hold the spec's
/// plugins. Restarts as the spec's `solver.restarts` says. If `warn` is given, it is called
/// before the first solve when robot collision pairs of sample 0's problem are already within
/// their clearance at the nominal posture (planning/close_collision_pairs.h), with the warning.
/// @throws SpecError for a bad constraint entry.
std::vector<IkSolution> SolveIkSequence(
    const IkSpec& spec, const ConstraintRegistry& registry, Solver& solver,
    const std::function<void(const std::string&)>& warn = nullptr);

/// Builds the IK problem of sample k of a spec with the given fixed earlier postures and seed.
/// @throws SpecError for a bad constraint entry.
IkProblem BuildIkProblem(const IkSpec& spec, const ConstraintRegistry& registry, int sample,
                         const std::vector<FixedPosture>& fixed, const Eigen::VectorXd& seed);

}  // namespace wbp
