#include "solvers/nlopt/slsqp_solver.h"

#include <Eigen/QR>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <nlopt.hpp>
#include <stdexcept>
#include <utility>
#include <vector>

#include "core/nlp/violation_report.h"
#include "solvers/multipliers.h"
#include "solvers/solve_preparation.h"
#include "solvers/solve_run.h"
#include "solvers/unit_quaternion_rows.h"

namespace wbp {
namespace {

/// Why the solve was stopped from inside a callback.
enum class StopReason { kNone, kNumericalError, kCallback, kIterationLimit };

/// Everything one Solve needs; lives on the stack of Solve (one per solve, per thread).
struct SlsqpContext {
  SlsqpContext(Problem& p, const SlsqpOptions& o, SolveRun& r)
      : problem(p), options(o), run(r), quaternions(p) {}

  Problem& problem;
  const SlsqpOptions& options;
  SolveRun& run;
  const UnitQuaternionRows quaternions;
  int n = 0;
  // Row maps: equality k is g[equality_rows[k]] - equality_values[k]; inequality k is
  // inequality_signs[k] * (g[inequality_rows[k]] - inequality_bounds[k]) <= 0.
  std::vector<int> equality_rows;
  std::vector<double> equality_values;
  std::vector<int> inequality_rows;
  std::vector<double> inequality_signs;
  std::vector<double> inequality_bounds;
  // Per Jacobian triplet: its equality index (or -1) and up to two inequality indices.
  std::vector<int> triplet_equality;
  std::vector<int> triplet_inequality_lower;
  std::vector<int> triplet_inequality_upper;

  // Evaluation caches: NLopt calls the objective and both constraint functions at the same x.
  Eigen::VectorXd g, jacobian, gradient, quaternion_jacobian;
  Eigen::VectorXd g_x, jacobian_x;
  bool g_valid = false, jacobian_valid = false;

  // Progress and stop state.
  int evaluations = 0;        // Objective evaluations (NLopt's count).
  int iterations = 0;         // Gradient evaluations at a new point: SLSQP's major iterations.
  Eigen::VectorXd iterate_x;  // Where the last gradient was evaluated.
  bool has_iterate = false;
  StopReason stop = StopReason::kNone;
  std::string stop_message;

  static bool Same(const Eigen::VectorXd& cached, const double* x, int n) {
    for (int i = 0; i < n; ++i)
      if (!(cached[i] == x[i])) return false;
    return true;
  }

  /// g at x (and the Jacobian values if `with_jacobian`), evaluated once per x.
  void Update(const double* x, bool with_jacobian) {
    const Eigen::Map<const Eigen::VectorXd> xv(x, n);
    if (!g_valid || !Same(g_x, x, n)) {
      problem.EvaluateConstraints(xv, g);
      g_x = xv;
      g_valid = true;
    }
    if (with_jacobian && (!jacobian_valid || !Same(jacobian_x, x, n))) {
      problem.EvaluateJacobian(xv, jacobian);
      jacobian_x = xv;
      jacobian_valid = true;
    }
  }

  /// Records a non-finite evaluation at x and stops NLopt.
  [[noreturn]] void FailNonFinite(const double* x, const char* what) {
    stop = StopReason::kNumericalError;
    stop_message = DescribeNonFiniteAt(problem, Eigen::Map<const Eigen::VectorXd>(x, n),
                                       std::string("a ") + what) +
                   " (at evaluation " + std::to_string(evaluations + 1) + ")";
    throw nlopt::forced_stop();
  }

  static void CheckFinite(SlsqpContext* context, const double* values, size_t count,
                          const double* x, const char* what) {
    for (size_t i = 0; i < count; ++i)
      if (!std::isfinite(values[i])) context->FailNonFinite(x, what);
  }
};

/// Worst violation of the problem at x, including |q|^2 = 1 of the unit quaternions.
double Violation(SlsqpContext& context, const Eigen::Ref<const Eigen::VectorXd>& x,
                 std::string* quaternion_note) {
  const double violation = context.problem.MaxViolation(x);
  int worst = -1;
  const double quaternion_violation = context.quaternions.MaxViolation(x, &worst);
  if (quaternion_violation > violation && quaternion_note && worst >= 0)
    *quaternion_note = context.quaternions.RowName(context.problem, worst) + " violated by " +
                       std::to_string(quaternion_violation);
  return std::max(violation, quaternion_violation);
}

/// Feasibility polish: up to `max_steps` minimum-norm Gauss-Newton steps x += d, A d = -r, on
/// the rows that are off (every equality, every violated inequality towards its bound, every
/// |q|^2 = 1 row), clamped into the variable bounds; variables with equal bounds stay fixed.
/// Replaces x and returns true only if the result meets every row within the feasibility
/// tolerance; `steps` counts the steps taken.
bool PolishFeasibility(SlsqpContext& context, const std::vector<double>& x_lower,
                       const std::vector<double>& x_upper, int max_steps, std::vector<double>& x,
                       int* steps) {
  const int n = context.n;
  Eigen::VectorXd y = Eigen::Map<const Eigen::VectorXd>(x.data(), n);
  const std::vector<int>& cols = context.problem.jacobian_cols();
  const int num_equalities = static_cast<int>(context.equality_rows.size());
  const int num_inequalities = static_cast<int>(context.inequality_rows.size());
  const int num_quaternions = context.quaternions.num_rows();
  std::vector<int> row_of_equality(num_equalities), row_of_inequality(num_inequalities);
  for (int step = 0; step < max_steps; ++step) {
    context.Update(y.data(), true);
    // Residual rows: equalities, then violated inequalities, then quaternion norms.
    int rows = 0;
    for (int k = 0; k < num_equalities; ++k) row_of_equality[k] = rows++;
    for (int k = 0; k < num_inequalities; ++k) {
      const double value = context.inequality_signs[k] *
                           (context.g[context.inequality_rows[k]] - context.inequality_bounds[k]);
      row_of_inequality[k] = value > 0.0 ? rows++ : -1;
    }
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(rows + num_quaternions, n);
    Eigen::VectorXd r(rows + num_quaternions);
    for (int k = 0; k < num_equalities; ++k)
      r[k] = context.g[context.equality_rows[k]] - context.equality_values[k];
    for (int k = 0; k < num_inequalities; ++k)
      if (row_of_inequality[k] >= 0)
        r[row_of_inequality[k]] =
            context.inequality_signs[k] *
            (context.g[context.inequality_rows[k]] - context.inequality_bounds[k]);
    for (size_t t = 0; t < cols.size(); ++t) {
      const double value = context.jacobian[static_cast<Eigen::Index>(t)];
      if (const int k = context.triplet_equality[t]; k >= 0)
        A(row_of_equality[k], cols[t]) += value;
      if (const int k = context.triplet_inequality_lower[t]; k >= 0 && row_of_inequality[k] >= 0)
        A(row_of_inequality[k], cols[t]) -= value;
      if (const int k = context.triplet_inequality_upper[t]; k >= 0 && row_of_inequality[k] >= 0)
        A(row_of_inequality[k], cols[t]) += value;
    }
    context.quaternions.Residuals(y.data(), r.data() + rows);
    Eigen::VectorXd quaternion_jacobian(context.quaternions.num_jacobian_entries());
    context.quaternions.JacobianValues(y.data(), quaternion_jacobian.data());
    for (int q = 0; q < num_quaternions; ++q)
      for (int i = 0; i < 4; ++i)
        A(rows + q, context.quaternions.jacobian_column(q, i)) = quaternion_jacobian[4 * q + i];
    // Minimum-norm step within the bounds: a variable the step would push past a bound moves
    // onto that bound and leaves the least-squares problem; the others are solved again.
    Eigen::VectorXd d = Eigen::VectorXd::Zero(n);
    for (int i = 0; i < n; ++i)
      if (x_lower[i] == x_upper[i]) A.col(i).setZero();
    for (int pass = 0; pass <= n; ++pass) {
      const Eigen::VectorXd free_step = A.completeOrthogonalDecomposition().solve(-r);
      if (!free_step.allFinite()) return false;
      bool clamped = false;
      for (int i = 0; i < n; ++i) {
        if (A.col(i).isZero(0.0)) continue;
        const double target = std::min(std::max(y[i] + free_step[i], x_lower[i]), x_upper[i]);
        if (target == y[i] + free_step[i]) continue;
        d[i] = target - y[i];
        r += A.col(i) * d[i];
        A.col(i).setZero();
        clamped = true;
      }
      if (clamped) continue;
      for (int i = 0; i < n; ++i)
        if (!A.col(i).isZero(0.0)) d[i] = free_step[i];
      break;
    }
    y += d;
    for (int i = 0; i < n; ++i) y[i] = std::min(std::max(y[i], x_lower[i]), x_upper[i]);
    *steps = step + 1;
    if (Violation(context, y, nullptr) <= context.options.feasibility_tolerance) {
      std::copy(y.data(), y.data() + n, x.begin());
      return true;
    }
  }
  return false;
}

double UnguardedObjective(unsigned n, const double* x, double* grad, void* data) {
  auto* context = static_cast<SlsqpContext*>(data);
  const Eigen::Map<const Eigen::VectorXd> xv(x, n);
  for (unsigned i = 0; i < n; ++i)
    if (!std::isfinite(x[i])) context->FailNonFinite(x, "variable");
  const CommonSolverOptions& options = context->options;
  // SLSQP asks for the gradient at each new major iterate; line-search trials come without.
  const bool new_iteration =
      grad && !(context->has_iterate && SlsqpContext::Same(context->iterate_x, x, n));
  if (new_iteration && context->iterations >= options.max_iterations) {
    context->stop = StopReason::kIterationLimit;
    throw nlopt::forced_stop();
  }
  const double cost = context->problem.EvaluateCost(xv, grad ? &context->gradient : nullptr);
  if (!std::isfinite(cost)) context->FailNonFinite(x, "cost");
  if (grad) {
    SlsqpContext::CheckFinite(context, context->gradient.data(), n, x, "cost gradient");
    std::copy(context->gradient.data(), context->gradient.data() + n, grad);
  }
  ++context->evaluations;
  if (!new_iteration) return cost;
  ++context->iterations;
  context->iterate_x = xv;
  context->has_iterate = true;
  IterationInfo info;
  info.iteration = context->iterations;
  info.cost = cost;
  info.max_violation = options.callback ? Violation(*context, xv, nullptr) : 0.0;
  if (!context->run.OnIteration(info)) {
    context->stop = StopReason::kCallback;
    throw nlopt::forced_stop();
  }
  return cost;
}

void UnguardedEqualityConstraints(unsigned m, double* result, unsigned n, const double* x,
                                  double* grad, void* data) {
  auto* context = static_cast<SlsqpContext*>(data);
  context->Update(x, grad != nullptr);
  const int num_rows = static_cast<int>(context->equality_rows.size());
  for (int k = 0; k < num_rows; ++k)
    result[k] = context->g[context->equality_rows[k]] - context->equality_values[k];
  context->quaternions.Residuals(x, result + num_rows);
  SlsqpContext::CheckFinite(context, result, m, x, "equality constraint value");
  if (!grad) return;
  std::fill(grad, grad + static_cast<size_t>(m) * n, 0.0);
  const std::vector<int>& cols = context->problem.jacobian_cols();
  for (size_t t = 0; t < context->triplet_equality.size(); ++t) {
    const int k = context->triplet_equality[t];
    if (k >= 0) grad[static_cast<size_t>(k) * n + cols[t]] += context->jacobian[t];
  }
  context->quaternions.JacobianValues(x, context->quaternion_jacobian.data());
  for (int q = 0; q < context->quaternions.num_rows(); ++q)
    for (int i = 0; i < 4; ++i)
      grad[static_cast<size_t>(num_rows + q) * n + context->quaternions.jacobian_column(q, i)] =
          context->quaternion_jacobian[4 * q + i];
  SlsqpContext::CheckFinite(context, grad, static_cast<size_t>(m) * n, x, "Jacobian entry");
}

void UnguardedInequalityConstraints(unsigned m, double* result, unsigned n, const double* x,
                                    double* grad, void* data) {
  auto* context = static_cast<SlsqpContext*>(data);
  context->Update(x, grad != nullptr);
  for (unsigned k = 0; k < m; ++k)
    result[k] = context->inequality_signs[k] *
                (context->g[context->inequality_rows[k]] - context->inequality_bounds[k]);
  SlsqpContext::CheckFinite(context, result, m, x, "inequality constraint value");
  if (!grad) return;
  std::fill(grad, grad + static_cast<size_t>(m) * n, 0.0);
  const std::vector<int>& cols = context->problem.jacobian_cols();
  for (size_t t = 0; t < context->triplet_inequality_lower.size(); ++t) {
    const double value = context->jacobian[t];
    if (const int k = context->triplet_inequality_lower[t]; k >= 0)
      grad[static_cast<size_t>(k) * n + cols[t]] -= value;
    if (const int k = context->triplet_inequality_upper[t]; k >= 0)
      grad[static_cast<size_t>(k) * n + cols[t]] += value;
  }
  SlsqpContext::CheckFinite(context, grad, static_cast<size_t>(m) * n, x, "Jacobian entry");
}

// Runs an evaluation callback for NLopt: an exception from a term stops the solve as a
// numerical error with its what() (NLopt itself would turn it into a bare NLOPT_FAILURE).
template <typename Evaluate>
auto Guarded(void* data, const char* what, Evaluate&& evaluate) {
  auto* context = static_cast<SlsqpContext*>(data);
  try {
    return evaluate();
  } catch (const nlopt::forced_stop&) {
    throw;
  } catch (const std::exception& e) {
    context->stop = StopReason::kNumericalError;
    context->stop_message = std::string("evaluating the ") + what + " threw: " + e.what() +
                            " (at evaluation " + std::to_string(context->evaluations + 1) + ")";
    throw nlopt::forced_stop();
  }
}

double Objective(unsigned n, const double* x, double* grad, void* data) {
  return Guarded(data, "cost", [&] { return UnguardedObjective(n, x, grad, data); });
}

void EqualityConstraints(unsigned m, double* result, unsigned n, const double* x, double* grad,
                         void* data) {
  Guarded(data, "equality constraints",
          [&] { UnguardedEqualityConstraints(m, result, n, x, grad, data); });
}

void InequalityConstraints(unsigned m, double* result, unsigned n, const double* x, double* grad,
                           void* data) {
  Guarded(data, "inequality constraints",
          [&] { UnguardedInequalityConstraints(m, result, n, x, grad, data); });
}

const char* NloptResultName(nlopt::result result) {
  switch (result) {
    case nlopt::SUCCESS:
      return "NLOPT_SUCCESS";
    case nlopt::STOPVAL_REACHED:
      return "NLOPT_STOPVAL_REACHED";
    case nlopt::FTOL_REACHED:
      return "NLOPT_FTOL_REACHED";
    case nlopt::XTOL_REACHED:
      return "NLOPT_XTOL_REACHED";
    case nlopt::MAXEVAL_REACHED:
      return "NLOPT_MAXEVAL_REACHED";
    case nlopt::MAXTIME_REACHED:
      return "NLOPT_MAXTIME_REACHED";
    case nlopt::ROUNDOFF_LIMITED:
      return "NLOPT_ROUNDOFF_LIMITED";
    case nlopt::FORCED_STOP:
      return "NLOPT_FORCED_STOP";
    case nlopt::FAILURE:
      return "NLOPT_FAILURE";
    case nlopt::INVALID_ARGS:
      return "NLOPT_INVALID_ARGS";
    case nlopt::OUT_OF_MEMORY:
      return "NLOPT_OUT_OF_MEMORY";
    default:
      return "NLOPT_(unknown result)";
  }
}

}  // namespace

bool SlsqpOptions::Validate(std::string* error) const {
  if (!CommonSolverOptions::Validate(error)) return false;
  auto fail = [&](const std::string& message) {
    if (error) *error = "SlsqpOptions: " + message;
    return false;
  };
  if (!(ftol_absolute >= 0.0) || !std::isfinite(ftol_absolute))
    return fail("ftol_absolute must be finite and >= 0");
  if (!(xtol_relative >= 0.0) || !std::isfinite(xtol_relative))
    return fail("xtol_relative must be finite and >= 0");
  if (!(infinite_bound > 0.0)) return fail("infinite_bound must be positive");
  if (max_evaluations < 0) return fail("max_evaluations must be >= 0 (0: no limit)");
  if (polish_steps < 0) return fail("polish_steps must be >= 0 (0: no polish)");
  return true;
}

SlsqpSolver::SlsqpSolver() = default;
SlsqpSolver::SlsqpSolver(SlsqpOptions options) : options_(std::move(options)) {}

SolveResult SlsqpSolver::DoSolve(Problem& problem, const WarmStart& start,
                                 const SolveLimits& limits) {
  SolveRun run(name(), options_, limits);
  SolveResult result;
  std::string error;
  if (!options_.Validate(&error)) return run.Finish(result, SolveStatus::kInvalidProblem, error);
  Eigen::VectorXd start_point;
  if (!PrepareProblemForSolve(problem, start.x, &start_point, &error))
    return run.Finish(result, SolveStatus::kInvalidProblem, error);
  const int n = problem.num_variables(), m = problem.num_constraints();

  SlsqpContext context(problem, options_, run);
  context.n = n;
  const double inf = options_.infinite_bound;
  const Eigen::VectorXd& lower = problem.g_lower();
  const Eigen::VectorXd& upper = problem.g_upper();
  std::vector<int> row_equality(m, -1), row_lower(m, -1), row_upper(m, -1);
  for (int r = 0; r < m; ++r) {
    if (lower[r] == upper[r]) {
      row_equality[r] = static_cast<int>(context.equality_rows.size());
      context.equality_rows.push_back(r);
      context.equality_values.push_back(lower[r]);
      continue;
    }
    if (lower[r] > -inf) {
      row_lower[r] = static_cast<int>(context.inequality_rows.size());
      context.inequality_rows.push_back(r);
      context.inequality_signs.push_back(-1.0);
      context.inequality_bounds.push_back(lower[r]);
    }
    if (upper[r] < inf) {
      row_upper[r] = static_cast<int>(context.inequality_rows.size());
      context.inequality_rows.push_back(r);
      context.inequality_signs.push_back(1.0);
      context.inequality_bounds.push_back(upper[r]);
    }
  }
  context.quaternion_jacobian = Eigen::VectorXd::Zero(context.quaternions.num_jacobian_entries());
  const std::vector<int>& rows = problem.jacobian_rows();
  for (int row : rows) {
    context.triplet_equality.push_back(row_equality[row]);
    context.triplet_inequality_lower.push_back(row_lower[row]);
    context.triplet_inequality_upper.push_back(row_upper[row]);
  }
  context.g = Eigen::VectorXd::Zero(m);
  context.jacobian = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(rows.size()));
  context.gradient = Eigen::VectorXd::Zero(n);
  context.g_x = Eigen::VectorXd::Zero(n);
  context.jacobian_x = Eigen::VectorXd::Zero(n);
  context.iterate_x = Eigen::VectorXd::Zero(n);

  // Bounds (+-inf past infinite_bound) and the start, clamped into them.
  std::vector<double> x_lower(n), x_upper(n), x(n);
  for (int i = 0; i < n; ++i) {
    x_lower[i] = problem.x_lower()[i] <= -inf ? -HUGE_VAL : problem.x_lower()[i];
    x_upper[i] = problem.x_upper()[i] >= inf ? HUGE_VAL : problem.x_upper()[i];
    if (!std::isfinite(start_point[i]))
      return run.Finish(result, SolveStatus::kInvalidProblem,
                        "start value of " + problem.variable_name(i) + " is not finite");
    x[i] = std::min(std::max(start_point[i], x_lower[i]), x_upper[i]);
  }

  const int num_equalities =
      static_cast<int>(context.equality_rows.size()) + context.quaternions.num_rows();
  const int num_inequalities = static_cast<int>(context.inequality_rows.size());
  double cost = 0.0;
  nlopt::result nlopt_result = nlopt::FAILURE;
  std::string nlopt_message;
  int polish_steps = 0;
  bool polished = false;
  try {
    nlopt::opt opt(nlopt::LD_SLSQP, static_cast<unsigned>(n));
    opt.set_lower_bounds(x_lower);
    opt.set_upper_bounds(x_upper);
    opt.set_min_objective(Objective, &context);
    if (num_equalities > 0)
      opt.add_equality_mconstraint(
          EqualityConstraints, &context,
          std::vector<double>(num_equalities, options_.feasibility_tolerance));
    if (num_inequalities > 0)
      opt.add_inequality_mconstraint(
          InequalityConstraints, &context,
          std::vector<double>(num_inequalities, options_.feasibility_tolerance));
    opt.set_ftol_rel(options_.optimality_tolerance);
    if (options_.ftol_absolute > 0.0) opt.set_ftol_abs(options_.ftol_absolute);
    if (options_.xtol_relative > 0.0) opt.set_xtol_rel(options_.xtol_relative);
    if (options_.max_evaluations > 0) opt.set_maxeval(options_.max_evaluations);
    // NLopt's clock starts here; the budget is what is left of the whole call's.
    const double seconds_left = run.SecondsLeft();
    if (seconds_left <= 0.0) {
      run.NoteTimeLimit(0);
      result.x = Eigen::Map<const Eigen::VectorXd>(x.data(), n);
      SolveRun::EvaluateFinalPoint(problem, &result, &error);
      return run.Finish(result, SolveStatus::kTimeLimit, run.StopMessage());
    }
    opt.set_maxtime(seconds_left);
    try {
      nlopt_result = opt.optimize(x, cost);
    } catch (const nlopt::forced_stop&) {
      nlopt_result = nlopt::FORCED_STOP;
    } catch (const nlopt::roundoff_limited&) {
      nlopt_result = nlopt::ROUNDOFF_LIMITED;
    } catch (const std::invalid_argument& e) {
      nlopt_result = nlopt::INVALID_ARGS;
      nlopt_message = e.what();
    } catch (const std::bad_alloc&) {
      nlopt_result = nlopt::OUT_OF_MEMORY;
    } catch (const std::runtime_error& e) {
      nlopt_result = nlopt::FAILURE;
      nlopt_message = e.what();
    }
  } catch (const std::exception& e) {
    return run.Finish(result, SolveStatus::kInvalidProblem,
                      std::string("NLopt set-up failed: ") + e.what());
  }
  // NLopt 2.7's ftol/xtol tests ignore feasibility: SLSQP may stop where the cost stalls
  // while rows are still off by 1e-6..1e-4. Polish such a stop onto the constraints.
  const bool stalled = nlopt_result == nlopt::FTOL_REACHED || nlopt_result == nlopt::XTOL_REACHED ||
                       nlopt_result == nlopt::ROUNDOFF_LIMITED;
  bool finite = true;
  for (double value : x) finite = finite && std::isfinite(value);
  if (stalled && finite && options_.polish_steps > 0 && context.stop == StopReason::kNone) {
    try {
      if (Violation(context, Eigen::Map<const Eigen::VectorXd>(x.data(), n), nullptr) >
          options_.feasibility_tolerance)
        polished =
            PolishFeasibility(context, x_lower, x_upper, options_.polish_steps, x, &polish_steps);
    } catch (const std::exception&) {
      polished = false;  // x is untouched; the stop is reported as it is
    }
  }

  result.iterations = context.iterations;
  result.function_evaluations = context.evaluations;
  result.x = Eigen::Map<const Eigen::VectorXd>(x.data(), n);
  const std::string nlopt_name = NloptResultName(nlopt_result);
  if (context.stop == StopReason::kNumericalError) {
    // NLopt's x is its best point so far; report the cost there if it is finite.
    if (result.x.allFinite()) SolveRun::EvaluateFinalPoint(problem, &result, &error);
    return run.Finish(result, SolveStatus::kNumericalError, context.stop_message);
  }
  if (!result.x.allFinite())
    return run.Finish(result, SolveStatus::kNumericalError,
                      nlopt_name + ": NLopt returned a non-finite point" +
                          (nlopt_message.empty() ? "" : " (" + nlopt_message + ")"));
  // The final point is evaluated inside a try: Solve never throws.
  if (!SolveRun::EvaluateFinalPoint(problem, &result, &error)) {
    const SolveStatus status =
        context.stop == StopReason::kCallback ? run.StopStatus() : SolveStatus::kNumericalError;
    const std::string cause = context.stop == StopReason::kCallback ? run.StopMessage() + "; " : "";
    return run.Finish(result, status,
                      cause + error + "; " + DescribeNonFiniteAt(problem, result.x, "the cost"));
  }
  std::string quaternion_note;
  try {
    result.max_violation = Violation(context, result.x, &quaternion_note);
  } catch (const std::exception&) {
  }
  // NLopt 2.7 exposes no multipliers: estimate them from the stationarity at the final point.
  EstimateLeastSquaresMultipliers(problem, 10.0 * options_.feasibility_tolerance, &result);
  const bool feasible = result.max_violation <= options_.feasibility_tolerance;
  auto infeasibility = [&]() {
    std::string text = "max violation " + std::to_string(result.max_violation) + " > " +
                       std::to_string(options_.feasibility_tolerance) + ": ";
    if (!quaternion_note.empty()) return text + quaternion_note;
    try {
      return text +
             MakeViolationReport(problem, result.x, options_.feasibility_tolerance).Summary();
    } catch (const std::exception& e) {
      return text + e.what();
    }
  };
  const std::string counts =
      " after " + std::to_string(result.iterations) + " iterations (" +
      std::to_string(result.function_evaluations) + " evaluations" +
      (polished ? ", then " + std::to_string(polish_steps) + " feasibility polish steps"
                : std::string()) +
      ")";

  switch (nlopt_result) {
    case nlopt::FORCED_STOP:
      if (context.stop == StopReason::kIterationLimit)
        return run.Finish(
            result, SolveStatus::kIterationLimit,
            run.IterationLimitCause() + counts + (feasible ? "" : "; " + infeasibility()));
      if (context.stop == StopReason::kCallback)
        return run.Finish(result, run.StopStatus(), run.StopMessage());
      return run.Finish(result, SolveStatus::kCancelled, nlopt_name + counts);
    case nlopt::MAXEVAL_REACHED:
      return run.Finish(result, SolveStatus::kIterationLimit,
                        nlopt_name + ": max_evaluations (" +
                            std::to_string(options_.max_evaluations) +
                            " objective evaluations) reached" + counts +
                            (feasible ? "" : "; " + infeasibility()));
    case nlopt::MAXTIME_REACHED:
      return run.Finish(result, SolveStatus::kTimeLimit,
                        run.TimeLimitCause() + " (" + nlopt_name + ")" + counts +
                            (feasible ? "" : "; " + infeasibility()));
    case nlopt::INVALID_ARGS:
      return run.Finish(result, SolveStatus::kInvalidProblem, nlopt_name + ": " + nlopt_message);
    case nlopt::OUT_OF_MEMORY:
      return run.Finish(result, SolveStatus::kNumericalError, nlopt_name + ": out of memory");
    case nlopt::SUCCESS:
    case nlopt::STOPVAL_REACHED:
    case nlopt::FTOL_REACHED:
    case nlopt::XTOL_REACHED:
    case nlopt::ROUNDOFF_LIMITED:
      if (feasible)
        return run.Finish(result, SolveStatus::kSolved, nlopt_name + ": converged" + counts);
      // NLopt "converges" on NaN/Inf rows (it cannot tell them from a stall): that is a
      // numerical error of the problem, not an infeasible one.
      if (!std::isfinite(result.max_violation)) {
        return run.Finish(result, SolveStatus::kNumericalError,
                          nlopt_name + ": stopped where the problem does not evaluate" + counts +
                              "; " + infeasibility());
      }
      return run.Finish(
          result, SolveStatus::kInfeasible,
          nlopt_name + ": converged to an infeasible point" + counts + "; " + infeasibility());
    case nlopt::FAILURE:
    default: {
      const std::string what =
          nlopt_name + (nlopt_message.empty() ? "" : " (" + nlopt_message + ")") + counts;
      if (!feasible)
        return run.Finish(result, SolveStatus::kInfeasible, what + "; " + infeasibility());
      return run.Finish(result, SolveStatus::kNumericalError,
                        what + " at a feasible point (cost " + std::to_string(result.cost) + ")");
    }
  }
}

}  // namespace wbp
