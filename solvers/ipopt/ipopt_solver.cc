#include "solvers/ipopt/ipopt_solver.h"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>
#include <utility>

#include "core/nlp/violation_report.h"
#include "solvers/blas_threads.h"
#include "solvers/ipopt/active_set_newton.h"
#include "solvers/ipopt/ldl_ma27.h"
#include "solvers/ipopt/mumps_guard.h"
#include "solvers/solve_preparation.h"
#include "solvers/solve_run.h"
#include "solvers/unit_quaternion_rows.h"

namespace wbp {
namespace {

using Ipopt::Index;
using Ipopt::Number;

/// IPOPT's view of a wbp Problem, with one equality row |q|^2 = 1 appended per unit quaternion.
/// Holds every evaluation buffer, so the evaluation callbacks do not allocate.
class ProblemTnlp : public Ipopt::TNLP {
 public:
  ProblemTnlp(Problem& problem, const WarmStart& start, const IpoptOptions& options,
              bool exact_hessian, SolveRun& run)
      : problem_(problem),
        options_(options),
        exact_hessian_(exact_hessian),
        start_(start),
        quaternions_(problem),
        num_problem_rows_(problem.num_constraints()),
        run_(run) {
    g_.resize(num_problem_rows_);
    gradient_.resize(problem.num_variables());
    jacobian_values_.resize(static_cast<int>(problem.jacobian_rows().size()));
    if (exact_hessian_) {
      hessian_rows_ = problem.hessian_rows();
      hessian_cols_ = problem.hessian_cols();
      problem_hessian_values_.resize(static_cast<int>(hessian_rows_.size()));
      problem_lambda_.resize(num_problem_rows_);
      std::map<std::pair<int, int>, int> index_of;
      for (int k = 0; k < static_cast<int>(hessian_rows_.size()); ++k)
        index_of[{hessian_rows_[k], hessian_cols_[k]}] = k;
      // d2(|q|^2)/dq2 = 2 I: one diagonal entry per quaternion coordinate, merged with the
      // problem's own entry where it has one (IPOPT gets unique triplets).
      for (int q = 0; q < quaternions_.num_rows(); ++q) {
        for (int i = 0; i < 4; ++i) {
          const int v = quaternions_.jacobian_column(q, i);
          auto it = index_of.find({v, v});
          if (it == index_of.end()) {
            it = index_of.emplace(std::make_pair(v, v), static_cast<int>(hessian_rows_.size()))
                     .first;
            hessian_rows_.push_back(v);
            hessian_cols_.push_back(v);
          }
          quaternion_hessian_index_.push_back(it->second);
        }
      }
    }
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = problem_.num_variables();
    m = num_problem_rows_ + quaternions_.num_rows();
    nnz_jac_g =
        static_cast<Index>(problem_.jacobian_rows().size()) + quaternions_.num_jacobian_entries();
    nnz_h_lag = exact_hessian_ ? static_cast<Index>(hessian_rows_.size()) : 0;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    // IPOPT treats |bound| >= nlp_upper_bound_inf as absent; +-inf maps beyond it.
    const double big = 2.0 * options_.infinite_bound;
    auto finite = [big](double v) { return std::isfinite(v) ? v : (v > 0 ? big : -big); };
    for (Index i = 0; i < n; ++i) {
      x_l[i] = finite(problem_.x_lower()[i]);
      x_u[i] = finite(problem_.x_upper()[i]);
    }
    for (Index r = 0; r < num_problem_rows_; ++r) {
      g_l[r] = finite(problem_.g_lower()[r]);
      g_u[r] = finite(problem_.g_upper()[r]);
    }
    for (Index r = num_problem_rows_; r < m; ++r) g_l[r] = g_u[r] = 0.0;  // |q|^2 - 1 = 0
    return true;
  }

  // Called only with nlp_scaling_method user-scaling (Solve sets it when some variable has a
  // scale): IPOPT then works on x / scale; the rows are scaled by the problem itself
  // (docs/trajectory.md "Row scaling"), so no row and no cost scaling here.
  bool get_scaling_parameters(Number& obj_scaling, bool& use_x_scaling, Index n, Number* x_scaling,
                              bool& use_g_scaling, Index m, Number* g_scaling) override {
    obj_scaling = 1.0;
    use_x_scaling = true;
    for (Index i = 0; i < n; ++i) x_scaling[i] = 1.0 / problem_.x_scale()[i];
    use_g_scaling = false;
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L, Number* z_U,
                          Index m, bool init_lambda, Number* lambda) override {
    // A dual start is asked for only with warm_start_init_point, which Solve sets only when
    // the warm start has multipliers; missing ones start at 0.
    if ((init_z || init_lambda) && !start_.has_multipliers()) return false;
    if (init_x) Eigen::Map<Eigen::VectorXd>(x, n) = start_.x;
    if (init_z) {
      Eigen::Map<Eigen::VectorXd> lower(z_L, n), upper(z_U, n);
      lower.setZero();
      upper.setZero();
      if (start_.lower_bound_multipliers.size() == n) lower = start_.lower_bound_multipliers;
      if (start_.upper_bound_multipliers.size() == n) upper = start_.upper_bound_multipliers;
    }
    if (init_lambda) {
      Eigen::Map<Eigen::VectorXd> all(lambda, m);
      all.setZero();
      if (start_.constraint_multipliers.size() == num_problem_rows_)
        all.head(num_problem_rows_) = start_.constraint_multipliers;
      if (start_.quaternion_multipliers.size() == quaternions_.num_rows())
        all.tail(quaternions_.num_rows()) = start_.quaternion_multipliers;
    }
    return true;
  }

  bool eval_f(Index n, const Number* x, bool new_x, Number& obj_value) override {
    return Guard("cost", x, n, [&] {
      obj_value = problem_.EvaluateCost(Eigen::Map<const Eigen::VectorXd>(x, n), nullptr);
      if (!std::isfinite(obj_value)) NoteNonFinite("the cost");
    });
  }

  bool eval_grad_f(Index n, const Number* x, bool new_x, Number* grad_f) override {
    return Guard("cost gradient", x, n, [&] {
      problem_.EvaluateCost(Eigen::Map<const Eigen::VectorXd>(x, n), &gradient_);
      Eigen::Map<Eigen::VectorXd>(grad_f, n) = gradient_;
      if (!gradient_.allFinite()) {
        for (Index i = 0; i < n; ++i)
          if (!std::isfinite(gradient_[i])) {
            NoteNonFinite("the cost gradient wrt " + problem_.variable_name(i));
            break;
          }
      }
    });
  }

  bool eval_g(Index n, const Number* x, bool new_x, Index m, Number* g) override {
    return Guard("constraints", x, n, [&] {
      Eigen::Map<const Eigen::VectorXd> xv(x, n);
      problem_.EvaluateConstraints(xv, g_);
      Eigen::Map<Eigen::VectorXd>(g, num_problem_rows_) = g_;
      quaternions_.Residuals(x, g + num_problem_rows_);
      if (!g_.allFinite()) {
        for (int r = 0; r < num_problem_rows_; ++r)
          if (!std::isfinite(g_[r])) {
            NoteNonFinite("constraint row " + problem_.constraint_row_name(r));
            break;
          }
      }
    });
  }

  bool eval_jac_g(Index n, const Number* x, bool new_x, Index m, Index nele_jac, Index* iRow,
                  Index* jCol, Number* values) override {
    const int problem_nnz = static_cast<int>(problem_.jacobian_rows().size());
    if (values == nullptr) {
      for (int k = 0; k < problem_nnz; ++k) {
        iRow[k] = problem_.jacobian_rows()[k];
        jCol[k] = problem_.jacobian_cols()[k];
      }
      int k = problem_nnz;
      for (int q = 0; q < quaternions_.num_rows(); ++q)
        for (int i = 0; i < 4; ++i, ++k) {
          iRow[k] = num_problem_rows_ + q;
          jCol[k] = quaternions_.jacobian_column(q, i);
        }
      return true;
    }
    return Guard("constraint Jacobian", x, n, [&] {
      Eigen::Map<const Eigen::VectorXd> xv(x, n);
      problem_.EvaluateJacobian(xv, jacobian_values_);
      Eigen::Map<Eigen::VectorXd>(values, problem_nnz) = jacobian_values_;
      quaternions_.JacobianValues(x, values + problem_nnz);
      if (!jacobian_values_.allFinite()) {
        for (int e = 0; e < problem_nnz; ++e)
          if (!std::isfinite(jacobian_values_[e])) {
            NoteNonFinite("the Jacobian of " +
                          problem_.constraint_row_name(problem_.jacobian_rows()[e]) + " wrt " +
                          problem_.variable_name(problem_.jacobian_cols()[e]));
            break;
          }
      }
    });
  }

  bool eval_h(Index n, const Number* x, bool new_x, Number obj_factor, Index m,
              const Number* lambda, bool new_lambda, Index nele_hess, Index* iRow, Index* jCol,
              Number* values) override {
    if (!exact_hessian_) return false;
    if (values == nullptr) {
      for (size_t k = 0; k < hessian_rows_.size(); ++k) {
        iRow[k] = hessian_rows_[k];
        jCol[k] = hessian_cols_[k];
      }
      return true;
    }
    return Guard("Lagrangian Hessian", x, n, [&] {
      problem_lambda_ = Eigen::Map<const Eigen::VectorXd>(lambda, num_problem_rows_);
      problem_.EvaluateHessian(Eigen::Map<const Eigen::VectorXd>(x, n), obj_factor, problem_lambda_,
                               problem_hessian_values_);
      Eigen::Map<Eigen::VectorXd> out(values, nele_hess);
      out.setZero();
      out.head(problem_hessian_values_.size()) = problem_hessian_values_;
      // The Hessian of mu_q (|q|^2 - 1) is 2 mu_q I.
      for (int q = 0; q < quaternions_.num_rows(); ++q)
        for (int i = 0; i < 4; ++i)
          out[quaternion_hessian_index_[4 * q + i]] += 2.0 * lambda[num_problem_rows_ + q];
      if (!problem_hessian_values_.allFinite()) NoteNonFinite("the Lagrangian Hessian");
    });
  }

  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number* z_L,
                         const Number* z_U, Index m, const Number* g, const Number* lambda,
                         Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override {
    if (x != nullptr) x_final_ = Eigen::Map<const Eigen::VectorXd>(x, n);
    if (z_L != nullptr && z_U != nullptr && lambda != nullptr) {
      z_lower_final_ = Eigen::Map<const Eigen::VectorXd>(z_L, n);
      z_upper_final_ = Eigen::Map<const Eigen::VectorXd>(z_U, n);
      lambda_final_ = Eigen::Map<const Eigen::VectorXd>(lambda, m);
    }
  }

  bool intermediate_callback(Ipopt::AlgorithmMode mode, Index iter, Number obj_value, Number inf_pr,
                             Number inf_du, Number mu, Number d_norm, Number regularization_size,
                             Number alpha_du, Number alpha_pr, Index ls_trials,
                             const Ipopt::IpoptData* ip_data,
                             Ipopt::IpoptCalculatedQuantities* ip_cq) override {
    last_iteration_ = iter;
    IterationInfo info;
    info.iteration = iter;
    info.cost = obj_value;
    info.max_violation = inf_pr;
    return run_.OnIteration(info);
  }

  const Eigen::VectorXd& x_final() const { return x_final_; }
  /// The last iteration number IPOPT reported to intermediate_callback (0 if none).
  int last_iteration() const { return last_iteration_; }
  /// IPOPT's final multipliers (empty if it returned none): z_L, z_U and lambda over every
  /// IPOPT row (the problem's, then the |q|^2 = 1 rows).
  const Eigen::VectorXd& z_lower_final() const { return z_lower_final_; }
  const Eigen::VectorXd& z_upper_final() const { return z_upper_final_; }
  const Eigen::VectorXd& lambda_final() const { return lambda_final_; }
  const std::string& non_finite() const { return non_finite_; }
  /// The point of the first non-finite evaluation (empty if none).
  const Eigen::VectorXd& non_finite_x() const { return non_finite_x_; }
  const std::string& error() const { return error_; }

 private:
  // Runs an evaluation; an exception from a term becomes `false` (IPOPT then cuts the step or
  // stops) and is remembered for the result message.
  template <typename F>
  bool Guard(const char* what, const Number* x, Index n, F&& evaluate) {
    current_x_ = x;
    current_n_ = n;
    try {
      evaluate();
      return true;
    } catch (const std::exception& e) {
      if (error_.empty()) error_ = std::string("evaluating the ") + what + " threw: " + e.what();
      return false;
    }
  }
  // Remembers the first non-finite evaluation and its point (allocates, once, on error only).
  void NoteNonFinite(const std::string& where) {
    if (!non_finite_.empty()) return;
    non_finite_ = where;
    non_finite_x_ = Eigen::Map<const Eigen::VectorXd>(current_x_, current_n_);
  }

  Problem& problem_;
  const IpoptOptions& options_;
  const bool exact_hessian_;
  const WarmStart& start_;
  const UnitQuaternionRows quaternions_;
  const int num_problem_rows_;
  SolveRun& run_;
  Eigen::VectorXd g_, gradient_, jacobian_values_, problem_hessian_values_, problem_lambda_;
  std::vector<int> hessian_rows_, hessian_cols_;
  std::vector<int> quaternion_hessian_index_;
  Eigen::VectorXd x_final_, z_lower_final_, z_upper_final_, lambda_final_;
  int last_iteration_ = 0;
  std::string non_finite_;
  Eigen::VectorXd non_finite_x_;
  const Number* current_x_ = nullptr;
  Index current_n_ = 0;
  std::string error_;
};

const char* IpoptStatusName(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded:
      return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level:
      return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected:
      return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates:
      return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop:
      return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found:
      return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed:
      return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation:
      return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition:
      return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option:
      return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected:
      return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception:
      return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown:
      return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory:
      return "Insufficient_Memory";
    case Ipopt::Internal_Error:
      return "Internal_Error";
  }
  return "unknown IPOPT status";
}

}  // namespace

bool IpoptOptions::Validate(std::string* error) const {
  if (!CommonSolverOptions::Validate(error)) return false;
  auto fail = [&](const std::string& message) {
    if (error) *error = "IpoptOptions: " + message;
    return false;
  };
  if (hessian != "exact" && hessian != "limited-memory" && hessian != "auto")
    return fail("hessian must be \"exact\", \"limited-memory\" or \"auto\", got \"" + hessian +
                "\"");
  if (print_level < 0 || print_level > 12)
    return fail("print_level must be in [0, 12], got " + std::to_string(print_level));
  if (mu_strategy != "monotone" && mu_strategy != "adaptive")
    return fail("mu_strategy must be \"monotone\" or \"adaptive\", got \"" + mu_strategy + "\"");
  if (limited_memory_history <= 0) return fail("limited_memory_history must be positive");
  if (!(infinite_bound > 0.0) || !std::isfinite(infinite_bound))
    return fail("infinite_bound must be positive and finite");
  if (!(warm_start_bound_push > 0.0 && warm_start_bound_push < 0.5))
    return fail("warm_start_bound_push must be in (0, 0.5)");
  if (!(warm_start_mult_bound_push > 0.0) || !std::isfinite(warm_start_mult_bound_push))
    return fail("warm_start_mult_bound_push must be positive and finite");
  if (!(warm_start_mu_init > 0.0) || !std::isfinite(warm_start_mu_init))
    return fail("warm_start_mu_init must be positive and finite");
  if (!(primal_warm_start_mu_init >= 0.0) || !std::isfinite(primal_warm_start_mu_init))
    return fail("primal_warm_start_mu_init must be non-negative and finite");
  if (!std::isfinite(bound_relax_factor))
    return fail("bound_relax_factor must be finite (negative: 1e-2 x feasibility_tolerance)");
  return true;
}

double IpoptOptions::EffectiveBoundRelaxFactor() const {
  if (bound_relax_factor >= 0.0) return bound_relax_factor;
  return std::min(1e-8, 1e-2 * feasibility_tolerance);
}

IpoptSolver::IpoptSolver() : IpoptSolver(IpoptOptions()) {}

IpoptSolver::IpoptSolver(IpoptOptions options) : options_(std::move(options)) {}

SolveResult IpoptSolver::DoSolve(Problem& problem, const WarmStart& warm_start,
                                 const SolveLimits& limits) {
  SolveRun run(name(), options_, limits);
  SolveResult result;
  std::string error;
  if (!options_.Validate(&error)) return run.Finish(result, SolveStatus::kInvalidProblem, error);
  if (options_.blas_threads > 0) LimitBlasThreads(options_.blas_threads);
  WarmStart start = warm_start;
  if (!PrepareProblemForSolve(problem, warm_start.x, &start.x, &error))
    return run.Finish(result, SolveStatus::kInvalidProblem, error);
  const int n = problem.num_variables(), m = problem.num_constraints();

  bool exact_hessian = problem.has_exact_hessian();
  if (options_.hessian == "exact" && !exact_hessian)
    return run.Finish(result, SolveStatus::kInvalidProblem,
                      "hessian = \"exact\" but some constraint or cost term provides no Hessian "
                      "(use \"limited-memory\" or \"auto\")");
  if (options_.hessian == "limited-memory") exact_hessian = false;

  // A re-solve from a nearby problem's answer: Newton on the KKT conditions first.
  std::string newton_note;
  int newton_iterations = 0;
  if (start.near_solution && start.has_multipliers() && exact_hessian &&
      options_.warm_start_newton_iterations > 0) {
    ActiveSetNewtonOptions newton;
    newton.max_iterations = options_.warm_start_newton_iterations;
    newton.feasibility_tolerance = options_.feasibility_tolerance;
    newton.optimality_tolerance = options_.optimality_tolerance;
    // IPOPT's delta_c at its final mu; with jacobian_regularization 0 (IPOPT: none) the Newton
    // step still needs one for the redundant rows, and takes IPOPT's default 1e-8.
    const double delta_c =
        options_.jacobian_regularization > 0.0 ? options_.jacobian_regularization : 1e-8;
    newton.constraint_regularization = delta_c * kFinalBarrierFourthRoot;
    newton.infinite_bound = options_.infinite_bound;
    SolveResult newton_result;
    const ActiveSetNewtonReport report =
        ActiveSetNewton(problem, start, newton, run, &newton_result);
    newton_iterations = report.iterations;
    if (report.converged && SolveRun::EvaluateFinalPoint(problem, &newton_result, &error) &&
        newton_result.max_violation <= options_.feasibility_tolerance) {
      return run.Finish(
          newton_result, SolveStatus::kSolved,
          "active-set Newton from the primal-dual warm start " + report.reason + "; IPOPT not run");
    }
    if (run.stop() != SolveRun::Stop::kNone) {
      return run.Finish(newton_result, run.StopStatus(),
                        run.StopMessage() + " (active-set Newton from the warm start)");
    }
    newton_note = "active-set Newton from the warm start: " + report.reason + "; then IPOPT: ";
  }

  // MUMPS is serialised by wbp's dmumps_c override when that is the one IPOPT calls, else by
  // holding this lock for the whole solve (see mumps_guard.h).
  std::unique_lock<std::mutex> whole_solve_lock = LockIpoptSolveIfNeeded();
  const double seconds_left = run.SecondsLeft();
  if (seconds_left <= 0.0) {
    run.NoteTimeLimit(0);
    result.x = start.x;
    SolveRun::EvaluateFinalPoint(problem, &result, &error);
    return run.Finish(result, SolveStatus::kTimeLimit, run.StopMessage());
  }

  Ipopt::SmartPtr<ProblemTnlp> tnlp = new ProblemTnlp(problem, start, options_, exact_hessian, run);
  // A console journal only when output is wanted (print_level 0 prints nothing anyway).
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app =
      new Ipopt::IpoptApplication(options_.print_level > 0);
  app->RethrowNonIpoptException(false);
  Ipopt::SmartPtr<Ipopt::OptionsList> opts = app->Options();
  bool options_ok = true;
  options_ok &= opts->SetIntegerValue("print_level", options_.print_level);
  options_ok &= opts->SetStringValue("sb", "yes");
  options_ok &= opts->SetIntegerValue("max_iter", options_.max_iterations);
  // IPOPT's own CPU-time limit is a backstop; the wall-clock deadline is checked every
  // iteration (intermediate_callback).
  options_ok &= opts->SetNumericValue("max_cpu_time", seconds_left);
  options_ok &= opts->SetNumericValue("tol", options_.optimality_tolerance);
  options_ok &= opts->SetNumericValue("constr_viol_tol", options_.feasibility_tolerance);
  options_ok &=
      opts->SetNumericValue("acceptable_constr_viol_tol", 10.0 * options_.feasibility_tolerance);
  // IPOPT's final point as it is, not projected into the unrelaxed bounds (IpoptOptions::
  // bound_relax_factor says why).
  options_ok &= opts->SetNumericValue("bound_relax_factor", options_.EffectiveBoundRelaxFactor());
  options_ok &= opts->SetStringValue("honor_original_bounds", "no");
  if (options_.ipopt_linear_solver == "ldl") {
    // wbp's LDL^T (ldl_ma27.h) through IPOPT's MA27 interface. IPOPT would scale the system
    // with HSL's MC19 for MA27, which is not there.
    RegisterLdlAsIpoptMa27();
    options_ok &= opts->SetStringValue("linear_solver", "ma27");
    options_ok &= opts->SetStringValue("linear_system_scaling", "none");
  } else {
    options_ok &= opts->SetStringValue("linear_solver", options_.ipopt_linear_solver);
  }
  options_ok &= opts->SetStringValue("mu_strategy", options_.mu_strategy);
  options_ok &=
      opts->SetNumericValue("jacobian_regularization_value", options_.jacobian_regularization);
  options_ok &=
      opts->SetStringValue("hessian_approximation", exact_hessian ? "exact" : "limited-memory");
  options_ok &=
      opts->SetIntegerValue("limited_memory_max_history", options_.limited_memory_history);
  options_ok &= opts->SetNumericValue("nlp_lower_bound_inf", -options_.infinite_bound);
  options_ok &= opts->SetNumericValue("nlp_upper_bound_inf", options_.infinite_bound);
  // Variables with a typical magnitude other than 1 (Problem::x_scale, e.g. forces in N of a
  // heavy robot): IPOPT's user scaling of x (get_scaling_parameters). Otherwise IPOPT's
  // default gradient-based row scaling, as before.
  if ((problem.x_scale().array() != 1.0).any()) {
    options_ok &= opts->SetStringValue("nlp_scaling_method", "user-scaling");
  }
  const bool dual_warm_start = start.has_multipliers();
  if (dual_warm_start) {
    // Start from the given primal-dual point, pushed only slightly into the interior, with a
    // barrier parameter that matches a nearly converged point.
    options_ok &= opts->SetStringValue("warm_start_init_point", "yes");
    options_ok &= opts->SetNumericValue("warm_start_bound_push", options_.warm_start_bound_push);
    options_ok &= opts->SetNumericValue("warm_start_bound_frac", options_.warm_start_bound_push);
    options_ok &=
        opts->SetNumericValue("warm_start_slack_bound_push", options_.warm_start_bound_push);
    options_ok &=
        opts->SetNumericValue("warm_start_slack_bound_frac", options_.warm_start_bound_push);
    options_ok &=
        opts->SetNumericValue("warm_start_mult_bound_push", options_.warm_start_mult_bound_push);
    options_ok &= opts->SetNumericValue("mu_init", options_.warm_start_mu_init);
  } else if (start.near_solution && options_.primal_warm_start_mu_init > 0.0) {
    options_ok &= opts->SetNumericValue("mu_init", options_.primal_warm_start_mu_init);
  }
  if (!options_ok)
    return run.Finish(result, SolveStatus::kInvalidProblem, "IPOPT rejected an option");

  // "": do not read an ipopt.opt from the working directory; only our options apply.
  Ipopt::ApplicationReturnStatus status = app->Initialize("");
  if (status != Ipopt::Solve_Succeeded)
    return run.Finish(
        result, SolveStatus::kInvalidProblem,
        std::string("IpoptApplication::Initialize failed: ") + IpoptStatusName(status));
  status = app->OptimizeTNLP(Ipopt::GetRawPtr(tnlp));
  if (whole_solve_lock.owns_lock()) whole_solve_lock.unlock();

  // IPOPT keeps no statistics after some failures (Invalid_Number_Detected): count from the
  // intermediate callback then.
  result.iterations = tnlp->last_iteration();
  if (Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics(); Ipopt::IsValid(stats)) {
    result.iterations = stats->IterationCount();
    Index obj = 0, con = 0, grad = 0, jac = 0, hess = 0;
    stats->NumberOfEvaluations(obj, con, grad, jac, hess);
    result.function_evaluations = obj;
  }
  result.x = tnlp->x_final().size() == n ? tnlp->x_final() : start.x;
  const int num_quaternions = static_cast<int>(problem.unit_quaternion_offsets().size());
  if (tnlp->x_final().size() == n && tnlp->lambda_final().size() == m + num_quaternions) {
    result.multiplier_source = MultiplierSource::kSolver;
    result.constraint_multipliers = tnlp->lambda_final().head(m);
    result.quaternion_multipliers = tnlp->lambda_final().tail(num_quaternions);
    result.lower_bound_multipliers = tnlp->z_lower_final();
    result.upper_bound_multipliers = tnlp->z_upper_final();
  }
  const bool evaluated = SolveRun::EvaluateFinalPoint(problem, &result, &error);

  const double tolerance = options_.feasibility_tolerance;
  const bool feasible = evaluated && result.max_violation <= tolerance;
  std::ostringstream message;
  message << newton_note;
  if (run.stop() != SolveRun::Stop::kNone) message << run.StopMessage() << " (";
  message << IpoptStatusName(status) << " after " << result.iterations << " iterations";
  if (run.stop() != SolveRun::Stop::kNone) message << ")";
  if (dual_warm_start) message << " from a primal-dual warm start";
  if (!dual_warm_start && start.near_solution && options_.primal_warm_start_mu_init > 0.0)
    message << " from a primal warm start (mu_init " << options_.primal_warm_start_mu_init << ")";
  if (!tnlp->error().empty()) message << "; " << tnlp->error();
  if (!evaluated) message << "; " << error;
  if (!tnlp->non_finite().empty() && (status == Ipopt::Invalid_Number_Detected || !feasible))
    message << "; " << DescribeNonFiniteAt(problem, tnlp->non_finite_x(), tnlp->non_finite());
  if (evaluated && !feasible) {
    try {
      message << "; " << MakeViolationReport(problem, result.x, tolerance).Summary();
    } catch (const std::exception& e) {
      message << "; " << e.what();
    }
  }

  SolveStatus mapped = SolveStatus::kNumericalError;
  switch (status) {
    case Ipopt::Solve_Succeeded:
    case Ipopt::Solved_To_Acceptable_Level:
    case Ipopt::Feasible_Point_Found:
      mapped = feasible ? SolveStatus::kSolved : SolveStatus::kInfeasible;
      break;
    case Ipopt::Infeasible_Problem_Detected:
      mapped = SolveStatus::kInfeasible;
      break;
    case Ipopt::Maximum_Iterations_Exceeded:
      mapped = SolveStatus::kIterationLimit;
      message << "; " << run.IterationLimitCause();
      break;
    case Ipopt::Maximum_CpuTime_Exceeded:
      mapped = SolveStatus::kTimeLimit;
      message << "; " << run.TimeLimitCause();
      break;
    case Ipopt::User_Requested_Stop:
      mapped = run.stop() == SolveRun::Stop::kNone ? SolveStatus::kCancelled : run.StopStatus();
      break;
    case Ipopt::Restoration_Failed:
      mapped = feasible ? SolveStatus::kNumericalError : SolveStatus::kInfeasible;
      break;
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
    case Ipopt::Invalid_Problem_Definition:
    case Ipopt::Invalid_Option:
      mapped = SolveStatus::kInvalidProblem;
      break;
    default:
      mapped = SolveStatus::kNumericalError;
      break;
  }
  // Restoration failing right after NaN trial points is a numerical failure, not a proof of
  // infeasibility. (Other NaN-related ends map to kNumericalError above.)
  if (!tnlp->non_finite().empty() && status == Ipopt::Restoration_Failed)
    mapped = SolveStatus::kNumericalError;
  if (!evaluated && (mapped == SolveStatus::kSolved || mapped == SolveStatus::kInfeasible))
    mapped = SolveStatus::kNumericalError;
  result.iterations += newton_iterations;  // The Newton iterations before IPOPT's count too.
  return run.Finish(result, mapped, message.str());
}

}  // namespace wbp
