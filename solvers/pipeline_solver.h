#pragma once
/// @file
/// Two solvers in sequence as one Solver: a feasibility stage (Ceres) whose point seeds an
/// optimisation stage (SLSQP or IPOPT).

#include <memory>
#include <string>
#include <vector>

#include "solvers/solver.h"

namespace wbp {

/// Runs `feasibility` from the start's x, then `optimizer` from the feasibility stage's point
/// (from the start's x again if that stage produced no point or failed numerically) and the
/// start's multipliers. The result is the optimizer's result (its multipliers included), with
/// iterations, evaluations and wall time summed over both stages and a message naming each
/// stage's status, iterations and time; stage_results() keeps both in full. Both stages share
/// one deadline: the earlier of the caller's (SolveLimits) and the start + max_seconds, so the
/// pipeline as a whole stays within max_seconds (each stage's own max_seconds still applies).
/// A start marked WarmStart::near_solution (a re-solve after a small change) skips the
/// feasibility stage: the optimizer alone runs from it, multipliers included (on the walking
/// trot re-plan the Ceres stage doubled the iterations, docs/benchmarks.md); stage_results()
/// then holds the optimizer's result only.
class PipelineSolver : public Solver {
 public:
  /// @throws std::invalid_argument if either solver is null or max_seconds is not positive.
  PipelineSolver(std::unique_ptr<Solver> feasibility, std::unique_ptr<Solver> optimizer,
                 double max_seconds = 60.0);
  /// "<feasibility>+<optimizer>", e.g. "ceres+ipopt".
  std::string name() const override;
  /// The results of the stages of the last Solve, in order (the optimizer's is absent if the
  /// first stage was cancelled, the backend is not built or no time was left).
  const std::vector<SolveResult>& stage_results() const { return stage_results_; }

 protected:
  SolveResult DoSolve(Problem& problem, const WarmStart& start, const SolveLimits& limits) override;

 private:
  std::unique_ptr<Solver> feasibility_;
  std::unique_ptr<Solver> optimizer_;
  double max_seconds_;
  std::vector<SolveResult> stage_results_;
};

}  // namespace wbp
