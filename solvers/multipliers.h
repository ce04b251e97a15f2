#pragma once
/// @file
/// The KKT stationarity of a problem at a point, in SolveResult's sign convention (see
/// solvers/solver.h), and least-squares multipliers estimated from it for the backends that
/// expose none (NLopt SLSQP).

#include <Eigen/Core>

#include "core/nlp/problem.h"
#include "solvers/solver.h"

namespace wbp {

/// grad f(x) + J(x)' lambda + sum_q 2 mu_q q - z_lower + z_upper, size num_variables: the
/// gradient of the Lagrangian with respect to x. An empty multiplier vector counts as zero.
/// Allocates (for tests and after a solve, not for inner loops). @pre problem is finalized;
/// non-empty vectors have their documented sizes. @throws what the problem's evaluation throws.
Eigen::VectorXd LagrangianGradient(Problem& problem, const Eigen::Ref<const Eigen::VectorXd>& x,
                                   const Eigen::VectorXd& lambda, const Eigen::VectorXd& z_lower,
                                   const Eigen::VectorXd& z_upper, const Eigen::VectorXd& mu);
/// LagrangianGradient with the multipliers of `result`, at result.x.
Eigen::VectorXd LagrangianGradient(Problem& problem, const SolveResult& result);

/// Estimates the multipliers at result->x by least squares on the stationarity: with the
/// rows active at x (equalities; inequalities and variable bounds within `active_tolerance`
/// of a finite bound; every |q|^2 = 1 row), minimises |grad f + A' y| over their
/// multipliers y, dropping a row whose multiplier comes out with the wrong sign (a bound that
/// does not hold the point) and solving again. Writes the four multiplier vectors of
/// *result (zero on inactive rows) and sets multiplier_source = kLeastSquares. Dense
/// (n x active rows, complete orthogonal decomposition): meant for the dense SLSQP backend's
/// problem sizes. Returns false (multipliers left empty) if an evaluation throws or is not
/// finite.
bool EstimateLeastSquaresMultipliers(Problem& problem, double active_tolerance,
                                     SolveResult* result);

}  // namespace wbp
