#pragma once
/// @file
/// The bookkeeping of one Solve call that every backend shares: the clock and the deadline,
/// the iteration callback (a false return or an exception stops the solve), and finishing the
/// result in one form (final evaluation inside a try, max violation with the |q|^2 = 1 rows,
/// status and a "<backend>: <cause>" message).

#include <Eigen/Core>
#include <chrono>
#include <string>

#include "solvers/solver.h"

namespace wbp {

/// One Solve call of one backend. Created at the start of DoSolve; not shared between threads.
class SolveRun {
 public:
  using Clock = std::chrono::steady_clock;
  /// Why OnIteration asked to stop.
  enum class Stop { kNone, kCallbackFalse, kCallbackThrew, kTimeLimit };

  /// Starts the clock. The deadline is the earlier of limits.deadline and now + max_seconds.
  SolveRun(std::string backend, const CommonSolverOptions& options, const SolveLimits& limits);

  const std::string& backend() const { return backend_; }
  /// Seconds since the start.
  double ElapsedSeconds() const;
  /// Seconds until the deadline (<= 0 once it has passed; large if there is none).
  double SecondsLeft() const;
  bool PastDeadline() const { return Clock::now() >= deadline_; }
  Clock::time_point deadline() const { return deadline_; }

  /// Called by the backend once per iteration: stops (returns false) once the deadline has
  /// passed, else runs the user's callback with `info` (elapsed_seconds filled in) and stops
  /// if it returns false or throws. The first stop is kept in stop() / StopMessage().
  bool OnIteration(IterationInfo info);
  /// Records a stop for the time limit (a backend that learns it from its own clock).
  void NoteTimeLimit(int iteration);
  Stop stop() const { return stop_; }
  /// kTimeLimit for a time stop, kCancelled for a callback stop, kSolved (unused) otherwise.
  SolveStatus StopStatus() const;
  /// The cause of the stop, e.g. "the iteration callback threw at iteration 3: boom",
  /// "the iteration callback asked to stop at iteration 2", "max_seconds (0.5 s) reached at
  /// iteration 7" ("" without a stop).
  const std::string& StopMessage() const { return stop_message_; }
  /// "max_seconds (X s) reached" or "the caller's deadline (SolveLimits) reached", whichever
  /// deadline is the earlier.
  std::string TimeLimitCause() const;
  /// "max_iterations (N) reached".
  std::string IterationLimitCause() const;

  /// Sets result->cost and result->max_violation (|q|^2 = 1 rows included) at result->x,
  /// inside a try. Returns false with *error = "evaluating the final point threw: ..." (cost
  /// NaN, violation infinite) if an evaluation throws, or "the cost is not finite at the final
  /// point" if it is not finite.
  static bool EvaluateFinalPoint(Problem& problem, SolveResult* result, std::string* error);
  /// Completes `result`: status, message "<backend>: <cause>", solver name and wall time.
  SolveResult Finish(SolveResult result, SolveStatus status, const std::string& cause) const;

 private:
  std::string backend_;
  const CommonSolverOptions& options_;
  Clock::time_point start_;
  Clock::time_point deadline_;
  bool deadline_from_caller_ = false;
  Stop stop_ = Stop::kNone;
  std::string stop_message_;
};

/// "non-finite value in <where>" naming the first term, row and variable whose value or
/// derivative is not finite at x (Problem::DescribeNonFinite), or `fallback` if that names
/// nothing or throws. Allocates: for messages.
std::string DescribeNonFiniteAt(Problem& problem, const Eigen::Ref<const Eigen::VectorXd>& x,
                                const std::string& fallback);

}  // namespace wbp
