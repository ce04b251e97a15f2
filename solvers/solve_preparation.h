#pragma once
/// @file
/// The checks every backend makes before it solves, in one place.

#include <Eigen/Core>
#include <string>

#include "core/nlp/problem.h"

namespace wbp {

/// Finalizes `problem` if needed, checks that it has variables and that the start point (x0,
/// or problem.x_initial() when x0 is empty) has one value per variable, and writes it to
/// *start_x. Returns false with *error set to a message for the user otherwise.
bool PrepareProblemForSolve(Problem& problem, const Eigen::VectorXd& x0, Eigen::VectorXd* start_x,
                            std::string* error);

}  // namespace wbp
