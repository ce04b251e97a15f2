#include "planning/trajectory_planner.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

#include "planning/close_collision_pairs.h"
#include "planning/plan_mirror.h"
#include "planning/trajectory_problem.h"

namespace wbp {
namespace {

bool HasFreeContact(const TrajectorySpec& spec) {
  for (const ContactModel& c : spec.contacts) {
    if (c.free_schedule) return true;
  }
  return false;
}

std::string Format(double value) {
  std::ostringstream out;
  out.precision(3);
  out << value;
  return out.str();
}

}  // namespace

PlanResult PlanTrajectory(const TrajectorySpec& spec, const ConstraintRegistry& registry,
                          const PlannerOptions& options) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  CommonSolverOptions common = spec.solver_options;
  if (options.tolerance > 0) common.feasibility_tolerance = options.tolerance;
  if (options.max_seconds > 0) common.max_seconds = options.max_seconds;
  if (!options.ipopt_linear_solver.empty())
    common.ipopt_linear_solver = options.ipopt_linear_solver;
  std::string error;
  if (!common.Validate(&error)) throw std::invalid_argument("planner options: " + error);
  const std::string solver_name = options.solver.empty() ? spec.solver_name : options.solver;
  const SolveLimits limits = SolveLimits::WithinSeconds(common.max_seconds);

  // Free schedules: one solve per eps of the homotopy, each from the last point.
  std::vector<double> stages = {0.0};
  if (HasFreeContact(spec)) stages = spec.complementarity_eps;

  PlanResult result;
  auto since = [](Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
  };
  Eigen::VectorXd x;
  for (std::size_t s = 0; s < stages.size(); ++s) {
    auto phase = Clock::now();
    TrajectoryProblemOptions build;
    if (HasFreeContact(spec)) build.complementarity_eps = stages[s];
    // The IK postures only seed the first solve of a cold start: a warm start or a later
    // homotopy stage overwrites them.
    build.ik_guess = s == 0 && options.warm_start == nullptr;
    TrajectoryProblem trajectory(spec, registry, build);
    Problem& problem = trajectory.problem();
    problem.Finalize();
    result.timings.guess += trajectory.guess_seconds();
    result.timings.build += since(phase) - trajectory.guess_seconds();
    if (s == 0) {
      const std::vector<CloseCollisionPair> close =
          CloseCollisionPairs(*spec.model, trajectory.collision_pairs(), spec.q_nominal);
      if (!close.empty()) {
        result.warnings.push_back(CloseCollisionPairsWarning(close, "nominal"));
        if (options.warning) options.warning(result.warnings.back());
      }
      for (const PlanPeriodicity& periodic : trajectory.periodicities()) {
        const std::string note = MirrorAsymmetryNote(periodic, *spec.model);
        if (note.empty()) continue;
        result.warnings.push_back(note);
        if (options.warning) options.warning(note);
      }
    }
    if (x.size() == 0) {
      x = options.warm_start ? trajectory.GuessFromPlan(*options.warm_start) : problem.x_initial();
    }
    const std::string stage =
        solver_name + (stages.size() > 1 ? ", eps " + Format(stages[s]) + " N m" : "");
    CommonSolverOptions stage_options = common;
    if (options.progress) {
      stage_options.callback = [&options, &problem, stage,
                                tolerance =
                                    common.feasibility_tolerance](const IterationInfo& info) {
        PlanProgress progress{stage, info, ""};
        const Eigen::VectorXd* point = problem.last_constraint_point();
        if (options.name_worst_row && point) {
          const ViolationReport report = MakeViolationReport(problem, *point, tolerance, 1, 1);
          if (!report.worst_rows.empty()) progress.worst_row = report.Summary(1);
        }
        return options.progress(progress);
      };
    }
    std::unique_ptr<Solver> solver = MakeSolver(solver_name, stage_options);
    WarmStart warm;
    warm.x = x;
    // A re-plan from an earlier plan starts near its answer (IPOPT: a small barrier parameter;
    // the Ceres stage of a pipeline is skipped), from its multipliers too if it has them for
    // this problem's structure (IPOPT's primal-dual warm start).
    warm.near_solution = s == 0 && options.warm_start != nullptr;
    if (warm.near_solution) {
      result.dual_warm_start = trajectory.DualsFromPlan(*options.warm_start, &warm);
    }
    phase = Clock::now();
    result.solve = solver->Solve(problem, warm, limits);
    result.timings.solve += since(phase);
    phase = Clock::now();
    result.total_iterations += result.solve.iterations;
    result.num_variables = problem.num_variables();
    result.num_constraints = problem.num_constraints();
    if (result.solve.x.size() == problem.num_variables()) x = result.solve.x;
    result.plan = trajectory.ToPlan(x);
    if (result.solve.x.size() == problem.num_variables()) {
      result.plan.multipliers = trajectory.MultipliersOf(result.solve);
    }
    result.violations = MakeViolationReport(problem, x, common.feasibility_tolerance, 3, 10);
    result.timings.report += since(phase);
    if (!result.solve.ok()) break;
  }

  const Model& model = *spec.model;
  result.plan.tolerances.feasibility = common.feasibility_tolerance;
  result.plan.solver.backend = solver_name;
  result.plan.solver.status = ToString(result.solve.status);
  result.plan.solver.iterations = result.total_iterations;
  // JSON has no NaN or infinity: a non-finite worst violation (a row that evaluated to NaN or
  // Inf) is recorded as the largest double, so that the failed plan can still be written,
  // marked unsolved.
  result.plan.solver.worst_violation = std::isfinite(result.solve.max_violation)
                                           ? result.solve.max_violation
                                           : std::numeric_limits<double>::max();
  PlanCheckOptions check;
  check.tolerance = common.feasibility_tolerance;
  const auto check_start = Clock::now();
  result.check = CheckPlan(result.plan, model, check);
  result.timings.check = since(check_start);
  result.total_seconds = since(start);
  result.plan.solver.time_seconds = result.total_seconds;
  result.solved = result.solve.ok() && result.check.ok();
  result.plan.solver.solved = result.solved;
  if (!result.solved) {
    std::ostringstream why;
    why << result.solve.message;
    if (!result.violations.feasible()) why << "; worst rows: " << result.violations.Summary(5);
    if (!result.check.ok()) {
      why << "; independent check failed:";
      for (const ResidualCategory& c : result.check.categories) {
        if (c.violated > 0) {
          why << " " << c.name << " " << Format(c.worst) << " " << c.unit << " (knot " << c.knot
              << (c.contact.empty() ? "" : ", " + c.contact) << ")";
        }
      }
    }
    result.failure = why.str();
  }
  return result;
}

}  // namespace wbp
