#pragma once
/// @file
/// The common interface of wbp's NLP solver backends (NLopt SLSQP, Ceres, IPOPT) and their
/// result. Each backend has a typed options struct with defaults and `Validate`. Solver state
/// lives in the instance: two instances solve two problems at once in two threads.

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/nlp/problem.h"

namespace wbp {

/// How a solve ended.
enum class SolveStatus {
  kSolved,
  kInfeasible,
  kIterationLimit,
  kTimeLimit,
  kCancelled,
  kNumericalError,
  kInvalidProblem,
  kNotBuilt,  ///< The backend was disabled at build time (CMake option off).
};
/// "solved", "infeasible", "iteration limit", ...
const char* ToString(SolveStatus status);

/// What an iteration callback sees.
struct IterationInfo {
  int iteration = 0;
  double cost = 0.0;
  double max_violation = 0.0;
  double elapsed_seconds = 0.0;
};
/// Called once per solver iteration; return false to stop the solve (status kCancelled).
using IterationCallback = std::function<bool(const IterationInfo&)>;

/// The outcome of a solve.
struct SolveResult {
  SolveStatus status = SolveStatus::kInvalidProblem;
  std::string solver;   ///< Backend name.
  std::string message;  ///< Why it ended, in the backend's and our words.
  Eigen::VectorXd x;    ///< Best point found (size num_variables, or empty if none).
  double cost = 0.0;
  double max_violation = 0.0;
  int iterations = 0;
  int function_evaluations = 0;
  double wall_seconds = 0.0;

  bool ok() const { return status == SolveStatus::kSolved; }
};

/// Options common to every backend.
struct CommonSolverOptions {
  int max_iterations = 1000;
  double max_seconds = 60.0;
  /// A point counts as feasible when every bound is met within this (constraint units).
  double feasibility_tolerance = 1e-6;
  /// Relative tolerance on the cost / optimality.
  double optimality_tolerance = 1e-8;
  IterationCallback callback;
  /// Fills `error` and returns false if an option is out of range.
  bool Validate(std::string* error) const;
};

/// A solver backend. Solve never throws for a bad problem or a failed solve: it reports it in
/// the result (kInvalidProblem with a message, kNumericalError for NaN, ...).
class Solver {
 public:
  virtual ~Solver() = default;
  virtual std::string name() const = 0;
  /// Solves from `x0` (problem.x_initial() if empty). Finalizes the problem if needed.
  virtual SolveResult Solve(Problem& problem, const Eigen::VectorXd& x0 = Eigen::VectorXd()) = 0;
};

/// Names of the backends compiled into this build ("slsqp", "ceres", "ipopt",
/// "ceres+slsqp", "ceres+ipopt").
std::vector<std::string> AvailableSolvers();
/// Creates a backend with default options by name. @throws std::invalid_argument for an
/// unknown name, listing the known ones; a known backend not built returns a solver whose
/// Solve reports kNotBuilt.
std::unique_ptr<Solver> MakeSolver(const std::string& name, const CommonSolverOptions& common = {});

}  // namespace wbp
