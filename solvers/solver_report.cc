#include "solvers/solver_report.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>
#include <vector>

namespace wbp {
namespace {

struct Violation {
  double amount = 0.0;
  std::string name;
  double value = 0.0;
  double lower = 0.0;
  double upper = 0.0;
};

// How far `value` is outside [lower, upper]; +inf for NaN.
double Excess(double value, double lower, double upper) {
  if (std::isnan(value)) return std::numeric_limits<double>::infinity();
  return std::max({0.0, lower - value, value - upper});
}

}  // namespace

std::string DescribeWorstViolations(Problem& problem, const Eigen::VectorXd& x, double tolerance,
                                    int max_entries) {
  std::vector<Violation> violations;
  Eigen::VectorXd g(problem.num_constraints());
  problem.EvaluateConstraints(x, g);
  for (int r = 0; r < g.size(); ++r) {
    const double excess = Excess(g[r], problem.g_lower()[r], problem.g_upper()[r]);
    if (excess > tolerance)
      violations.push_back({excess, problem.constraint_row_name(r), g[r], problem.g_lower()[r],
                            problem.g_upper()[r]});
  }
  for (int i = 0; i < x.size(); ++i) {
    const double excess = Excess(x[i], problem.x_lower()[i], problem.x_upper()[i]);
    if (excess > tolerance)
      violations.push_back(
          {excess, problem.variable_name(i), x[i], problem.x_lower()[i], problem.x_upper()[i]});
  }
  std::ostringstream out;
  if (violations.empty()) {
    out << "no violation above " << tolerance;
    return out.str();
  }
  const int shown = std::min<int>(max_entries, static_cast<int>(violations.size()));
  std::partial_sort(violations.begin(), violations.begin() + shown, violations.end(),
                    [](const Violation& a, const Violation& b) { return a.amount > b.amount; });
  out << violations.size() << " violation(s) above " << tolerance << ", worst:";
  for (int k = 0; k < shown; ++k) {
    const Violation& v = violations[k];
    out << (k ? "; " : " ") << v.name << " = " << v.value << " not in [" << v.lower << ", "
        << v.upper << "] (by " << v.amount << ")";
  }
  return out.str();
}

}  // namespace wbp
