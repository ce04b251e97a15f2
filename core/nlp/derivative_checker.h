#pragma once
/// @file
/// Checks analytic first and second derivatives of a Problem (or of one ConstraintBlock or
/// CostTerm) against central finite differences. Ordinary variables are perturbed by +-h;
/// unit quaternions are perturbed on the manifold, q(theta) = q * exp(theta e_k / 2) for each
/// local axis k, and compared against J_raw * dq/dtheta = J_raw * (q * (0, e_k) / 2).
/// Failing entries are reported by name (constraint row name, variable name).

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "core/nlp/constraint_block.h"
#include "core/nlp/problem.h"
#include "core/nlp/variable_block.h"

namespace wbp {

/// Options of the derivative check. An entry passes when
/// |analytic - numeric| <= absolute_tolerance + relative_tolerance * max(|analytic|, |numeric|).
struct DerivativeCheckOptions {
  /// Central-difference step (x units; radians for quaternion directions).
  double step = 1e-6;
  double absolute_tolerance = 1e-6;
  double relative_tolerance = 1e-6;
  /// Check the Hessian of the Lagrangian sigma f + lambda' g for the terms that provide one
  /// (multipliers of rows without a Hessian are set to 0, and sigma to 0 unless every cost
  /// provides one).
  bool check_hessian = true;
  /// Cost weight and multipliers of the Lagrangian; NaN / empty: random (seeded) values,
  /// sigma in [0.5, 1.5], lambda_i in [-1, 1].
  double sigma = std::numeric_limits<double>::quiet_NaN();
  Eigen::VectorXd lambda;
  unsigned random_seed = 12345;
  /// How many of the worst entries the result keeps.
  int max_reported = 10;

  /// Fills `error` and returns false if an option is out of range.
  bool Validate(std::string* error) const;
};

/// One compared derivative entry.
struct DerivativeEntry {
  enum class Kind {
    kJacobian,
    kMissingJacobianStructure,
    kGradient,
    kHessian,
    kMissingHessianStructure,
    kNotFinite
  };
  Kind kind = Kind::kJacobian;
  std::string row;     ///< Constraint row name, "cost", or variable name (Hessian rows).
  std::string column;  ///< Variable name, or "quaternion q[0] rot_x" for a quaternion tangent.
  double analytic = 0.0;
  double numeric = 0.0;
  double absolute_error = 0.0;
  double relative_error = 0.0;  ///< absolute_error / max(|analytic|, |numeric|) (0 if both 0).
  /// absolute_error / (absolute_tolerance + relative_tolerance * scale): > 1 fails.
  double normalized_error = 0.0;
};
/// "jacobian", "missing jacobian structure", "gradient", ...
const char* ToString(DerivativeEntry::Kind kind);

/// Outcome of a derivative check.
struct DerivativeCheckResult {
  bool passed = true;
  int num_checked = 0;  ///< Entries compared (declared entries and structure probes).
  int num_failed = 0;
  double worst_absolute_error = 0.0;
  double worst_relative_error = 0.0;
  bool hessian_checked = false;
  /// The worst entries (failing ones first), by decreasing normalized error.
  std::vector<DerivativeEntry> worst;
  /// Notes such as "Hessian not checked: constraint 'x' provides none".
  std::vector<std::string> notes;

  /// A human-readable report: verdict, worst errors and the worst entries by name.
  std::string Report() const;
};

/// Checks every declared Jacobian entry, probes for non-zero derivatives outside the declared
/// structure, checks the cost gradient and (if options.check_hessian) the Lagrangian Hessian of
/// the terms that provide one, at x. Finalizes the problem if needed.
/// @pre unit quaternions in x have unit norm.
/// @throws std::invalid_argument for invalid options or a wrongly sized x or lambda.
DerivativeCheckResult CheckProblemDerivatives(Problem& problem,
                                              const Eigen::Ref<const Eigen::VectorXd>& x,
                                              const DerivativeCheckOptions& options = {});

/// A shared computation for a single-term check, bound to the blocks at `positions` of
/// `blocks_at_point`.
struct SharedForCheck {
  std::shared_ptr<SharedComputation> computation;
  std::vector<int> positions;
};

/// Checks one constraint block bound to `blocks_at_point` (their `initial` is the point;
/// their `unit_quaternions` are perturbed on the manifold; names must be distinct) and to the
/// shared computations it reads (`shared`, one per declared shared input, in order).
DerivativeCheckResult CheckConstraintDerivatives(const ConstraintBlock& constraint,
                                                 const std::vector<VariableBlock>& blocks_at_point,
                                                 const std::vector<SharedForCheck>& shared,
                                                 const DerivativeCheckOptions& options = {});
/// The same for a constraint that reads no shared computation.
DerivativeCheckResult CheckConstraintDerivatives(const ConstraintBlock& constraint,
                                                 const std::vector<VariableBlock>& blocks_at_point,
                                                 const DerivativeCheckOptions& options = {});

/// Checks one cost term bound to `blocks_at_point`, as CheckConstraintDerivatives.
DerivativeCheckResult CheckCostDerivatives(const CostTerm& cost,
                                           const std::vector<VariableBlock>& blocks_at_point,
                                           const std::vector<SharedForCheck>& shared,
                                           const DerivativeCheckOptions& options = {});
DerivativeCheckResult CheckCostDerivatives(const CostTerm& cost,
                                           const std::vector<VariableBlock>& blocks_at_point,
                                           const DerivativeCheckOptions& options = {});

}  // namespace wbp
