#include "solvers/ipopt/active_set_newton.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

extern "C" {
#include <suitesparse/amd.h>
}

#include "solvers/ipopt/supernodal_ldl.h"
#include "solvers/unit_quaternion_rows.h"

namespace wbp {

bool ActiveSetNewtonOptions::Validate(std::string* error) const {
  auto fail = [&](const std::string& message) {
    if (error) *error = "ActiveSetNewtonOptions: " + message;
    return false;
  };
  if (max_iterations <= 0) return fail("max_iterations must be positive");
  if (!(feasibility_tolerance > 0.0) || !std::isfinite(feasibility_tolerance))
    return fail("feasibility_tolerance must be positive and finite");
  if (!(optimality_tolerance > 0.0) || !std::isfinite(optimality_tolerance))
    return fail("optimality_tolerance must be positive and finite");
  if (!(constraint_regularization > 0.0) || !std::isfinite(constraint_regularization))
    return fail("constraint_regularization must be positive and finite");
  if (!(infinite_bound > 0.0) || !std::isfinite(infinite_bound))
    return fail("infinite_bound must be positive and finite");
  return true;
}

namespace {

/// Where a constraint row (or a variable) stands in the active set.
enum class Side : unsigned char {
  kInactive,  ///< Row: multiplier 0, not imposed. Variable: free.
  kLower,     ///< Held at its lower bound.
  kUpper,     ///< Held at its upper bound.
  kEquality,  ///< Lower = upper: always held.
};

/// The state of one call: the KKT structure, its factor and every evaluation buffer, allocated
/// once.
class NewtonState {
 public:
  NewtonState(Problem& problem, const ActiveSetNewtonOptions& options)
      : problem_(problem),
        options_(options),
        quaternions_(problem),
        n_(problem.num_variables()),
        m_(problem.num_constraints()),
        nq_(quaternions_.num_rows()),
        rows_(m_ + nq_),
        dim_(n_ + rows_) {
    x_.resize(n_);
    trial_x_.resize(n_);
    lambda_.setZero(rows_);
    trial_lambda_.resize(rows_);
    gradient_.resize(n_);
    g_.resize(m_);
    quaternion_residuals_.resize(nq_);
    jacobian_.resize(static_cast<int>(problem.jacobian_rows().size()));
    quaternion_jacobian_.resize(quaternions_.num_jacobian_entries());
    hessian_.resize(static_cast<int>(problem.hessian_rows().size()));
    stationarity_.resize(n_);
    added_at_.assign(m_ + n_, -1);
    feasibility_.resize(rows_);
    row_side_.assign(rows_, Side::kInactive);
    variable_side_.assign(n_, Side::kInactive);
    rhs_.resize(dim_);
    residual_.resize(dim_);
    step_.resize(dim_);
    BuildStructure();
  }

  /// False if the KKT pattern could not be ordered or analysed (nothing else is then valid).
  bool ordered() const { return ordered_; }
  /// True if the last factorisation found a zero pivot (not only a wrong inertia).
  bool last_singular() const { return last_singular_; }

  /// The start's point and the active set it implies.
  void Start(const WarmStart& start) {
    x_ = start.x;
    lambda_.setZero();
    if (start.constraint_multipliers.size() == m_) lambda_.head(m_) = start.constraint_multipliers;
    if (start.quaternion_multipliers.size() == nq_)
      lambda_.tail(nq_) = start.quaternion_multipliers;
    problem_.EvaluateConstraints(x_, g_);
    const Eigen::VectorXd &gl = problem_.g_lower(), &gu = problem_.g_upper();
    for (int i = 0; i < m_; ++i) {
      if (gl[i] == gu[i]) {
        row_side_[i] = Side::kEquality;
      } else if (lambda_[i] < 0.0 && Finite(gl[i]) && -lambda_[i] > g_[i] - gl[i]) {
        row_side_[i] = Side::kLower;
      } else if (lambda_[i] > 0.0 && Finite(gu[i]) && lambda_[i] > gu[i] - g_[i]) {
        row_side_[i] = Side::kUpper;
      } else {
        row_side_[i] = Side::kInactive;
        lambda_[i] = 0.0;
      }
    }
    for (int k = 0; k < nq_; ++k) row_side_[m_ + k] = Side::kEquality;
    const Eigen::VectorXd &xl = problem_.x_lower(), &xu = problem_.x_upper();
    for (int j = 0; j < n_; ++j) {
      const double zl =
          start.lower_bound_multipliers.size() == n_ ? start.lower_bound_multipliers[j] : 0.0;
      const double zu =
          start.upper_bound_multipliers.size() == n_ ? start.upper_bound_multipliers[j] : 0.0;
      if (xl[j] == xu[j]) {
        variable_side_[j] = Side::kEquality;
      } else if (Finite(xl[j]) && zl > x_[j] - xl[j]) {
        variable_side_[j] = Side::kLower;
      } else if (Finite(xu[j]) && zu > xu[j] - x_[j]) {
        variable_side_[j] = Side::kUpper;
      } else {
        variable_side_[j] = Side::kInactive;
      }
      PinVariable(j);
    }
  }

  /// Gradient, rows and Jacobian at (x, lambda): the KKT residual and its scaled norm.
  /// Returns false if a value is not finite.
  bool EvaluateAt(const Eigen::VectorXd& x, const Eigen::VectorXd& lambda, double* norm) {
    cost_ = problem_.EvaluateCost(x, &gradient_);
    problem_.EvaluateConstraints(x, g_);
    problem_.EvaluateJacobian(x, jacobian_);
    quaternions_.Residuals(x.data(), quaternion_residuals_.data());
    quaternions_.JacobianValues(x.data(), quaternion_jacobian_.data());
    stationarity_ = gradient_;
    const std::vector<int>&rows = problem_.jacobian_rows(), &cols = problem_.jacobian_cols();
    for (int t = 0; t < jacobian_.size(); ++t)
      stationarity_[cols[t]] += jacobian_[t] * lambda[rows[t]];
    for (int k = 0; k < nq_; ++k)
      for (int i = 0; i < 4; ++i)
        stationarity_[quaternions_.jacobian_column(k, i)] +=
            quaternion_jacobian_[4 * k + i] * lambda[m_ + k];
    double sum = 0.0;
    for (int j = 0; j < n_; ++j) {
      const double scaled =
          variable_side_[j] == Side::kInactive ? stationarity_[j] * problem_.x_scale()[j] : 0.0;
      sum += scaled * scaled;
    }
    for (int i = 0; i < rows_; ++i) {
      feasibility_[i] = row_side_[i] == Side::kInactive ? 0.0 : RowValue(i) - Target(i);
      sum += feasibility_[i] * feasibility_[i];
    }
    *norm = std::sqrt(sum);
    return std::isfinite(*norm) && std::isfinite(cost_);
  }

  /// Factorises the KKT matrix at x_ (its Hessian evaluated at lambda_) with `delta_w` on the
  /// free variables' diagonal. Returns true if it is regular with the inertia of a minimum.
  bool Factorize(double delta_w, bool evaluate_hessian) {
    // The Jacobian's buffers hold x_'s values (EvaluateResidual ran there last).
    if (evaluate_hessian) problem_.EvaluateHessian(x_, 1.0, lambda_.head(m_), hessian_);
    double* values = reals_.data();
    int t = 0;
    const std::vector<int>&hr = problem_.hessian_rows(), &hc = problem_.hessian_cols();
    for (int k = 0; k < hessian_.size(); ++k)
      values[t++] = Free(hr[k]) && Free(hc[k]) ? hessian_[k] : 0.0;
    for (int k = 0; k < nq_; ++k)
      for (int i = 0; i < 4; ++i)
        values[t++] = Free(quaternions_.jacobian_column(k, i)) ? 2.0 * lambda_[m_ + k] : 0.0;
    for (int j = 0; j < n_; ++j) values[t++] = Free(j) ? delta_w : 1.0;
    const std::vector<int>&jr = problem_.jacobian_rows(), &jc = problem_.jacobian_cols();
    for (int k = 0; k < jacobian_.size(); ++k)
      values[t++] = row_side_[jr[k]] != Side::kInactive && Free(jc[k]) ? jacobian_[k] : 0.0;
    for (int k = 0; k < nq_; ++k)
      for (int i = 0; i < 4; ++i)
        values[t++] =
            Free(quaternions_.jacobian_column(k, i)) ? quaternion_jacobian_[4 * k + i] : 0.0;
    for (int i = 0; i < rows_; ++i)
      values[t++] = row_side_[i] == Side::kInactive ? -1.0 : -options_.constraint_regularization;
    ++factorizations_;
    const LdlFactorization f = FactorizeSupernodalLdl(structure_.data(), reals_.data());
    last_singular_ = f.singular;
    return !f.singular && f.negative_pivots == rows_;
  }

  /// The Newton step for the residual last evaluated at (x_, lambda_), with one step of
  /// iterative refinement against the factorised matrix.
  void SolveStep() {
    for (int j = 0; j < n_; ++j)
      rhs_[j] = variable_side_[j] == Side::kInactive ? -stationarity_[j] : 0.0;
    for (int i = 0; i < rows_; ++i) rhs_[n_ + i] = -feasibility_[i];
    step_ = rhs_;
    SolveSupernodalLdl(structure_.data(), reals_.data(), step_.data(), work_.data());
    // residual = rhs - K step, K from its lower-triangular triplets.
    residual_ = rhs_;
    const double* values = reals_.data();
    for (int t = 0; t < nonzeros_; ++t) {
      const int r = irn_[t], c = icn_[t];
      residual_[r] -= values[t] * step_[c];
      if (r != c) residual_[c] -= values[t] * step_[r];
    }
    SolveSupernodalLdl(structure_.data(), reals_.data(), residual_.data(), work_.data());
    step_ += residual_;
  }

  /// The residual at the trial point (its buffers then hold the trial's values).
  bool EvaluateTrial(double* norm) {
    at_current_ = false;
    return EvaluateAt(trial_x_, trial_lambda_, norm);
  }
  /// The residual at the current point.
  bool EvaluateResidual(double* norm) {
    at_current_ = true;
    return EvaluateAt(x_, lambda_, norm);
  }
  /// Re-evaluates at the current point if the buffers hold a rejected trial's values.
  void EnsureCurrent() {
    double norm = 0.0;
    if (!at_current_) EvaluateResidual(&norm);
  }

  /// trial = current + alpha * step.
  void MakeTrial(double alpha) {
    trial_x_ = x_ + alpha * step_.head(n_);
    trial_lambda_ = lambda_ + alpha * step_.tail(rows_);
  }
  void AcceptTrial() {
    x_.swap(trial_x_);
    lambda_.swap(trial_lambda_);
    at_current_ = true;
  }

  /// Moves inactive rows and free variables that x_ violates by more than `slack` into the
  /// active set; returns how many. Needs g_ at x_.
  int ActivateViolated(double slack) {
    int added = 0;
    ++iteration_;
    const Eigen::VectorXd &gl = problem_.g_lower(), &gu = problem_.g_upper();
    for (int i = 0; i < m_; ++i) {
      if (row_side_[i] != Side::kInactive) continue;
      if (Finite(gl[i]) && g_[i] < gl[i] - slack) {
        row_side_[i] = Side::kLower;
        added_at_[i] = iteration_;
        ++added;
      } else if (Finite(gu[i]) && g_[i] > gu[i] + slack) {
        row_side_[i] = Side::kUpper;
        added_at_[i] = iteration_;
        ++added;
      }
    }
    const Eigen::VectorXd &xl = problem_.x_lower(), &xu = problem_.x_upper();
    for (int j = 0; j < n_; ++j) {
      if (variable_side_[j] != Side::kInactive) continue;
      if (Finite(xl[j]) && x_[j] < xl[j] - slack) {
        variable_side_[j] = Side::kLower;
      } else if (Finite(xu[j]) && x_[j] > xu[j] + slack) {
        variable_side_[j] = Side::kUpper;
      } else {
        continue;
      }
      PinVariable(j);
      added_at_[m_ + j] = iteration_;
      ++added;
    }
    return added;
  }

  /// IPOPT's s_d: max(1, mean magnitude of the multipliers / 100).
  double DualScale() const {
    double sum = lambda_.lpNorm<1>();
    for (int j = 0; j < n_; ++j)
      if (variable_side_[j] != Side::kInactive) sum += std::abs(stationarity_[j]);
    return std::max(1.0, sum / (100.0 * (n_ + rows_)));
  }
  /// Largest scaled stationarity entry of the free variables.
  double Stationarity() const {
    double worst = 0.0;
    for (int j = 0; j < n_; ++j)
      if (variable_side_[j] == Side::kInactive)
        worst = std::max(worst, std::abs(stationarity_[j] * problem_.x_scale()[j]));
    return worst;
  }
  /// Worst violation of every row (quaternions included) and bound at x_, from g_.
  double Violation() const {
    double worst = 0.0;
    const Eigen::VectorXd &gl = problem_.g_lower(), &gu = problem_.g_upper();
    for (int i = 0; i < m_; ++i) worst = std::max({worst, gl[i] - g_[i], g_[i] - gu[i]});
    for (int k = 0; k < nq_; ++k) worst = std::max(worst, std::abs(quaternion_residuals_[k]));
    const Eigen::VectorXd &xl = problem_.x_lower(), &xu = problem_.x_upper();
    for (int j = 0; j < n_; ++j) worst = std::max({worst, xl[j] - x_[j], x_[j] - xu[j]});
    return worst;
  }

  /// Drops active inequality rows and bounds whose multiplier has the wrong sign by more than
  /// `tolerance` (bounds: z_L = stationarity at a lower bound, z_U = -stationarity at an upper
  /// one); with `keep_new`, not those that joined at this iteration (their multipliers come from
  /// one step). Returns how many. Needs the residual at x_.
  int DropWrongSigns(double tolerance, bool keep_new) {
    auto is_new = [&](int k) { return keep_new && added_at_[k] == iteration_; };
    int dropped = 0;
    for (int i = 0; i < m_; ++i) {
      const bool wrong = (row_side_[i] == Side::kLower && lambda_[i] > tolerance) ||
                         (row_side_[i] == Side::kUpper && lambda_[i] < -tolerance);
      if (!wrong || is_new(i)) continue;
      row_side_[i] = Side::kInactive;
      lambda_[i] = 0.0;
      ++dropped;
    }
    for (int j = 0; j < n_; ++j) {
      const bool wrong = (variable_side_[j] == Side::kLower && stationarity_[j] < -tolerance) ||
                         (variable_side_[j] == Side::kUpper && stationarity_[j] > tolerance);
      if (!wrong || is_new(m_ + j)) continue;
      variable_side_[j] = Side::kInactive;
      ++dropped;
    }
    return dropped;
  }

  int ActiveRows() const {
    int count = 0;
    for (int i = 0; i < m_; ++i)
      if (row_side_[i] == Side::kLower || row_side_[i] == Side::kUpper) ++count;
    return count;
  }
  int ActiveBounds() const {
    int count = 0;
    for (int j = 0; j < n_; ++j)
      if (variable_side_[j] == Side::kLower || variable_side_[j] == Side::kUpper) ++count;
    return count;
  }

  /// x, multipliers, cost and violation into `result` (bound multipliers from the stationarity
  /// of the pinned variables).
  void WriteResult(SolveResult* result) const {
    result->x = x_;
    result->cost = cost_;
    result->max_violation = Violation();
    result->multiplier_source = MultiplierSource::kSolver;
    result->constraint_multipliers = lambda_.head(m_);
    result->quaternion_multipliers = lambda_.tail(nq_);
    result->lower_bound_multipliers.setZero(n_);
    result->upper_bound_multipliers.setZero(n_);
    for (int j = 0; j < n_; ++j) {
      const double s = stationarity_[j];
      switch (variable_side_[j]) {
        case Side::kLower:
          result->lower_bound_multipliers[j] = std::max(0.0, s);
          break;
        case Side::kUpper:
          result->upper_bound_multipliers[j] = std::max(0.0, -s);
          break;
        case Side::kEquality:
          result->lower_bound_multipliers[j] = std::max(0.0, s);
          result->upper_bound_multipliers[j] = std::max(0.0, -s);
          break;
        case Side::kInactive:
          break;
      }
    }
  }

  double cost() const { return cost_; }
  int factorizations() const { return factorizations_; }
  const Eigen::VectorXd& x() const { return x_; }
  const Eigen::VectorXd& lambda() const { return lambda_; }
  /// The worst active residual (rows at their targets, quaternions), from the last evaluation.
  double ActiveResidual() const { return feasibility_.lpNorm<Eigen::Infinity>(); }

 private:
  bool Finite(double bound) const { return std::abs(bound) < options_.infinite_bound; }
  bool Free(int j) const { return variable_side_[j] == Side::kInactive; }
  double RowValue(int i) const { return i < m_ ? g_[i] : quaternion_residuals_[i - m_]; }
  double Target(int i) const {
    if (i >= m_) return 0.0;
    return row_side_[i] == Side::kUpper ? problem_.g_upper()[i] : problem_.g_lower()[i];
  }
  void PinVariable(int j) {
    if (variable_side_[j] == Side::kLower || variable_side_[j] == Side::kEquality)
      x_[j] = problem_.x_lower()[j];
    else if (variable_side_[j] == Side::kUpper)
      x_[j] = problem_.x_upper()[j];
  }

  // The KKT matrix's lower triangle, in the order Factorize writes the values.
  void BuildStructure() {
    auto add = [&](int r, int c) {
      irn_.push_back(std::max(r, c));
      icn_.push_back(std::min(r, c));
    };
    const std::vector<int>&hr = problem_.hessian_rows(), &hc = problem_.hessian_cols();
    for (size_t k = 0; k < hr.size(); ++k) add(hr[k], hc[k]);
    for (int k = 0; k < nq_; ++k)
      for (int i = 0; i < 4; ++i)
        add(quaternions_.jacobian_column(k, i), quaternions_.jacobian_column(k, i));
    for (int j = 0; j < n_; ++j) add(j, j);
    const std::vector<int>&jr = problem_.jacobian_rows(), &jc = problem_.jacobian_cols();
    for (size_t k = 0; k < jr.size(); ++k) add(n_ + jr[k], jc[k]);
    for (int k = 0; k < nq_; ++k)
      for (int i = 0; i < 4; ++i) add(n_ + m_ + k, quaternions_.jacobian_column(k, i));
    for (int i = 0; i < rows_; ++i) add(n_ + i, n_ + i);
    nonzeros_ = static_cast<int>(irn_.size());

    // AMD orders the pattern of A + A^T (a triangle given as columns; diagonal ignored).
    std::vector<int> ap(dim_ + 1, 0), ai(nonzeros_);
    for (int t = 0; t < nonzeros_; ++t) ++ap[icn_[t] + 1];
    for (int j = 0; j < dim_; ++j) ap[j + 1] += ap[j];
    std::vector<int> next(ap.begin(), ap.end() - 1);
    for (int t = 0; t < nonzeros_; ++t) ai[next[icn_[t]]++] = irn_[t];
    std::vector<int> order(dim_);
    const int status = amd_order(dim_, ap.data(), ai.data(), order.data(), nullptr, nullptr);
    ordered_ = status == AMD_OK || status == AMD_OK_BUT_JUMBLED;
    if (!ordered_) return;
    SupernodalLdlSizes sizes;
    ordered_ = AnalyzeSupernodalLdl(dim_, nonzeros_, irn_.data(), icn_.data(), false, order.data(),
                                    &sizes);
    if (!ordered_) return;
    structure_.resize(sizes.ints);
    BuildSupernodalLdl(dim_, nonzeros_, irn_.data(), icn_.data(), false, order.data(), sizes,
                       structure_.data());
    reals_.resize(sizes.reals);
    work_.resize(dim_ + sizes.max_rows);
  }

  Problem& problem_;
  const ActiveSetNewtonOptions& options_;
  UnitQuaternionRows quaternions_;
  int n_, m_, nq_, rows_, dim_;
  Eigen::VectorXd x_, trial_x_, lambda_, trial_lambda_;
  double cost_ = 0.0;
  Eigen::VectorXd gradient_, g_, quaternion_residuals_, jacobian_, quaternion_jacobian_, hessian_;
  Eigen::VectorXd stationarity_, feasibility_;
  // The iteration at which a row (i) or bound (m_ + j) joined the active set (-1: at the start).
  std::vector<int> added_at_;
  int iteration_ = 0;
  std::vector<Side> row_side_, variable_side_;
  std::vector<int> irn_, icn_;
  int nonzeros_ = 0;
  bool ordered_ = false;
  std::vector<int> structure_;
  std::vector<double> reals_, work_;
  Eigen::VectorXd rhs_, residual_, step_;
  int factorizations_ = 0;
  bool at_current_ = false;
  bool last_singular_ = false;
};

std::string Sci(double value) {
  std::ostringstream out;
  out.precision(2);
  out << std::scientific << value;
  return out.str();
}

}  // namespace

ActiveSetNewtonReport ActiveSetNewton(Problem& problem, const WarmStart& start,
                                      const ActiveSetNewtonOptions& options, SolveRun& run,
                                      SolveResult* result) {
  ActiveSetNewtonReport report;
  std::string error;
  if (!options.Validate(&error)) {
    report.reason = error;
    return report;
  }
  NewtonState state(problem, options);
  if (!state.ordered()) {
    report.reason = "the KKT matrix could not be ordered";
    return report;
  }
  state.Start(start);
  // The delta_w ladder for a wrong inertia (IPOPT's first trial is 1e-4). These problems have
  // directions of (nearly) zero curvature on the active rows' null space (docs/solvers.md
  // "Re-solving with Newton's method"): 0, and on some 1e-12 or 1e-10, leave the KKT matrix
  // singular; a rung that was singular once is not tried again. A rung larger than needed
  // costs convergence speed: with 1e-8 where 1e-10 does, HyQ's trot (forces of hundreds of N,
  // whose curvature is small) converged linearly and not within 20 iterations; with 1e-10
  // where 1e-12 does, so did the humanoid run. Ending at 1 instead
  // of 1e4 gave up on Solo 12's trot at +10 % at iteration 2; it converges in 17.
  constexpr double kDeltaW[] = {0.0, 1e-12, 1e-10, 1e-8, 1e-6, 1e-4, 1e-2, 1.0, 1e2, 1e4};
  constexpr int kLadder = 10;
  // At the answer: the inertia of a minimum with at most this delta_w (curvature >= -1e-8 on
  // the active rows' null space).
  constexpr int kFinalLadder = 4;
  // Each iteration starts one rung below the last one's, never on a rung found singular.
  int last_rung = 0, lowest_rung = 0;
  auto factorize = [&](int rung, bool evaluate_hessian) {
    const bool ok = state.Factorize(kDeltaW[rung], evaluate_hessian);
    if (!ok && state.last_singular()) lowest_rung = std::max(lowest_rung, rung + 1);
    return ok;
  };
  constexpr int kHalvings = 5;
  const double add_slack = 1e-3 * options.feasibility_tolerance;
  const double active_target = 1e-2 * options.feasibility_tolerance;

  double norm = 0.0;
  auto stop = [&](const std::string& why) {
    report.reason = why;
    state.EnsureCurrent();
    report.factorizations = state.factorizations();
    state.WriteResult(result);
    result->iterations = report.iterations;
    return report;
  };
  if (!state.EvaluateResidual(&norm)) return stop("the start's KKT residual is not finite");
  // Active-set changes can raise the residual; a run of them that takes it far above the
  // start's (or above 1 from a start that nearly solves the problem: a few rows changing sides
  // raise a residual of 1e-4 a hundredfold) has left the start's neighbourhood.
  const double initial_norm = norm, start_norm = std::max(norm, 1.0);
  constexpr double kDivergence = 100.0;
  for (;;) {
    // Converged for this active set?
    const double dual_scale = state.DualScale();
    const double sign_tolerance = options.optimality_tolerance * dual_scale;
    if (state.Stationarity() <= options.optimality_tolerance * dual_scale &&
        state.ActiveResidual() <= active_target &&
        state.Violation() <= options.feasibility_tolerance) {
      const int dropped = state.DropWrongSigns(sign_tolerance, /*keep_new=*/false);
      if (dropped == 0) {
        int rung = std::min(lowest_rung, kFinalLadder - 1);
        bool minimum = factorize(rung, true);
        while (!minimum && rung + 1 < kFinalLadder) minimum = factorize(++rung, false);
        if (!minimum) {
          return stop(
              "converged to a point where the reduced Hessian is not positive definite "
              "(not a minimum for the active set) after " +
              std::to_string(report.iterations) + " iterations");
        }
        report.converged = true;
        std::ostringstream why;
        why << "converged in " << report.iterations << " iterations (" << state.ActiveRows()
            << " inequality rows and " << state.ActiveBounds() << " bounds active";
        if (report.rows_added > 0) why << ", " << report.rows_added << " added";
        if (report.rows_dropped > 0) why << ", " << report.rows_dropped << " dropped";
        why << ")";
        return stop(why.str());
      }
      report.rows_dropped += dropped;
      if (!state.EvaluateResidual(&norm)) return stop("the KKT residual is not finite");
    }
    if (report.iterations >= options.max_iterations)
      return stop("not converged in " + std::to_string(options.max_iterations) +
                  " iterations (KKT residual " + Sci(norm) + ", stationarity " +
                  Sci(state.Stationarity()) + ", violation " + Sci(state.Violation()) + ")");
    if (run.PastDeadline()) return stop("the deadline passed");
    if (norm > kDivergence * start_norm)
      return stop("diverging: the KKT residual " + Sci(norm) + " at iteration " +
                  std::to_string(report.iterations) + " is more than " +
                  std::to_string(static_cast<int>(kDivergence)) + " times max(1, the start's " +
                  Sci(initial_norm) + ")");
    ++report.iterations;

    // The Newton step, regularised where the inertia is wrong.
    int rung = std::max(lowest_rung, last_rung - 1);
    bool inertia_ok = factorize(rung, true);
    while (!inertia_ok && rung + 1 < kLadder) inertia_ok = factorize(++rung, false);
    if (!inertia_ok)
      return stop("the KKT matrix has the wrong inertia at iteration " +
                  std::to_string(report.iterations) + " even with delta_w " +
                  Sci(kDeltaW[kLadder - 1]));
    last_rung = rung;
    state.SolveStep();

    // Halve the step until the KKT residual's norm decreases.
    double trial_norm = 0.0, alpha = 1.0;
    bool accepted = false;
    for (int h = 0; h <= kHalvings && !accepted; ++h, alpha *= 0.5) {
      state.MakeTrial(alpha);
      accepted = state.EvaluateTrial(&trial_norm) && trial_norm <= (1.0 - 1e-4 * alpha) * norm;
    }
    if (!accepted)
      return stop("the KKT residual did not decrease along the Newton step at iteration " +
                  std::to_string(report.iterations) + " (|F| " + Sci(norm) + ")");
    state.AcceptTrial();
    norm = trial_norm;
    const int added = state.ActivateViolated(add_slack);
    // The active set follows every iterate (a primal-dual active-set method): rows and bounds
    // whose multipliers have the wrong sign leave it now, not only at convergence, except those
    // that joined at this iterate. Waiting for convergence first took 11-17 iterations where
    // this takes 6-7 (docs/solvers.md).
    const int dropped = state.DropWrongSigns(options.optimality_tolerance * state.DualScale(),
                                             /*keep_new=*/true);
    report.rows_dropped += dropped;
    if (added > 0 || dropped > 0) {
      report.rows_added += added;
      if (!state.EvaluateResidual(&norm)) return stop("the KKT residual is not finite");
    }
    IterationInfo info;
    info.iteration = report.iterations;
    info.cost = state.cost();
    info.max_violation = state.Violation();
    if (!run.OnIteration(info)) return stop(run.StopMessage());
  }
}

}  // namespace wbp
