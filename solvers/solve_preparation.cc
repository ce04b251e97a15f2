#include "solvers/solve_preparation.h"

#include <exception>

namespace wbp {

bool PrepareProblemForSolve(Problem& problem, const Eigen::VectorXd& x0, Eigen::VectorXd* start_x,
                            std::string* error) {
  try {
    if (!problem.finalized()) problem.Finalize();
  } catch (const std::exception& e) {
    *error = std::string("Problem::Finalize: ") + e.what();
    return false;
  }
  const int n = problem.num_variables();
  if (n == 0) {
    *error = "the problem has no variables";
    return false;
  }
  *start_x = x0.size() == 0 ? problem.x_initial() : x0;
  if (start_x->size() != n) {
    *error = "initial point has size " + std::to_string(start_x->size()) + ", expected " +
             std::to_string(n);
    return false;
  }
  return true;
}

}  // namespace wbp
