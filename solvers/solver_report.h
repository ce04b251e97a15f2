#pragma once
/// @file
/// Text for solver result messages: which rows and bounds a point violates most.

#include <Eigen/Core>
#include <string>

#include "core/nlp/problem.h"

namespace wbp {

/// "worst violations: row_name = 1.2 (bounds [0, 1]) by 0.2; x[3] = ... " listing at most
/// `max_entries` constraint rows and variable bounds violated by more than `tolerance` at x,
/// worst first; "no violation above <tolerance>" if there is none. @pre problem is finalized.
std::string DescribeWorstViolations(Problem& problem, const Eigen::VectorXd& x, double tolerance,
                                    int max_entries = 5);

}  // namespace wbp
