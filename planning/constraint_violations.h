#pragma once
/// @file
/// How far each constraint block of a problem is from its bounds at a point (for reports).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/nlp/problem.h"

namespace wbp {

/// The violation of one bound constraint block: the largest distance of a row to its bounds
/// (constraint units, 0 if every row is within them) and the row where it occurs.
struct ConstraintViolation {
  std::string name;
  int num_rows = 0;
  double max_violation = 0.0;
  std::string worst_row;  ///< Row name of the largest violation ("" if none).
};

/// One entry per constraint binding of `problem`, in order, at x (size num_variables),
/// plus a final entry "variable bounds" for the bounds on x. NaN rows count as +infinity.
/// @pre problem is finalized.
std::vector<ConstraintViolation> ConstraintViolations(Problem& problem, const Eigen::VectorXd& x);

}  // namespace wbp
