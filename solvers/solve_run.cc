#include "solvers/solve_run.h"

#include <cmath>
#include <exception>
#include <limits>
#include <sstream>
#include <utility>

#include "solvers/unit_quaternion_rows.h"

namespace wbp {
namespace {

std::string Seconds(double seconds) {
  std::ostringstream out;
  out << seconds;
  return out.str();
}

}  // namespace

SolveRun::SolveRun(std::string backend, const CommonSolverOptions& options,
                   const SolveLimits& limits)
    : backend_(std::move(backend)), options_(options), start_(Clock::now()) {
  deadline_ = Clock::time_point::max();
  if (std::isfinite(options.max_seconds) && options.max_seconds > 0.0 && options.max_seconds < 1e9)
    deadline_ = start_ + std::chrono::duration_cast<Clock::duration>(
                             std::chrono::duration<double>(options.max_seconds));
  if (limits.deadline < deadline_) {
    deadline_ = limits.deadline;
    deadline_from_caller_ = true;
  }
}

double SolveRun::ElapsedSeconds() const {
  return std::chrono::duration<double>(Clock::now() - start_).count();
}

double SolveRun::SecondsLeft() const {
  if (deadline_ == Clock::time_point::max()) return 1e9;
  return std::chrono::duration<double>(deadline_ - Clock::now()).count();
}

bool SolveRun::OnIteration(IterationInfo info) {
  if (stop_ != Stop::kNone) return false;
  if (PastDeadline()) {
    NoteTimeLimit(info.iteration);
    return false;
  }
  if (!options_.callback) return true;
  info.elapsed_seconds = ElapsedSeconds();
  try {
    if (options_.callback(info)) return true;
    stop_ = Stop::kCallbackFalse;
    stop_message_ =
        "the iteration callback asked to stop at iteration " + std::to_string(info.iteration);
  } catch (const std::exception& e) {
    stop_ = Stop::kCallbackThrew;
    stop_message_ = "the iteration callback threw at iteration " + std::to_string(info.iteration) +
                    ": " + e.what();
  } catch (...) {
    stop_ = Stop::kCallbackThrew;
    stop_message_ = "the iteration callback threw a non-standard exception at iteration " +
                    std::to_string(info.iteration);
  }
  return false;
}

void SolveRun::NoteTimeLimit(int iteration) {
  if (stop_ != Stop::kNone) return;
  stop_ = Stop::kTimeLimit;
  stop_message_ = TimeLimitCause() + " at iteration " + std::to_string(iteration);
}

SolveStatus SolveRun::StopStatus() const {
  switch (stop_) {
    case Stop::kTimeLimit:
      return SolveStatus::kTimeLimit;
    case Stop::kCallbackFalse:
    case Stop::kCallbackThrew:
      return SolveStatus::kCancelled;
    case Stop::kNone:
      break;
  }
  return SolveStatus::kSolved;
}

std::string SolveRun::TimeLimitCause() const {
  if (deadline_from_caller_) return "the caller's deadline (SolveLimits) reached";
  return "max_seconds (" + Seconds(options_.max_seconds) + " s) reached";
}

std::string SolveRun::IterationLimitCause() const {
  return "max_iterations (" + std::to_string(options_.max_iterations) + ") reached";
}

bool SolveRun::EvaluateFinalPoint(Problem& problem, SolveResult* result, std::string* error) {
  try {
    result->cost = problem.EvaluateCost(result->x, nullptr);
    result->max_violation = MaxViolationWithQuaternions(problem, result->x);
  } catch (const std::exception& e) {
    result->cost = std::numeric_limits<double>::quiet_NaN();
    result->max_violation = std::numeric_limits<double>::infinity();
    *error = std::string("evaluating the final point threw: ") + e.what();
    return false;
  }
  if (!std::isfinite(result->cost)) {
    *error = "the cost is not finite at the final point";
    return false;
  }
  return true;
}

SolveResult SolveRun::Finish(SolveResult result, SolveStatus status,
                             const std::string& cause) const {
  result.status = status;
  result.solver = backend_;
  result.message = backend_ + ": " + cause;
  result.wall_seconds = ElapsedSeconds();
  return result;
}

std::string DescribeNonFiniteAt(Problem& problem, const Eigen::Ref<const Eigen::VectorXd>& x,
                                const std::string& fallback) {
  std::string where;
  try {
    where = problem.DescribeNonFinite(x);
  } catch (const std::exception& e) {
    where.clear();
  }
  return "non-finite value in " + (where.empty() ? fallback : where);
}

}  // namespace wbp
