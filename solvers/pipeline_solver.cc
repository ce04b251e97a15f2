#include "solvers/pipeline_solver.h"

#include <sstream>
#include <stdexcept>
#include <utility>

namespace wbp {
namespace {

std::string Describe(const SolveResult& r) {
  std::ostringstream out;
  out << r.solver << " " << ToString(r.status) << " after " << r.iterations << " iterations in "
      << r.wall_seconds << " s (max violation " << r.max_violation << ")";
  return out.str();
}

}  // namespace

PipelineSolver::PipelineSolver(std::unique_ptr<Solver> feasibility,
                               std::unique_ptr<Solver> optimizer)
    : feasibility_(std::move(feasibility)), optimizer_(std::move(optimizer)) {
  if (!feasibility_ || !optimizer_)
    throw std::invalid_argument(
        "PipelineSolver: both the feasibility and the optimizer "
        "solver must be non-null");
}

std::string PipelineSolver::name() const { return feasibility_->name() + "+" + optimizer_->name(); }

SolveResult PipelineSolver::Solve(Problem& problem, const Eigen::VectorXd& x0) {
  stage_results_.clear();
  stage_results_.reserve(2);  // `first` below must stay valid across the second push_back.
  stage_results_.push_back(feasibility_->Solve(problem, x0));
  const SolveResult& first = stage_results_.front();
  if (first.status == SolveStatus::kCancelled || first.status == SolveStatus::kNotBuilt ||
      first.status == SolveStatus::kInvalidProblem) {
    SolveResult result = first;
    result.solver = name();
    result.message = "stage 1: " + Describe(first) + ": " + first.message + "; stage 2 (" +
                     optimizer_->name() + ") not run";
    return result;
  }
  // An infeasible or unfinished first stage still usually moves closer to the feasible set;
  // only a point that failed numerically is not worth starting from.
  const bool use_point =
      first.x.size() == problem.num_variables() && first.status != SolveStatus::kNumericalError;
  const Eigen::VectorXd seed = use_point ? first.x : x0;
  stage_results_.push_back(optimizer_->Solve(problem, seed));
  const SolveResult& second = stage_results_.back();

  SolveResult result = second;
  result.solver = name();
  result.iterations = first.iterations + second.iterations;
  result.function_evaluations = first.function_evaluations + second.function_evaluations;
  result.wall_seconds = first.wall_seconds + second.wall_seconds;
  result.message =
      "stage 1: " + Describe(first) + "; stage 2: " + Describe(second) + ": " + second.message;
  return result;
}

}  // namespace wbp
