#pragma once
/// @file
/// Which constraints and variable bounds a point violates, and by how much, by name: what
/// solvers print when a solve ends infeasible.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/nlp/problem.h"

namespace wbp {

/// One constraint row or variable with its value, bounds and violation (constraint units;
/// 0 when within bounds, +infinity for a NaN value).
struct RowViolation {
  std::string name;  ///< Constraint row name or variable name ("block[i]").
  int index = 0;     ///< Global constraint row or variable index.
  double value = 0.0;
  double lower = 0.0;
  double upper = 0.0;
  double violation = 0.0;
};

/// The violation of one bound constraint block.
struct ConstraintBlockViolation {
  std::string name;  ///< The constraint block's name.
  int first_row = 0;
  int num_rows = 0;
  double max_violation = 0.0;
  /// Its worst rows (at most rows_per_block, largest violation first; only rows > tolerance).
  std::vector<RowViolation> worst_rows;
};

/// Violations of every constraint block and variable bound at one x.
struct ViolationReport {
  double tolerance = 0.0;
  double max_violation = 0.0;  ///< Over constraints and variable bounds (as Problem::MaxViolation).
  double max_constraint_violation = 0.0;
  double max_bound_violation = 0.0;
  /// Every constraint binding, in order of addition.
  std::vector<ConstraintBlockViolation> blocks;
  /// Rows violated by more than the tolerance, over all blocks, worst first (at most max_rows).
  std::vector<RowViolation> worst_rows;
  /// Variables at a bound (within tolerance) or beyond it, worst violation first.
  std::vector<RowViolation> variables_at_bounds;

  /// True if nothing is violated by more than the tolerance.
  bool feasible() const { return max_violation <= tolerance; }
  /// A multi-line table: summary, violated blocks with their worst rows, variables at bounds.
  std::string ToText() const;
  /// One line naming the worst violated rows, e.g.
  /// "c1[0] = 1.2 > upper 1 (by 0.2); x[3] = -0.1 < lower 0 (by 0.1)".
  std::string Summary(int max_items = 5) const;
};

/// Evaluates the constraints at x and collects the violations (> tolerance) by name.
/// Finalizes the problem if needed. @throws std::invalid_argument for a wrongly sized x.
ViolationReport MakeViolationReport(Problem& problem, const Eigen::Ref<const Eigen::VectorXd>& x,
                                    double tolerance = 1e-6, int rows_per_block = 3,
                                    int max_rows = 20);

}  // namespace wbp
