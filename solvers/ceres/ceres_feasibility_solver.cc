#include "solvers/ceres/ceres_feasibility_solver.h"

#include <ceres/ceres.h>
#include <glog/logging.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <utility>
#include <vector>

#include "core/nlp/violation_report.h"
#include "solvers/blas_threads.h"
#include "solvers/solve_preparation.h"
#include "solvers/solve_run.h"
#include "solvers/unit_quaternion_rows.h"

namespace wbp {
namespace {

// Ceres reports through glog (CHOLMOD factorisation failures, line-search warnings). A host
// that never initialised glog would get those lines on stderr, prefixed by "WARNING: Logging
// before InitGoogleLogging()", in the middle of our one-line errors; the solver's status and
// message carry what matters. So unless the host configured glog itself, keep only FATAL.
void QuietGlogUnlessConfigured() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (!google::IsGoogleLoggingInitialized()) FLAGS_minloglevel = google::GLOG_FATAL;
  });
}

/// A Ceres parameter block: a contiguous piece of the stacked x. Every variable is its own
/// block except unit quaternions, which are one 4-block on ceres::QuaternionManifold; so a
/// row's Ceres Jacobian holds exactly its declared nonzeros (plus the rest of a quaternion).
struct Segment {
  int offset = 0;
  int size = 1;
  bool quaternion = false;
};

/// g(x) and the Jacobian values at the point Ceres is about to evaluate, computed once per
/// point for all rows (Problem evaluates globally, with its shared computations), then read by
/// every row's cost function.
class EvaluationCache : public ceres::EvaluationCallback {
 public:
  EvaluationCache(Problem& problem, const double* x)
      : problem_(problem),
        x_(x, problem.num_variables()),
        g_(problem.num_constraints()),
        jacobian_(static_cast<int>(problem.jacobian_rows().size())) {}

  void PrepareForEvaluation(bool evaluate_jacobians, bool new_evaluation_point) override {
    if (new_evaluation_point) {
      have_jacobian_ = false;
      ok_ = true;
      try {
        problem_.EvaluateConstraints(x_, g_);
      } catch (const std::exception& e) {
        ok_ = false;
        if (error_.empty()) error_ = std::string("evaluating the constraints threw: ") + e.what();
      }
      if (ok_ && !g_.allFinite()) {
        ok_ = false;
        for (int r = 0; r < g_.size(); ++r)
          if (!std::isfinite(g_[r]) && non_finite_.empty())
            non_finite_ = "constraint row " + problem_.constraint_row_name(r);
      }
    }
    if (evaluate_jacobians && ok_ && !have_jacobian_) {
      try {
        problem_.EvaluateJacobian(x_, jacobian_);
        have_jacobian_ = true;
      } catch (const std::exception& e) {
        ok_ = false;
        if (error_.empty()) error_ = std::string("evaluating the Jacobian threw: ") + e.what();
      }
      if (have_jacobian_ && !jacobian_.allFinite()) {
        ok_ = false;
        for (int k = 0; k < jacobian_.size(); ++k)
          if (!std::isfinite(jacobian_[k]) && non_finite_.empty())
            non_finite_ = "the Jacobian of " +
                          problem_.constraint_row_name(problem_.jacobian_rows()[k]) + " wrt " +
                          problem_.variable_name(problem_.jacobian_cols()[k]);
      }
    }
  }

  bool ok() const { return ok_; }
  const Eigen::VectorXd& g() const { return g_; }
  const Eigen::VectorXd& jacobian() const { return jacobian_; }
  const std::string& non_finite() const { return non_finite_; }
  const std::string& error() const { return error_; }

 private:
  Problem& problem_;
  Eigen::Map<const Eigen::VectorXd> x_;
  Eigen::VectorXd g_;
  Eigen::VectorXd jacobian_;
  bool have_jacobian_ = false;
  bool ok_ = true;
  std::string non_finite_;
  std::string error_;
};

/// One Jacobian triplet of a row, located in that row's Ceres parameter blocks.
struct RowEntry {
  int slot = 0;     ///< Index among the row's parameter blocks.
  int column = 0;   ///< Column inside that block.
  int triplet = 0;  ///< Index into Problem's Jacobian values.
};

/// The violation of one constraint row: g - target for an equality, the one-sided distance to
/// the violated bound for an inequality (0, with a zero Jacobian, when within the bounds). The
/// squared hinge is continuously differentiable, so Gauss-Newton steps stay well defined.
class RowResidual : public ceres::CostFunction {
 public:
  RowResidual(const EvaluationCache* cache, int row, double lower, double upper,
              std::vector<int> block_sizes, std::vector<RowEntry> entries)
      : cache_(cache), row_(row), lower_(lower), upper_(upper), entries_(std::move(entries)) {
    set_num_residuals(1);
    *mutable_parameter_block_sizes() = std::move(block_sizes);
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    if (!cache_->ok()) return false;
    const double g = cache_->g()[row_];
    bool active = true;
    if (lower_ == upper_) {
      residuals[0] = g - lower_;
    } else if (g > upper_) {
      residuals[0] = g - upper_;
    } else if (g < lower_) {
      residuals[0] = g - lower_;
    } else {
      residuals[0] = 0.0;
      active = false;
    }
    if (jacobians == nullptr) return true;
    const std::vector<int32_t>& sizes = parameter_block_sizes();
    for (size_t j = 0; j < sizes.size(); ++j)
      if (jacobians[j] != nullptr) std::fill(jacobians[j], jacobians[j] + sizes[j], 0.0);
    if (!active) return true;
    const Eigen::VectorXd& values = cache_->jacobian();
    for (const RowEntry& e : entries_)
      if (jacobians[e.slot] != nullptr) jacobians[e.slot][e.column] += values[e.triplet];
    return true;
  }

 private:
  const EvaluationCache* cache_;
  const int row_;
  const double lower_;
  const double upper_;
  const std::vector<RowEntry> entries_;
};

/// weight * (x_segment - seed): keeps directions the constraints leave free near the seed.
/// The weight is shared so the polish stage can switch the pull off without rebuilding.
class PullResidual : public ceres::CostFunction {
 public:
  PullResidual(const double* seed, int size, const double* weight) : seed_(seed), weight_(weight) {
    set_num_residuals(size);
    mutable_parameter_block_sizes()->push_back(size);
  }
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const int n = num_residuals();
    for (int i = 0; i < n; ++i) residuals[i] = *weight_ * (parameters[0][i] - seed_[i]);
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      std::fill(jacobians[0], jacobians[0] + n * n, 0.0);
      for (int i = 0; i < n; ++i) jacobians[0][i * n + i] = *weight_;
    }
    return true;
  }

 private:
  const double* seed_;
  const double* weight_;
};

/// Per-iteration bookkeeping: the user's callback and the deadline (SolveRun), the early stop
/// once feasible, the count of iterations across stages.
class ProgressCallback : public ceres::IterationCallback {
 public:
  ProgressCallback(Problem& problem, const double* x, const CeresFeasibilityOptions& options,
                   SolveRun& run)
      : problem_(problem), x_(x, problem.num_variables()), options_(options), run_(run) {}

  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
    if (summary.iteration > 0) ++iterations_;
    double violation = std::numeric_limits<double>::infinity();
    try {
      violation = problem_.MaxViolation(x_);
    } catch (const std::exception&) {
    }
    if (summary.iteration > 0) {
      IterationInfo info;
      info.iteration = iterations_;
      info.cost = summary.cost;
      info.max_violation = violation;
      if (!run_.OnIteration(info)) {
        // A time stop keeps the point (Ceres' own limit would too); a callback stop aborts.
        if (run_.stop() == SolveRun::Stop::kTimeLimit) return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
        cancelled_ = true;
        return ceres::SOLVER_ABORT;
      }
    }
    if (violation <= options_.stop_fraction * options_.feasibility_tolerance)
      return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    return ceres::SOLVER_CONTINUE;
  }

  int iterations() const { return iterations_; }
  bool cancelled() const { return cancelled_; }

 private:
  Problem& problem_;
  Eigen::Map<const Eigen::VectorXd> x_;
  const CeresFeasibilityOptions& options_;
  SolveRun& run_;
  int iterations_ = 0;
  bool cancelled_ = false;
};

bool ParseLinearSolver(const std::string& name, ceres::LinearSolverType* type) {
  if (name == "sparse_normal_cholesky") {
    *type = ceres::SPARSE_NORMAL_CHOLESKY;
  } else if (name == "dense_qr") {
    *type = ceres::DENSE_QR;
  } else if (name == "dense_normal_cholesky") {
    *type = ceres::DENSE_NORMAL_CHOLESKY;
  } else {
    return false;
  }
  return true;
}

// Splits x into Ceres parameter blocks (see Segment); returns the segment of each variable.
std::vector<Segment> MakeSegments(const Problem& problem, std::vector<int>* segment_of) {
  const int n = problem.num_variables();
  std::vector<Segment> segments;
  segment_of->assign(n, -1);
  std::vector<int> quaternions = problem.unit_quaternion_offsets();
  std::sort(quaternions.begin(), quaternions.end());
  size_t next_q = 0;
  for (int i = 0; i < n;) {
    Segment s;
    s.offset = i;
    if (next_q < quaternions.size() && quaternions[next_q] == i) {
      s.size = 4;
      s.quaternion = true;
      ++next_q;
    }
    for (int k = 0; k < s.size; ++k) (*segment_of)[i + k] = static_cast<int>(segments.size());
    segments.push_back(s);
    i += s.size;
  }
  return segments;
}

}  // namespace

bool CeresFeasibilityOptions::Validate(std::string* error) const {
  if (!CommonSolverOptions::Validate(error)) return false;
  auto fail = [&](const std::string& message) {
    if (error) *error = "CeresFeasibilityOptions: " + message;
    return false;
  };
  if (!(pull_weight >= 0.0) || !std::isfinite(pull_weight))
    return fail("pull_weight must be >= 0 and finite");
  if (!(pull_function_tolerance >= 0.0)) return fail("pull_function_tolerance must be >= 0");
  ceres::LinearSolverType type;
  if (!ParseLinearSolver(linear_solver, &type))
    return fail(
        "linear_solver must be \"sparse_normal_cholesky\", \"dense_qr\" or "
        "\"dense_normal_cholesky\", got \"" +
        linear_solver + "\"");
  if (!(function_tolerance >= 0.0) || !(gradient_tolerance >= 0.0) || !(parameter_tolerance >= 0.0))
    return fail("function/gradient/parameter tolerances must be >= 0");
  if (!(stop_fraction > 0.0 && stop_fraction <= 1.0))
    return fail("stop_fraction must be in (0, 1]");
  return true;
}

CeresFeasibilitySolver::CeresFeasibilitySolver()
    : CeresFeasibilitySolver(CeresFeasibilityOptions()) {}

CeresFeasibilitySolver::CeresFeasibilitySolver(CeresFeasibilityOptions options)
    : options_(std::move(options)) {}

SolveResult CeresFeasibilitySolver::DoSolve(Problem& problem, const WarmStart& start,
                                            const SolveLimits& limits) {
  QuietGlogUnlessConfigured();
  SolveRun run(name(), options_, limits);
  SolveResult result;
  std::string error;
  if (!options_.Validate(&error)) return run.Finish(result, SolveStatus::kInvalidProblem, error);
  if (options_.blas_threads > 0) LimitBlasThreads(options_.blas_threads);
  Eigen::VectorXd x;
  if (!PrepareProblemForSolve(problem, start.x, &x, &error))
    return run.Finish(result, SolveStatus::kInvalidProblem, error);
  const int m = problem.num_constraints();
  if (!x.allFinite())
    return run.Finish(result, SolveStatus::kInvalidProblem, "the initial point is not finite");

  // Ceres needs a seed within the bounds and unit quaternions.
  x = x.cwiseMax(problem.x_lower()).cwiseMin(problem.x_upper());
  for (int offset : problem.unit_quaternion_offsets()) {
    const double norm = x.segment<4>(offset).norm();
    if (norm > 1e-12) {
      x.segment<4>(offset) /= norm;
    } else {
      x.segment<4>(offset) << 1.0, 0.0, 0.0, 0.0;
    }
  }
  const Eigen::VectorXd seed = x;

  std::vector<int> segment_of;
  const std::vector<Segment> segments = MakeSegments(problem, &segment_of);

  EvaluationCache cache(problem, x.data());
  ceres::QuaternionManifold quaternion_manifold;
  ceres::Problem::Options problem_options;
  problem_options.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  problem_options.evaluation_callback = &cache;
  ceres::Problem ceres_problem(problem_options);

  for (const Segment& s : segments) {
    double* values = x.data() + s.offset;
    ceres_problem.AddParameterBlock(values, s.size, s.quaternion ? &quaternion_manifold : nullptr);
    if (!s.quaternion && problem.x_lower()[s.offset] == problem.x_upper()[s.offset]) {
      // A fixed variable: Ceres rejects equal bounds, so hold the block constant instead.
      ceres_problem.SetParameterBlockConstant(values);
      continue;
    }
    for (int k = 0; k < s.size; ++k) {
      const double lo = problem.x_lower()[s.offset + k];
      const double hi = problem.x_upper()[s.offset + k];
      // The manifold keeps |q| = 1; bounds at or beyond +-1 on a quaternion say nothing.
      if (s.quaternion && lo == hi) continue;  // cannot hold one coordinate on the manifold
      if (std::isfinite(lo) && !(s.quaternion && lo <= -1.0))
        ceres_problem.SetParameterLowerBound(values, k, lo);
      if (std::isfinite(hi) && !(s.quaternion && hi >= 1.0))
        ceres_problem.SetParameterUpperBound(values, k, hi);
    }
  }

  // Triplets grouped by row.
  const std::vector<int>& jac_rows = problem.jacobian_rows();
  const std::vector<int>& jac_cols = problem.jacobian_cols();
  std::vector<std::vector<int>> triplets_of_row(m);
  for (int k = 0; k < static_cast<int>(jac_rows.size()); ++k)
    triplets_of_row[jac_rows[k]].push_back(k);

  int num_row_residuals = 0;
  for (int r = 0; r < m; ++r) {
    const double lo = problem.g_lower()[r];
    const double hi = problem.g_upper()[r];
    if (!std::isfinite(lo) && !std::isfinite(hi)) continue;  // a free row
    if (triplets_of_row[r].empty()) continue;                // constant: Ceres cannot change it
    std::vector<int> row_segments;
    for (int k : triplets_of_row[r]) row_segments.push_back(segment_of[jac_cols[k]]);
    std::sort(row_segments.begin(), row_segments.end());
    row_segments.erase(std::unique(row_segments.begin(), row_segments.end()), row_segments.end());
    std::vector<int> block_sizes;
    std::vector<double*> blocks;
    for (int s : row_segments) {
      block_sizes.push_back(segments[s].size);
      blocks.push_back(x.data() + segments[s].offset);
    }
    std::vector<RowEntry> entries;
    for (int k : triplets_of_row[r]) {
      const int s = segment_of[jac_cols[k]];
      RowEntry e;
      e.slot = static_cast<int>(std::lower_bound(row_segments.begin(), row_segments.end(), s) -
                                row_segments.begin());
      e.column = jac_cols[k] - segments[s].offset;
      e.triplet = k;
      entries.push_back(e);
    }
    ceres_problem.AddResidualBlock(
        new RowResidual(&cache, r, lo, hi, std::move(block_sizes), std::move(entries)), nullptr,
        blocks);
    ++num_row_residuals;
  }

  double pull_weight = options_.pull_weight;
  if (pull_weight > 0.0 && num_row_residuals > 0)
    for (const Segment& s : segments)
      ceres_problem.AddResidualBlock(new PullResidual(seed.data() + s.offset, s.size, &pull_weight),
                                     nullptr, x.data() + s.offset);

  // A seed where the problem does not evaluate is a numerical error; catching it here also
  // keeps Ceres from logging its own "evaluation failed" error through glog.
  cache.PrepareForEvaluation(true, true);
  if (!cache.ok()) {
    result.x = x;
    SolveRun::EvaluateFinalPoint(problem, &result, &error);
    return run.Finish(result, SolveStatus::kNumericalError,
                      "the problem does not evaluate at the (clamped) initial point: " +
                          (cache.non_finite().empty() && !cache.error().empty()
                               ? cache.error()
                               : DescribeNonFiniteAt(problem, x, cache.non_finite())));
  }

  ProgressCallback progress(problem, x.data(), options_, run);
  ceres::Solver::Options solver_options;
  ParseLinearSolver(options_.linear_solver, &solver_options.linear_solver_type);
  solver_options.function_tolerance = options_.function_tolerance;
  solver_options.gradient_tolerance = options_.gradient_tolerance;
  solver_options.parameter_tolerance = options_.parameter_tolerance;
  solver_options.num_threads = 1;
  if (options_.identity_damping) {
    // Levenberg's lambda * I instead of Marquardt's lambda * diag(J'J): Ceres clamps the
    // diagonal into [min, max]_lm_diagonal, so [1, 1] is the identity. With diag(J'J), a
    // variable whose column is nearly zero (x1 = 0 in a constraint x1^2 + ... = c) gets almost
    // no damping and takes huge steps; feasibility systems are underdetermined and full of
    // such columns.
    solver_options.jacobi_scaling = false;
    solver_options.min_lm_diagonal = 1.0;
    solver_options.max_lm_diagonal = 1.0;
  }
  solver_options.update_state_every_iteration = true;
  solver_options.callbacks.push_back(&progress);
  solver_options.minimizer_progress_to_stdout = options_.verbose;
  solver_options.logging_type = options_.verbose ? ceres::PER_MINIMIZER_ITERATION : ceres::SILENT;

  std::ostringstream message;
  int residual_evaluations = 0;
  bool stopped_by_limit = false;
  // Stage 1 with the pull toward the seed (if any), stage 2 ("polish") without it, only if
  // stage 1 did not already reach the target.
  const int num_stages = num_row_residuals == 0 ? 0 : (pull_weight > 0.0 ? 2 : 1);
  for (int stage = 0; stage < num_stages; ++stage) {
    if (stage == 1) {
      double violation = std::numeric_limits<double>::infinity();
      try {
        violation = problem.MaxViolation(x);
      } catch (const std::exception&) {
      }
      if (violation <= options_.stop_fraction * options_.feasibility_tolerance) break;
      pull_weight = 0.0;
    }
    const int iterations_left = options_.max_iterations - progress.iterations();
    const double seconds_left = run.SecondsLeft();
    if (iterations_left <= 0 || seconds_left <= 0.0) {
      stopped_by_limit = true;
      break;
    }
    solver_options.function_tolerance =
        pull_weight > 0.0 ? std::max(options_.function_tolerance, options_.pull_function_tolerance)
                          : options_.function_tolerance;
    solver_options.max_num_iterations = iterations_left;
    solver_options.max_solver_time_in_seconds = seconds_left;
    std::string invalid;
    if (!solver_options.IsValid(&invalid))
      return run.Finish(result, SolveStatus::kInvalidProblem, "invalid Ceres options: " + invalid);
    ceres::Solver::Summary summary;
    ceres::Solve(solver_options, &ceres_problem, &summary);
    residual_evaluations += summary.num_residual_evaluations;
    message << (stage == 0 && num_stages == 2 ? "pull stage: " : (stage == 1 ? "; polish: " : ""))
            << ceres::TerminationTypeToString(summary.termination_type) << " (" << summary.message
            << ")";
    if (progress.cancelled() || summary.termination_type == ceres::FAILURE) break;
    if (summary.termination_type == ceres::NO_CONVERGENCE ||
        run.stop() == SolveRun::Stop::kTimeLimit) {
      stopped_by_limit = true;
      break;
    }
  }

  result.x = x;
  result.iterations = progress.iterations();
  result.function_evaluations = residual_evaluations;
  const bool evaluated = SolveRun::EvaluateFinalPoint(problem, &result, &error);
  const double tolerance = options_.feasibility_tolerance;
  if (!cache.error().empty()) message << "; " << cache.error();
  if (progress.cancelled())
    return run.Finish(result, run.StopStatus(), run.StopMessage() + "; " + message.str());
  if (!evaluated || !std::isfinite(result.max_violation) ||
      (!cache.non_finite().empty() && result.max_violation > tolerance)) {
    if (!evaluated) message << "; " << error;
    message << "; "
            << DescribeNonFiniteAt(problem, x,
                                   cache.non_finite().empty()
                                       ? std::string("the final point's constraints")
                                       : cache.non_finite());
    return run.Finish(result, SolveStatus::kNumericalError, message.str());
  }
  if (result.max_violation <= tolerance)
    return run.Finish(result, SolveStatus::kSolved, message.str());
  try {
    message << "; " << MakeViolationReport(problem, x, tolerance).Summary();
  } catch (const std::exception& e) {
    message << "; " << e.what();
  }
  if (stopped_by_limit) {
    if (run.PastDeadline() || run.stop() == SolveRun::Stop::kTimeLimit)
      return run.Finish(result, SolveStatus::kTimeLimit,
                        run.TimeLimitCause() + "; " + message.str());
    if (progress.iterations() >= options_.max_iterations)
      return run.Finish(result, SolveStatus::kIterationLimit,
                        run.IterationLimitCause() + "; " + message.str());
    return run.Finish(result, SolveStatus::kIterationLimit, message.str());
  }
  return run.Finish(result, SolveStatus::kInfeasible, message.str());
}

}  // namespace wbp
