#include "solvers/multipliers.h"

#include <Eigen/QR>
#include <cmath>
#include <exception>
#include <vector>

#include "solvers/unit_quaternion_rows.h"

namespace wbp {
namespace {

/// A bound is finite if it is a number below the backends' "infinite" threshold.
bool IsFiniteBound(double bound) { return std::isfinite(bound) && std::abs(bound) < 1e19; }

/// One active row of the least-squares estimate: what it is, and the sign its multiplier must
/// have (+1: >= 0, -1: <= 0, 0: free).
struct ActiveRow {
  enum Kind { kConstraint, kLowerBound, kUpperBound, kQuaternion } kind;
  int index = 0;
  int sign = 0;
};

}  // namespace

Eigen::VectorXd LagrangianGradient(Problem& problem, const Eigen::Ref<const Eigen::VectorXd>& x,
                                   const Eigen::VectorXd& lambda, const Eigen::VectorXd& z_lower,
                                   const Eigen::VectorXd& z_upper, const Eigen::VectorXd& mu) {
  const int n = problem.num_variables();
  Eigen::VectorXd gradient(n);
  problem.EvaluateCost(x, &gradient);
  if (lambda.size() > 0) {
    Eigen::VectorXd values(static_cast<Eigen::Index>(problem.jacobian_rows().size()));
    problem.EvaluateJacobian(x, values);
    for (Eigen::Index k = 0; k < values.size(); ++k)
      gradient[problem.jacobian_cols()[k]] += values[k] * lambda[problem.jacobian_rows()[k]];
  }
  if (z_lower.size() > 0) gradient -= z_lower;
  if (z_upper.size() > 0) gradient += z_upper;
  if (mu.size() > 0) UnitQuaternionRows(problem).AddTransposedJacobianTimes(x, mu, gradient);
  return gradient;
}

Eigen::VectorXd LagrangianGradient(Problem& problem, const SolveResult& result) {
  return LagrangianGradient(problem, result.x, result.constraint_multipliers,
                            result.lower_bound_multipliers, result.upper_bound_multipliers,
                            result.quaternion_multipliers);
}

bool EstimateLeastSquaresMultipliers(Problem& problem, double active_tolerance,
                                     SolveResult* result) {
  const Eigen::VectorXd& x = result->x;
  const int n = problem.num_variables(), m = problem.num_constraints();
  if (x.size() != n || !x.allFinite()) return false;
  const UnitQuaternionRows quaternions(problem);
  Eigen::VectorXd gradient(n), g(m);
  Eigen::VectorXd jacobian(static_cast<Eigen::Index>(problem.jacobian_rows().size()));
  try {
    problem.EvaluateCost(x, &gradient);
    problem.EvaluateConstraints(x, g);
    problem.EvaluateJacobian(x, jacobian);
  } catch (const std::exception&) {
    return false;
  }
  if (!gradient.allFinite() || !g.allFinite() || !jacobian.allFinite()) return false;

  // Dense J (m x n) and the active rows.
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(m, n);
  for (Eigen::Index k = 0; k < jacobian.size(); ++k)
    J(problem.jacobian_rows()[k], problem.jacobian_cols()[k]) += jacobian[k];
  std::vector<ActiveRow> rows;
  for (int r = 0; r < m; ++r) {
    const double lower = problem.g_lower()[r], upper = problem.g_upper()[r];
    if (lower == upper) {
      rows.push_back({ActiveRow::kConstraint, r, 0});
      continue;
    }
    if (IsFiniteBound(upper) && g[r] >= upper - active_tolerance)
      rows.push_back({ActiveRow::kConstraint, r, +1});
    else if (IsFiniteBound(lower) && g[r] <= lower + active_tolerance)
      rows.push_back({ActiveRow::kConstraint, r, -1});
  }
  for (int i = 0; i < n; ++i) {
    const double lower = problem.x_lower()[i], upper = problem.x_upper()[i];
    if (IsFiniteBound(lower) && x[i] <= lower + active_tolerance)
      rows.push_back({ActiveRow::kLowerBound, i, +1});
    if (IsFiniteBound(upper) && x[i] >= upper - active_tolerance && lower != upper)
      rows.push_back({ActiveRow::kUpperBound, i, +1});
  }
  for (int k = 0; k < quaternions.num_rows(); ++k) rows.push_back({ActiveRow::kQuaternion, k, 0});

  // min |gradient + A y|, A's columns the active rows' gradients (z_L enters with -e_i).
  Eigen::VectorXd y;
  for (size_t pass = 0; pass <= rows.size(); ++pass) {
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, static_cast<Eigen::Index>(rows.size()));
    for (size_t c = 0; c < rows.size(); ++c) {
      const ActiveRow& row = rows[c];
      switch (row.kind) {
        case ActiveRow::kConstraint:
          A.col(c) = J.row(row.index).transpose();
          break;
        case ActiveRow::kLowerBound:
          A(row.index, c) = -1.0;
          break;
        case ActiveRow::kUpperBound:
          A(row.index, c) = 1.0;
          break;
        case ActiveRow::kQuaternion:
          A.col(c).segment<4>(quaternions.offsets()[row.index]) =
              2.0 * x.segment<4>(quaternions.offsets()[row.index]);
          break;
      }
    }
    y = rows.empty() ? Eigen::VectorXd()
                     : Eigen::VectorXd(A.completeOrthogonalDecomposition().solve(-gradient));
    // The row whose multiplier has the most wrong sign does not hold the point: drop it.
    int worst = -1;
    double worst_value = 0.0;
    for (size_t c = 0; c < rows.size(); ++c) {
      const double wrong = -rows[c].sign * y[c];
      if (rows[c].sign != 0 && wrong > worst_value) {
        worst_value = wrong;
        worst = static_cast<int>(c);
      }
    }
    if (worst < 0) break;
    rows.erase(rows.begin() + worst);
  }

  result->constraint_multipliers = Eigen::VectorXd::Zero(m);
  result->lower_bound_multipliers = Eigen::VectorXd::Zero(n);
  result->upper_bound_multipliers = Eigen::VectorXd::Zero(n);
  result->quaternion_multipliers = Eigen::VectorXd::Zero(quaternions.num_rows());
  for (size_t c = 0; c < rows.size(); ++c) {
    const ActiveRow& row = rows[c];
    switch (row.kind) {
      case ActiveRow::kConstraint:
        result->constraint_multipliers[row.index] = y[c];
        break;
      case ActiveRow::kLowerBound:
        result->lower_bound_multipliers[row.index] = y[c];
        break;
      case ActiveRow::kUpperBound:
        result->upper_bound_multipliers[row.index] = y[c];
        break;
      case ActiveRow::kQuaternion:
        result->quaternion_multipliers[row.index] = y[c];
        break;
    }
  }
  result->multiplier_source = MultiplierSource::kLeastSquares;
  return true;
}

}  // namespace wbp
