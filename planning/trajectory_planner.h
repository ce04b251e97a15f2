#pragma once
/// @file
/// Plans a trajectory from a spec: builds the TrajectoryProblem, solves it (a homotopy of
/// warm-started solves over complementarity eps when a contact's schedule is free), writes the
/// result as a Plan, and verifies it with the independent checker (planning/plan_check.h).
/// A plan counts as solved only if the solver converged and the checker accepts it at the
/// spec's tolerance.

#include <functional>
#include <string>
#include <vector>

#include "constraints/constraint_registry.h"
#include "core/nlp/violation_report.h"
#include "planning/plan.h"
#include "planning/plan_check.h"
#include "planning/trajectory_spec.h"
#include "solvers/solver.h"

namespace wbp {

/// What the progress callback sees once per solver iteration.
struct PlanProgress {
  std::string stage;  ///< e.g. "ceres+ipopt" or "ceres+ipopt, eps 1e-4"
  IterationInfo iteration;
  /// With PlannerOptions::name_worst_row: the most violated row at the point last evaluated,
  /// e.g. "dynamics@7[newton_z] = 0.02 > upper 0 (by 0.02)"; "" if none is violated.
  std::string worst_row;
};

/// Options of PlanTrajectory (on top of the spec's).
struct PlannerOptions {
  std::string solver;        ///< backend name; "" = the spec's
  double tolerance = 0.0;    ///< feasibility tolerance (scaled units); 0 = the spec's
  double max_seconds = 0.0;  ///< wall-clock budget of all solves; 0 = the spec's
  /// IPOPT's linear solver (CommonSolverOptions::ipopt_linear_solver); "" = the spec's
  std::string ipopt_linear_solver;
  /// Seed from an earlier plan: its point (resampled if N differs) and, if it stores
  /// multipliers for the same problem structure (TrajectoryProblem::StructureHash), its duals.
  const Plan* warm_start = nullptr;
  /// Called per iteration; return false to stop (the best point is kept, marked unsolved).
  std::function<bool(const PlanProgress&)> progress;
  /// Fill PlanProgress::worst_row (one extra constraint evaluation per iteration).
  bool name_worst_row = false;
  /// Called with each warning as soon as it is found, before the solve (also kept in
  /// PlanResult::warnings): robot collision pairs within their clearance at the nominal
  /// posture (planning/close_collision_pairs.h).
  std::function<void(const std::string&)> warning;
};

/// Where the wall time of PlanTrajectory went (s; summed over homotopy stages).
struct PlanTimings {
  double guess = 0.0;   ///< IK postures of the initial guess (planning/trajectory_guess.h)
  double build = 0.0;   ///< the rest of building the problem (terms, bounds, costs, Finalize)
  double solve = 0.0;   ///< the solver (its own time and our evaluation callbacks)
  double report = 0.0;  ///< the plan of the final point and the planner's violation report
  double check = 0.0;   ///< the independent check (planning/plan_check.h)
};

/// The outcome of PlanTrajectory.
struct PlanResult {
  Plan plan;                   ///< the final point (always filled when a problem was built)
  SolveResult solve;           ///< the last stage's solver result
  PlanCheckReport check;       ///< the independent check of `plan`
  ViolationReport violations;  ///< the planner's own rows at the final point (worst first)
  bool solved = false;         ///< solver converged and the check passed
  int num_variables = 0;
  int num_constraints = 0;
  int total_iterations = 0;
  double total_seconds = 0.0;
  /// True if the warm-start plan's multipliers matched this problem's structure and seeded
  /// the solve (a primal-dual warm start); false for a cold or primal-only start.
  bool dual_warm_start = false;
  PlanTimings timings;
  /// Why it is not solved ("" if solved): the solver's status and the worst rows.
  std::string failure;
  /// Warnings about the spec found while building (PlannerOptions::warning).
  std::vector<std::string> warnings;
};

/// Plans `spec`. Never reports solved without the checker's verdict.
/// @throws SpecError for a bad spec entry, std::invalid_argument for a bad option.
PlanResult PlanTrajectory(const TrajectorySpec& spec, const ConstraintRegistry& registry,
                          const PlannerOptions& options = {});

}  // namespace wbp
