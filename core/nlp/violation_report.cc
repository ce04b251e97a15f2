#include "core/nlp/violation_report.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace wbp {
namespace {

double Violation(double value, double lower, double upper) {
  if (std::isnan(value)) return std::numeric_limits<double>::infinity();
  return std::max(0.0, std::max(lower - value, value - upper));
}

bool Worse(const RowViolation& a, const RowViolation& b) {
  if (a.violation != b.violation) return a.violation > b.violation;
  return a.index < b.index;
}

/// "name = value > upper u (by v)" or "< lower l".
std::string Describe(const RowViolation& row) {
  std::ostringstream out;
  out << row.name << " = " << row.value;
  if (std::isnan(row.value))
    out << " (not a number)";
  else if (row.value > row.upper)
    out << " > upper " << row.upper << " (by " << row.violation << ")";
  else if (row.value < row.lower)
    out << " < lower " << row.lower << " (by " << row.violation << ")";
  else
    out << " in [" << row.lower << ", " << row.upper << "]";
  return out.str();
}

}  // namespace

ViolationReport MakeViolationReport(Problem& problem, const Eigen::Ref<const Eigen::VectorXd>& x,
                                    double tolerance, int rows_per_block, int max_rows) {
  if (!problem.finalized()) problem.Finalize();
  if (x.size() != problem.num_variables())
    throw std::invalid_argument("MakeViolationReport: x has size " + std::to_string(x.size()) +
                                ", the problem has " + std::to_string(problem.num_variables()) +
                                " variables");
  ViolationReport report;
  report.tolerance = tolerance;
  Eigen::VectorXd g(problem.num_constraints());
  problem.EvaluateConstraints(x, g);
  const Eigen::VectorXd& lower = problem.g_lower();
  const Eigen::VectorXd& upper = problem.g_upper();

  std::vector<RowViolation> all_rows;
  for (const Problem::ConstraintBinding& binding : problem.constraints()) {
    ConstraintBlockViolation block;
    block.name = binding.constraint->name();
    block.first_row = binding.first_row;
    block.num_rows = binding.constraint->num_rows();
    std::vector<RowViolation> rows;
    for (int r = 0; r < block.num_rows; ++r) {
      const int row = block.first_row + r;
      const double violation = Violation(g[row], lower[row], upper[row]);
      block.max_violation = std::max(block.max_violation, violation);
      if (violation > tolerance)
        rows.push_back(
            {binding.constraint->row_name(r), row, g[row], lower[row], upper[row], violation});
    }
    std::sort(rows.begin(), rows.end(), Worse);
    all_rows.insert(all_rows.end(), rows.begin(), rows.end());
    if (static_cast<int>(rows.size()) > rows_per_block) rows.resize(std::max(rows_per_block, 0));
    block.worst_rows = std::move(rows);
    report.max_constraint_violation =
        std::max(report.max_constraint_violation, block.max_violation);
    report.blocks.push_back(std::move(block));
  }
  std::sort(all_rows.begin(), all_rows.end(), Worse);
  if (static_cast<int>(all_rows.size()) > max_rows) all_rows.resize(std::max(max_rows, 0));
  report.worst_rows = std::move(all_rows);

  const Eigen::VectorXd& x_lower = problem.x_lower();
  const Eigen::VectorXd& x_upper = problem.x_upper();
  for (int i = 0; i < problem.num_variables(); ++i) {
    const double violation = Violation(x[i], x_lower[i], x_upper[i]);
    report.max_bound_violation = std::max(report.max_bound_violation, violation);
    const bool at_bound =
        x[i] <= x_lower[i] + tolerance || x[i] >= x_upper[i] - tolerance || std::isnan(x[i]);
    if (at_bound)
      report.variables_at_bounds.push_back(
          {problem.variable_name(i), i, x[i], x_lower[i], x_upper[i], violation});
  }
  std::sort(report.variables_at_bounds.begin(), report.variables_at_bounds.end(), Worse);
  if (static_cast<int>(report.variables_at_bounds.size()) > max_rows)
    report.variables_at_bounds.resize(std::max(max_rows, 0));
  report.max_violation = std::max(report.max_constraint_violation, report.max_bound_violation);
  return report;
}

std::string ViolationReport::Summary(int max_items) const {
  std::vector<const RowViolation*> items;
  for (const RowViolation& row : worst_rows) items.push_back(&row);
  for (const RowViolation& variable : variables_at_bounds)
    if (variable.violation > tolerance) items.push_back(&variable);
  std::stable_sort(items.begin(), items.end(), [](const RowViolation* a, const RowViolation* b) {
    return a->violation > b->violation;
  });
  if (items.empty())
    return "no constraint or bound violated by more than " + std::to_string(tolerance);
  std::string text;
  for (int i = 0; i < static_cast<int>(items.size()) && i < max_items; ++i) {
    if (i > 0) text += "; ";
    text += Describe(*items[i]);
  }
  if (static_cast<int>(items.size()) > max_items)
    text += "; ... (" + std::to_string(items.size() - max_items) + " more)";
  return text;
}

std::string ViolationReport::ToText() const {
  std::ostringstream out;
  out << "max violation " << max_violation << " (constraints " << max_constraint_violation
      << ", variable bounds " << max_bound_violation << "), tolerance " << tolerance << "\n";
  int violated_blocks = 0;
  for (const ConstraintBlockViolation& block : blocks) {
    if (block.max_violation <= tolerance) continue;
    ++violated_blocks;
    out << "  constraint '" << block.name << "' (rows " << block.first_row << ".."
        << block.first_row + block.num_rows - 1 << "): max violation " << block.max_violation
        << "\n";
    for (const RowViolation& row : block.worst_rows) out << "    " << Describe(row) << "\n";
  }
  if (violated_blocks == 0) out << "  no constraint block violated\n";
  if (!variables_at_bounds.empty()) {
    out << "  variables at or beyond their bounds:\n";
    for (const RowViolation& variable : variables_at_bounds)
      out << "    " << Describe(variable) << "\n";
  }
  return out.str();
}

}  // namespace wbp
