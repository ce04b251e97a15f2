#include "solvers/solver.h"

#include <cmath>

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
  return true;
}

}  // namespace wbp
