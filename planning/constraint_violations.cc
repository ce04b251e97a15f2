#include "planning/constraint_violations.h"

#include <cmath>
#include <limits>

namespace wbp {
namespace {

double RowViolation(double value, double lower, double upper) {
  // A NaN or infinite value is never within its bounds: +Inf under an upper bound of +Inf
  // would otherwise read as satisfied (max(0, -inf, inf - inf) = 0).
  if (!std::isfinite(value)) return std::numeric_limits<double>::infinity();
  return std::max({0.0, lower - value, value - upper});
}

}  // namespace

std::vector<ConstraintViolation> ConstraintViolations(Problem& problem, const Eigen::VectorXd& x) {
  Eigen::VectorXd g(problem.num_constraints());
  problem.EvaluateConstraints(x, g);
  std::vector<ConstraintViolation> out;
  for (const Problem::ConstraintBinding& binding : problem.constraints()) {
    ConstraintViolation v;
    v.name = binding.constraint->name();
    v.num_rows = binding.constraint->num_rows();
    for (int r = 0; r < v.num_rows; ++r) {
      const int row = binding.first_row + r;
      const double violation = RowViolation(g[row], problem.g_lower()[row], problem.g_upper()[row]);
      if (violation > v.max_violation) {
        v.max_violation = violation;
        v.worst_row = problem.constraint_row_name(row);
      }
    }
    out.push_back(v);
  }
  ConstraintViolation bounds;
  bounds.name = "variable bounds";
  bounds.num_rows = problem.num_variables();
  for (int i = 0; i < problem.num_variables(); ++i) {
    const double violation = RowViolation(x[i], problem.x_lower()[i], problem.x_upper()[i]);
    if (violation > bounds.max_violation) {
      bounds.max_violation = violation;
      bounds.worst_row = problem.variable_name(i);
    }
  }
  out.push_back(bounds);
  return out;
}

}  // namespace wbp
