#pragma once
/// @file
/// The common interface of wbp's NLP solver backends (NLopt SLSQP, Ceres, IPOPT) and their
/// result. Each backend has a typed options struct with defaults and `Validate`. Solver state
/// lives in the instance: two instances solve two problems at once in two threads.

#include <Eigen/Core>
#include <chrono>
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
  kCancelled,  ///< The iteration callback returned false or threw (the message says which).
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
/// Called once per solver iteration; return false to stop the solve (status kCancelled). An
/// exception it throws also stops the solve with kCancelled, its what() in the message.
using IterationCallback = std::function<bool(const IterationInfo&)>;

/// Where a backend's multipliers come from.
enum class MultiplierSource {
  kNone,          ///< The backend has none (Ceres; a solve that ended before it had a point).
  kSolver,        ///< The backend's own dual iterate at the returned point (IPOPT).
  kLeastSquares,  ///< Estimated at the returned point from the KKT stationarity (SLSQP).
};
/// "none", "solver", "least squares".
const char* ToString(MultiplierSource source);

/// The outcome of a solve.
///
/// Multipliers follow IPOPT's sign convention. With the Lagrangian
///   L = f(x) + lambda' g(x) + sum_q mu_q (|q|^2 - 1) - z_L' (x - x_lower) + z_U' (x - x_upper),
/// a KKT point satisfies the stationarity
///   grad f(x) + J(x)' lambda + sum_q 2 mu_q q - z_L + z_U = 0
/// with z_L, z_U >= 0 (zero on an inactive or infinite bound) and, per constraint row,
/// lambda_i >= 0 where the row sits on its upper bound, lambda_i <= 0 on its lower bound, free
/// on an equality row, 0 on an inactive row. This lambda is the one Problem::EvaluateHessian
/// takes. mu has one entry per unit quaternion of the problem: the multiplier of the
/// |q|^2 = 1 row that the backends without manifolds add.
struct SolveResult {
  SolveStatus status = SolveStatus::kInvalidProblem;
  std::string solver;  ///< Backend name.
  /// "<backend>: <what ended the solve>[; <details>]", e.g. "slsqp: the iteration callback
  /// threw at iteration 3: <what()>" or "ipopt: Solve_Succeeded after 12 iterations".
  std::string message;
  Eigen::VectorXd x;  ///< Best point found (size num_variables, or empty if none).
  double cost = 0.0;
  double max_violation = 0.0;  ///< Worst violation at x, the |q|^2 = 1 rows included.
  int iterations = 0;
  int function_evaluations = 0;
  double wall_seconds = 0.0;

  /// Where the multipliers below come from; with kNone they are empty.
  MultiplierSource multiplier_source = MultiplierSource::kNone;
  Eigen::VectorXd constraint_multipliers;   ///< lambda, size num_constraints.
  Eigen::VectorXd lower_bound_multipliers;  ///< z_L >= 0, size num_variables.
  Eigen::VectorXd upper_bound_multipliers;  ///< z_U >= 0, size num_variables.
  /// mu, one per entry of Problem::unit_quaternion_offsets().
  Eigen::VectorXd quaternion_multipliers;

  bool ok() const { return status == SolveStatus::kSolved; }
};

/// A primal-dual start for Solve, in SolveResult's sign convention (a previous result's x and
/// multipliers can be passed back as they are). An empty vector means "not given": an empty x
/// starts from problem.x_initial(). Every backend uses x; only IPOPT uses the multipliers
/// (with its warm-start options, see IpoptOptions), when any of them is given; then the missing
/// ones count as 0.
struct WarmStart {
  Eigen::VectorXd x;
  Eigen::VectorXd constraint_multipliers;   ///< Size num_constraints, or empty.
  Eigen::VectorXd lower_bound_multipliers;  ///< Size num_variables, or empty.
  Eigen::VectorXd upper_bound_multipliers;  ///< Size num_variables, or empty.
  Eigen::VectorXd quaternion_multipliers;   ///< Size of unit_quaternion_offsets(), or empty.
  /// True if x is (near) the answer of a nearby problem, e.g. the plan being re-planned after
  /// a small change of its goal. A backend may then start less conservatively (IPOPT starts
  /// with a small barrier parameter: IpoptOptions::primal_warm_start_mu_init). A hint only.
  bool near_solution = false;

  /// x and every multiplier of `result` (to re-solve after a small change of the problem).
  static WarmStart FromResult(const SolveResult& result);
  /// True if a dual start is given (any multiplier vector non-empty).
  bool has_multipliers() const {
    return constraint_multipliers.size() > 0 || lower_bound_multipliers.size() > 0 ||
           upper_bound_multipliers.size() > 0 || quaternion_multipliers.size() > 0;
  }
};

/// Limits of one Solve call on top of the backend's options. A caller that runs several
/// solves (restarts, the stages of a pipeline) passes one deadline to all of them, so that
/// together they stay within one budget.
struct SolveLimits {
  using Clock = std::chrono::steady_clock;
  /// The solve ends with kTimeLimit at the earlier of this and its own start + max_seconds.
  Clock::time_point deadline = Clock::time_point::max();
  /// Limits whose deadline is `seconds` from now.
  static SolveLimits WithinSeconds(double seconds);
};

/// Options common to every backend.
struct CommonSolverOptions {
  int max_iterations = 1000;
  /// Wall-clock limit [s] on one Solve call as a whole (every stage and retry inside it).
  double max_seconds = 60.0;
  /// A point counts as feasible when every bound is met within this (constraint units).
  double feasibility_tolerance = 1e-6;
  /// Relative tolerance on the cost / optimality.
  double optimality_tolerance = 1e-8;
  /// Threads of the process' BLAS during the IPOPT and Ceres backends' solves
  /// (solvers/blas_threads.h: OpenBLAS only, and not where OPENBLAS_NUM_THREADS, GOTO_NUM_THREADS
  /// or OMP_NUM_THREADS is set). 0: leave the BLAS as it is.
  int blas_threads = 1;
  /// IPOPT only (ipopt and the IPOPT stage of ceres+ipopt; the other backends ignore it): the
  /// regularisation of the constraint block that IPOPT adds when the Jacobian is rank-deficient
  /// (its jacobian_regularization_value, delta_c = this * mu^(1/4)). 1e-8 is IPOPT's default.
  /// Larger values (1e-4) help problems whose rows are redundant by construction, e.g. several
  /// points of one rigid sole held on the ground (docs/solvers.md "IPOPT's Jacobian
  /// regularisation", with measurements); >= 0.
  double jacobian_regularization = 1e-8;
  /// IPOPT only, like jacobian_regularization: the solver of IPOPT's sparse symmetric
  /// indefinite Newton (KKT) systems. "ldl" (the default): wbp's supernodal LDL^T without
  /// pivoting (solvers/ipopt/supernodal_ldl.h, given to IPOPT as its "ma27"); "mumps": MUMPS,
  /// the one Debian's IPOPT is built with. IPOPT's other linear_solver values (ma27, ma57, ma77,
  /// ma86, ma97, pardiso, wsmp) go to IPOPT as they are, for a user with those libraries (HSL's
  /// "ma27" not in a process that used "ldl", which takes its place). docs/solvers.md "IPOPT's
  /// linear solver" compares them.
  std::string ipopt_linear_solver = "ldl";
  /// IPOPT only, like jacobian_regularization: a primal-dual start near a solution
  /// (WarmStart::near_solution with multipliers: a re-plan from a plan with multipliers) first
  /// goes to ActiveSetNewton (solvers/ipopt/active_set_newton.h), Newton's method on the KKT
  /// conditions with the active set following the iterates, for at most this many iterations.
  /// If it converges (every row and bound within feasibility_tolerance, stationarity within
  /// optimality_tolerance, multipliers of the right signs, the inertia of a minimum) IPOPT does
  /// not run; otherwise IPOPT solves from the original start as before, and the message says
  /// why the Newton step stopped (docs/solvers.md "Re-solving with Newton's method"). 0: IPOPT
  /// alone. >= 0.
  int warm_start_newton_iterations = 20;
  IterationCallback callback;
  /// Fills `error` and returns false if an option is out of range.
  bool Validate(std::string* error) const;
};

/// A backend. Solve never throws for a bad problem or a failed solve: it reports it in the
/// result (kInvalidProblem with a message, kNumericalError for NaN, ...). The public Solve
/// overloads check the start and call the backend's DoSolve.
class Solver {
 public:
  virtual ~Solver() = default;
  virtual std::string name() const = 0;
  /// Solves from `x0` (problem.x_initial() if empty). Finalizes the problem if needed.
  SolveResult Solve(Problem& problem, const Eigen::VectorXd& x0 = Eigen::VectorXd());
  /// Solves from a primal-dual start (see WarmStart) within `limits`. Finalizes the problem
  /// if needed; a start vector of the wrong size gives kInvalidProblem naming it.
  SolveResult Solve(Problem& problem, const WarmStart& start, const SolveLimits& limits = {});

 protected:
  /// The backend's solve. `start` has been checked: x is empty or of size num_variables,
  /// and each multiplier vector is empty or of its documented size.
  virtual SolveResult DoSolve(Problem& problem, const WarmStart& start,
                              const SolveLimits& limits) = 0;
};

/// Names of the backends compiled into this build ("slsqp", "ceres", "ipopt",
/// "ceres+slsqp", "ceres+ipopt").
std::vector<std::string> AvailableSolvers();
/// Creates a backend with default options by name. @throws std::invalid_argument for an
/// unknown name, listing the known ones; a known backend not built returns a solver whose
/// Solve reports kNotBuilt.
std::unique_ptr<Solver> MakeSolver(const std::string& name, const CommonSolverOptions& common = {});

}  // namespace wbp
