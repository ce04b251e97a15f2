#include "solvers/pipeline_solver.h"

#include <algorithm>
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
                               std::unique_ptr<Solver> optimizer, double max_seconds)
    : feasibility_(std::move(feasibility)),
      optimizer_(std::move(optimizer)),
      max_seconds_(max_seconds) {
  if (!feasibility_ || !optimizer_)
    throw std::invalid_argument(
        "PipelineSolver: both the feasibility and the optimizer "
        "solver must be non-null");
  if (!(max_seconds_ > 0.0))
    throw std::invalid_argument("PipelineSolver: max_seconds must be positive, got " +
                                std::to_string(max_seconds_));
}

std::string PipelineSolver::name() const { return feasibility_->name() + "+" + optimizer_->name(); }

SolveResult PipelineSolver::DoSolve(Problem& problem, const WarmStart& start,
                                    const SolveLimits& limits) {
  // One deadline for both stages.
  SolveLimits shared = SolveLimits::WithinSeconds(max_seconds_);
  const bool own_deadline = shared.deadline <= limits.deadline;
  shared.deadline = std::min(shared.deadline, limits.deadline);
  const auto time_limit_cause = [&] {
    std::ostringstream out;
    if (own_deadline) {
      out << "max_seconds (" << max_seconds_ << " s) reached by both stages together";
    } else {
      out << "the caller's deadline (SolveLimits) reached";
    }
    return out.str();
  };

  stage_results_.clear();
  stage_results_.reserve(2);  // `first` below must stay valid across the second push_back.
  if (start.near_solution) {
    // A start near an answer is feasible or nearly so already: a feasibility stage only moves
    // it away from the optimum (and loses the multipliers' match), so the optimizer starts
    // from it directly.
    stage_results_.push_back(optimizer_->Solve(problem, start, shared));
    const SolveResult& only = stage_results_.back();
    SolveResult result = only;
    result.solver = name();
    result.message = name() + ": stage 1 (" + feasibility_->name() +
                     ") skipped: the start is near a solution; stage 2: " + Describe(only) + ": " +
                     only.message;
    if (result.status == SolveStatus::kTimeLimit) result.message += "; " + time_limit_cause();
    return result;
  }
  WarmStart primal;
  primal.x = start.x;
  stage_results_.push_back(feasibility_->Solve(problem, primal, shared));
  const SolveResult& first = stage_results_.front();
  const bool out_of_time = SolveLimits::Clock::now() >= shared.deadline;
  if (first.status == SolveStatus::kCancelled || first.status == SolveStatus::kNotBuilt ||
      first.status == SolveStatus::kInvalidProblem || out_of_time) {
    SolveResult result = first;
    result.solver = name();
    if (out_of_time && first.status == SolveStatus::kSolved) {
      // A feasible point, but no time left to optimise it.
      result.status = SolveStatus::kTimeLimit;
    }
    result.message = name() + ": stage 1: " + Describe(first) + ": " + first.message +
                     "; stage 2 (" + optimizer_->name() + ") not run" +
                     (out_of_time ? ": " + time_limit_cause() : "");
    return result;
  }
  // An infeasible or unfinished first stage still usually moves closer to the feasible set;
  // only a point that failed numerically is not worth starting from.
  const bool use_point =
      first.x.size() == problem.num_variables() && first.status != SolveStatus::kNumericalError;
  WarmStart seed = start;
  if (use_point) seed.x = first.x;
  stage_results_.push_back(optimizer_->Solve(problem, seed, shared));
  const SolveResult& second = stage_results_.back();

  SolveResult result = second;
  result.solver = name();
  result.iterations = first.iterations + second.iterations;
  result.function_evaluations = first.function_evaluations + second.function_evaluations;
  result.wall_seconds = first.wall_seconds + second.wall_seconds;
  result.message = name() + ": stage 1: " + Describe(first) + "; stage 2: " + Describe(second) +
                   ": " + second.message;
  if (result.status == SolveStatus::kTimeLimit) result.message += "; " + time_limit_cause();
  return result;
}

}  // namespace wbp
