#include "solvers/solver.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <string>

namespace wbp {

const char* ToString(SolveStatus status) {
  switch (status) {
    case SolveStatus::kSolved:
      return "solved";
    case SolveStatus::kInfeasible:
      return "infeasible";
    case SolveStatus::kIterationLimit:
      return "iteration limit";
    case SolveStatus::kTimeLimit:
      return "time limit";
    case SolveStatus::kCancelled:
      return "cancelled";
    case SolveStatus::kNumericalError:
      return "numerical error";
    case SolveStatus::kInvalidProblem:
      return "invalid problem";
    case SolveStatus::kNotBuilt:
      return "backend not built";
  }
  return "unknown";
}

const char* ToString(MultiplierSource source) {
  switch (source) {
    case MultiplierSource::kNone:
      return "none";
    case MultiplierSource::kSolver:
      return "solver";
    case MultiplierSource::kLeastSquares:
      return "least squares";
  }
  return "unknown";
}

WarmStart WarmStart::FromResult(const SolveResult& result) {
  WarmStart start;
  start.x = result.x;
  start.constraint_multipliers = result.constraint_multipliers;
  start.lower_bound_multipliers = result.lower_bound_multipliers;
  start.upper_bound_multipliers = result.upper_bound_multipliers;
  start.quaternion_multipliers = result.quaternion_multipliers;
  return start;
}

SolveLimits SolveLimits::WithinSeconds(double seconds) {
  SolveLimits limits;
  const auto now = Clock::now();
  // Past ~1e9 s the conversion would overflow; such a budget is no limit.
  if (std::isfinite(seconds) && seconds < 1e9)
    limits.deadline = now + std::chrono::duration_cast<Clock::duration>(
                                std::chrono::duration<double>(std::max(seconds, 0.0)));
  return limits;
}

SolveResult Solver::Solve(Problem& problem, const Eigen::VectorXd& x0) {
  WarmStart start;
  start.x = x0;
  return Solve(problem, start, SolveLimits());
}

SolveResult Solver::Solve(Problem& problem, const WarmStart& start, const SolveLimits& limits) {
  SolveResult invalid;
  invalid.solver = name();
  invalid.status = SolveStatus::kInvalidProblem;
  try {
    if (!problem.finalized()) problem.Finalize();
  } catch (const std::exception& e) {
    invalid.message = name() + ": Problem::Finalize: " + e.what();
    return invalid;
  }
  const auto check = [&](const Eigen::VectorXd& v, const char* what, size_t expected) {
    if (v.size() == 0 || v.size() == static_cast<Eigen::Index>(expected)) return true;
    invalid.message = name() + ": the warm start's " + what + " has size " +
                      std::to_string(v.size()) + ", expected " + std::to_string(expected) +
                      " (or empty)";
    return false;
  };
  const size_t n = static_cast<size_t>(problem.num_variables());
  if (start.x.size() != 0 && start.x.size() != static_cast<Eigen::Index>(n)) {
    invalid.message = name() + ": initial point has size " + std::to_string(start.x.size()) +
                      ", expected " + std::to_string(n);
    return invalid;
  }
  if (!check(start.constraint_multipliers, "constraint_multipliers",
             static_cast<size_t>(problem.num_constraints())) ||
      !check(start.lower_bound_multipliers, "lower_bound_multipliers", n) ||
      !check(start.upper_bound_multipliers, "upper_bound_multipliers", n) ||
      !check(start.quaternion_multipliers, "quaternion_multipliers",
             problem.unit_quaternion_offsets().size()))
    return invalid;
  try {
    return DoSolve(problem, start, limits);
  } catch (const std::exception& e) {
    // Every backend catches its own failures; this keeps the promise that Solve never throws
    // should one slip through.
    invalid.status = SolveStatus::kNumericalError;
    invalid.message = name() + ": unexpected exception: " + e.what();
    return invalid;
  }
}

bool CommonSolverOptions::Validate(std::string* error) const {
  auto fail = [&](const std::string& message) {
    if (error) *error = message;
    return false;
  };
  if (max_iterations <= 0) return fail("max_iterations must be positive");
  if (!(max_seconds > 0.0)) return fail("max_seconds must be positive");
  if (!(feasibility_tolerance > 0.0) || !std::isfinite(feasibility_tolerance))
    return fail("feasibility_tolerance must be positive and finite");
  if (!(optimality_tolerance > 0.0) || !std::isfinite(optimality_tolerance))
    return fail("optimality_tolerance must be positive and finite");
  if (blas_threads < 0) return fail("blas_threads must be 0 (leave the BLAS alone) or positive");
  if (!(jacobian_regularization >= 0.0) || !std::isfinite(jacobian_regularization))
    return fail("jacobian_regularization must be >= 0 and finite");
  if (warm_start_newton_iterations < 0)
    return fail("warm_start_newton_iterations must be >= 0 (0: IPOPT alone)");
  static const char* const kLinearSolvers[] = {"ldl",  "mumps", "ma27",    "ma57", "ma77",
                                               "ma86", "ma97",  "pardiso", "wsmp"};
  if (std::find(std::begin(kLinearSolvers), std::end(kLinearSolvers), ipopt_linear_solver) ==
      std::end(kLinearSolvers))
    return fail(
        "ipopt_linear_solver must be \"ldl\" (wbp's), \"mumps\" or another of IPOPT's "
        "linear_solver values (ma27, ma57, ma77, ma86, ma97, pardiso, wsmp), got \"" +
        ipopt_linear_solver + "\"");
  return true;
}

}  // namespace wbp
