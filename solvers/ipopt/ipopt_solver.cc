#include "solvers/ipopt/ipopt_solver.h"

#include <dlfcn.h>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>
#include <utility>

#include "core/nlp/violation_report.h"
#include "solvers/solve_preparation.h"

namespace wbp {
namespace {

using Ipopt::Index;
using Ipopt::Number;

/// What made the adapter stop IPOPT from its intermediate callback.
enum class StopReason { kNone, kUserCallback, kTimeLimit };

/// IPOPT's view of a wbp Problem, with one equality row |q|^2 = 1 appended per unit quaternion.
/// Holds every evaluation buffer, so the evaluation callbacks do not allocate.
class ProblemTnlp : public Ipopt::TNLP {
 public:
  ProblemTnlp(Problem& problem, const Eigen::VectorXd& x0, const IpoptOptions& options,
              bool exact_hessian)
      : problem_(problem),
        options_(options),
        exact_hessian_(exact_hessian),
        x0_(x0),
        quaternions_(problem.unit_quaternion_offsets()),
        num_problem_rows_(problem.num_constraints()),
        start_(std::chrono::steady_clock::now()) {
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
      for (int offset : quaternions_) {
        for (int i = 0; i < 4; ++i) {
          const int v = offset + i;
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
    m = num_problem_rows_ + static_cast<int>(quaternions_.size());
    nnz_jac_g = static_cast<Index>(problem_.jacobian_rows().size() + 4 * quaternions_.size());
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
    for (Index r = num_problem_rows_; r < m; ++r) g_l[r] = g_u[r] = 1.0;
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L, Number* z_U,
                          Index m, bool init_lambda, Number* lambda) override {
    if (init_z || init_lambda) return false;
    if (init_x) Eigen::Map<Eigen::VectorXd>(x, n) = x0_;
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
      for (size_t k = 0; k < quaternions_.size(); ++k)
        g[num_problem_rows_ + k] = xv.segment<4>(quaternions_[k]).squaredNorm();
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
      for (size_t q = 0; q < quaternions_.size(); ++q)
        for (int i = 0; i < 4; ++i, ++k) {
          iRow[k] = num_problem_rows_ + static_cast<int>(q);
          jCol[k] = quaternions_[q] + i;
        }
      return true;
    }
    return Guard("constraint Jacobian", x, n, [&] {
      Eigen::Map<const Eigen::VectorXd> xv(x, n);
      problem_.EvaluateJacobian(xv, jacobian_values_);
      Eigen::Map<Eigen::VectorXd>(values, problem_nnz) = jacobian_values_;
      int k = problem_nnz;
      for (int offset : quaternions_)
        for (int i = 0; i < 4; ++i) values[k++] = 2.0 * x[offset + i];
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
      for (size_t q = 0; q < quaternions_.size(); ++q)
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
  }

  bool intermediate_callback(Ipopt::AlgorithmMode mode, Index iter, Number obj_value, Number inf_pr,
                             Number inf_du, Number mu, Number d_norm, Number regularization_size,
                             Number alpha_du, Number alpha_pr, Index ls_trials,
                             const Ipopt::IpoptData* ip_data,
                             Ipopt::IpoptCalculatedQuantities* ip_cq) override {
    const double elapsed = ElapsedSeconds();
    if (elapsed > options_.max_seconds) {
      stop_reason_ = StopReason::kTimeLimit;
      return false;
    }
    if (options_.callback) {
      IterationInfo info;
      info.iteration = iter;
      info.cost = obj_value;
      info.max_violation = inf_pr;
      info.elapsed_seconds = elapsed;
      bool keep_going = false;
      try {
        keep_going = options_.callback(info);
      } catch (const std::exception& e) {
        error_ = std::string("the iteration callback threw: ") + e.what();
      }
      if (!keep_going) {
        stop_reason_ = StopReason::kUserCallback;
        return false;
      }
    }
    return true;
  }

  double ElapsedSeconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  const Eigen::VectorXd& x_final() const { return x_final_; }
  StopReason stop_reason() const { return stop_reason_; }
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
  const Eigen::VectorXd x0_;
  const std::vector<int> quaternions_;
  const int num_problem_rows_;
  const std::chrono::steady_clock::time_point start_;
  Eigen::VectorXd g_, gradient_, jacobian_values_, problem_hessian_values_, problem_lambda_;
  std::vector<int> hessian_rows_, hessian_cols_;
  std::vector<int> quaternion_hessian_index_;
  Eigen::VectorXd x_final_;
  StopReason stop_reason_ = StopReason::kNone;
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

// The worst violation including the |q|^2 = 1 rows the adapter adds.
double ViolationWithQuaternions(Problem& problem, const Eigen::VectorXd& x) {
  double violation = problem.MaxViolation(x);
  for (int offset : problem.unit_quaternion_offsets())
    violation = std::max(violation, std::abs(x.segment<4>(offset).squaredNorm() - 1.0));
  return violation;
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
  if (linear_solver.empty()) return fail("linear_solver must not be empty");
  if (print_level < 0 || print_level > 12)
    return fail("print_level must be in [0, 12], got " + std::to_string(print_level));
  if (mu_strategy != "monotone" && mu_strategy != "adaptive")
    return fail("mu_strategy must be \"monotone\" or \"adaptive\", got \"" + mu_strategy + "\"");
  if (limited_memory_history <= 0) return fail("limited_memory_history must be positive");
  if (!(infinite_bound > 0.0) || !std::isfinite(infinite_bound))
    return fail("infinite_bound must be positive and finite");
  return true;
}

IpoptSolver::IpoptSolver() : IpoptSolver(IpoptOptions()) {}

IpoptSolver::IpoptSolver(IpoptOptions options) : options_(std::move(options)) {}

SolveResult IpoptSolver::Solve(Problem& problem, const Eigen::VectorXd& x0) {
  const auto start = std::chrono::steady_clock::now();
  SolveResult result;
  result.solver = name();
  auto finish = [&](SolveStatus status, std::string message) {
    result.status = status;
    result.message = "ipopt: " + std::move(message);
    result.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
  };

  std::string error;
  if (!options_.Validate(&error)) return finish(SolveStatus::kInvalidProblem, error);
  Eigen::VectorXd start_x;
  if (!PrepareProblemForSolve(problem, x0, &start_x, &error))
    return finish(SolveStatus::kInvalidProblem, error);

  bool exact_hessian = problem.has_exact_hessian();
  if (options_.hessian == "exact" && !exact_hessian)
    return finish(SolveStatus::kInvalidProblem,
                  "hessian = \"exact\" but some constraint or cost term provides no Hessian "
                  "(use \"limited-memory\" or \"auto\")");
  if (options_.hessian == "limited-memory") exact_hessian = false;

  Ipopt::SmartPtr<ProblemTnlp> tnlp = new ProblemTnlp(problem, start_x, options_, exact_hessian);
  // A console journal only when output is wanted (print_level 0 prints nothing anyway).
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app =
      new Ipopt::IpoptApplication(options_.print_level > 0);
  app->RethrowNonIpoptException(false);
  Ipopt::SmartPtr<Ipopt::OptionsList> opts = app->Options();
  bool options_ok = true;
  options_ok &= opts->SetIntegerValue("print_level", options_.print_level);
  options_ok &= opts->SetStringValue("sb", "yes");
  options_ok &= opts->SetIntegerValue("max_iter", options_.max_iterations);
  options_ok &= opts->SetNumericValue("max_cpu_time", options_.max_seconds);
  options_ok &= opts->SetNumericValue("tol", options_.optimality_tolerance);
  options_ok &= opts->SetNumericValue("constr_viol_tol", options_.feasibility_tolerance);
  options_ok &=
      opts->SetNumericValue("acceptable_constr_viol_tol", 10.0 * options_.feasibility_tolerance);
  options_ok &= opts->SetStringValue("linear_solver", options_.linear_solver);
  options_ok &= opts->SetStringValue("mu_strategy", options_.mu_strategy);
  options_ok &=
      opts->SetStringValue("hessian_approximation", exact_hessian ? "exact" : "limited-memory");
  options_ok &=
      opts->SetIntegerValue("limited_memory_max_history", options_.limited_memory_history);
  options_ok &= opts->SetNumericValue("nlp_lower_bound_inf", -options_.infinite_bound);
  options_ok &= opts->SetNumericValue("nlp_upper_bound_inf", options_.infinite_bound);
  if (!options_ok) return finish(SolveStatus::kInvalidProblem, "IPOPT rejected an option");

  Ipopt::ApplicationReturnStatus status;
  {
    // "": do not read an ipopt.opt from the working directory; only our options apply.
    status = app->Initialize("");
    if (status != Ipopt::Solve_Succeeded)
      return finish(SolveStatus::kInvalidProblem,
                    std::string("IpoptApplication::Initialize failed: ") + IpoptStatusName(status));
    status = app->OptimizeTNLP(Ipopt::GetRawPtr(tnlp));
  }

  if (Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics(); Ipopt::IsValid(stats)) {
    result.iterations = stats->IterationCount();
    Index obj = 0, con = 0, grad = 0, jac = 0, hess = 0;
    stats->NumberOfEvaluations(obj, con, grad, jac, hess);
    result.function_evaluations = obj;
  }
  result.x = tnlp->x_final().size() == problem.num_variables() ? tnlp->x_final() : start_x;
  try {
    result.cost = problem.EvaluateCost(result.x, nullptr);
    result.max_violation = ViolationWithQuaternions(problem, result.x);
  } catch (const std::exception& e) {
    return finish(SolveStatus::kNumericalError,
                  std::string("evaluating the final point threw: ") + e.what());
  }

  const double tolerance = options_.feasibility_tolerance;
  const bool feasible = result.max_violation <= tolerance;
  std::ostringstream message;
  message << IpoptStatusName(status) << " after " << result.iterations << " iterations";
  if (!tnlp->error().empty()) message << "; " << tnlp->error();
  if (!tnlp->non_finite().empty() && (status == Ipopt::Invalid_Number_Detected || !feasible)) {
    std::string where = tnlp->non_finite();
    try {
      const std::string described = problem.DescribeNonFinite(tnlp->non_finite_x());
      if (!described.empty()) where = described;
    } catch (const std::exception&) {
    }
    message << "; non-finite value in " << where;
  }
  if (!feasible) message << "; " << MakeViolationReport(problem, result.x, tolerance).Summary();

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
      break;
    case Ipopt::Maximum_CpuTime_Exceeded:
      mapped = SolveStatus::kTimeLimit;
      break;
    case Ipopt::User_Requested_Stop:
      mapped = tnlp->stop_reason() == StopReason::kTimeLimit ? SolveStatus::kTimeLimit
                                                             : SolveStatus::kCancelled;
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
  return finish(mapped, message.str());
}

}  // namespace wbp

// IPOPT 3.11 calls sequential MUMPS without a lock, and MUMPS is not re-entrant (its fake MPI
// layer and Fortran module state are process-wide): two IPOPT solves in two threads crash in
// dmumps_c. IPOPT 3.14 puts a mutex around those calls; for 3.11 we do the same by
// interposing dmumps_c, the only MUMPS symbol libipopt imports: this definition precedes
// libdmumps_seq in the dynamic lookup order (libwbp_solvers is loaded before IPOPT's own
// dependencies), takes the lock and forwards to the real one. Everything else in a solve
// (evaluations, line search) still runs in parallel. See docs/solvers.md.
namespace {
std::mutex& MumpsMutex() {
  static std::mutex mutex;
  return mutex;
}
}  // namespace

extern "C" void dmumps_c(void* id) {
  using MumpsFunction = void (*)(void*);
  static const MumpsFunction real = [] {
    void* symbol = dlsym(RTLD_NEXT, "dmumps_c");
    if (symbol == nullptr) {
      std::fprintf(stderr, "wbp: cannot find MUMPS' dmumps_c behind wbp's wrapper: %s\n",
                   dlerror());
      std::abort();
    }
    MumpsFunction function;
    std::memcpy(&function, &symbol, sizeof(function));
    return function;
  }();
  std::lock_guard<std::mutex> lock(MumpsMutex());
  real(id);
}
