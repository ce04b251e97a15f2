#pragma once
/// @file
/// The independent plan checker: recomputes every residual of the formulation
/// (docs/trajectory.md) from a plan and the model alone, with the kinematics functions of
/// core/kinematics directly and none of the constraint classes of constraints/. Each category
/// reports its worst value in physical units with the knot and contact where it occurs; the
/// verdict divides force-like values (N, N m, momenta) by the weight m |g| and compares with
/// the tolerance (docs/trajectory.md, "Row scaling").

#include <string>
#include <vector>

#include "core/model/model.h"
#include "planning/plan.h"

namespace wbp {

/// Options of CheckPlan.
struct PlanCheckOptions {
  double tolerance = 1e-6;  ///< in each category's scaled unit; > 0
};

/// The worst residual of one category over all knots and contacts.
struct ResidualCategory {
  std::string name;         ///< e.g. "newton", "friction_cone"
  std::string description;  ///< one line: which rows
  std::string unit;         ///< physical unit of `worst`, e.g. "N"
  double scale = 1.0;       ///< verdict uses worst / scale (1, or the weight m |g| in N)
  std::string scaled_unit;  ///< unit of worst / scale, e.g. "-" or "m"
  int rows = 0;             ///< residuals evaluated (0: not applicable to this plan)
  int violated = 0;         ///< residuals above the tolerance (scaled)
  double worst = 0.0;       ///< largest residual, physical unit (>= 0)
  int knot = -1;            ///< where (-1: no rows)
  std::string contact;      ///< contact name, "" if the row has none
  std::string detail;       ///< e.g. the coordinate name of an integration row
  double scaled() const { return worst / scale; }
};

/// The result of CheckPlan.
struct PlanCheckReport {
  double tolerance = 1e-6;
  double weight = 0.0;  ///< m |g| (N)
  std::vector<ResidualCategory> categories;
  /// Per knot, the largest residual of any category at that knot, in scaled units (the value
  /// compared with the tolerance). The duration row counts at the last knot.
  std::vector<double> knot_worst;
  /// What this checker does not verify for this plan (one line each).
  std::vector<std::string> not_checked;
  /// The category with the largest scaled value (nullptr if there are none).
  const ResidualCategory* worst() const;
  /// The category of this name. @throws std::out_of_range if unknown.
  const ResidualCategory& at(const std::string& name) const;
  /// True if every category is within the tolerance (scaled).
  bool ok() const;
};

/// Checks every residual of `plan` on `model` (loaded for the plan; floating base).
/// @throws std::runtime_error if the plan does not fit the model (coordinate names, contact
/// frames, options out of range), naming the field.
PlanCheckReport CheckPlan(const Plan& plan, const Model& model,
                          const PlanCheckOptions& options = {});

}  // namespace wbp
