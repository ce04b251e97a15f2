#pragma once
/// @file
/// Two solvers in sequence as one Solver: a feasibility stage (Ceres) whose point seeds an
/// optimisation stage (SLSQP or IPOPT).

#include <memory>
#include <string>
#include <vector>

#include "solvers/solver.h"

namespace wbp {

/// Runs `feasibility` from x0, then `optimizer` from the feasibility stage's point (from x0
/// again if that stage produced no point or failed numerically). The result is the optimizer's
/// result, with iterations, evaluations and wall time summed over both stages and a message
/// naming each stage's status, iterations and time; stage_results() keeps both in full.
class PipelineSolver : public Solver {
 public:
  /// @throws std::invalid_argument if either solver is null.
  PipelineSolver(std::unique_ptr<Solver> feasibility, std::unique_ptr<Solver> optimizer);
  /// "<feasibility>+<optimizer>", e.g. "ceres+ipopt".
  std::string name() const override;
  SolveResult Solve(Problem& problem, const Eigen::VectorXd& x0 = Eigen::VectorXd()) override;
  /// The results of the stages of the last Solve, in order (the optimizer's is absent if the
  /// first stage was cancelled or the backend is not built).
  const std::vector<SolveResult>& stage_results() const { return stage_results_; }

 private:
  std::unique_ptr<Solver> feasibility_;
  std::unique_ptr<Solver> optimizer_;
  std::vector<SolveResult> stage_results_;
};

}  // namespace wbp
