#pragma once
/// @file
/// CSV export of a plan for plotting: one file per quantity, one row per knot, the time t (s)
/// first, a header row naming the columns (docs/plan_format.md, "CSV export").

#include <string>
#include <vector>

#include "planning/plan.h"

namespace wbp {

/// Writes into folder `directory` (created if missing): q.csv (t, q by q_names), v.csv (t, v by
/// v_names), time.csv (t, h), com.csv (t, r, r', r''), momentum.csv (t, L, L') and one
/// contact_<name>.csv per contact (t, active, F, tau, each point's x y z). Numbers with 17
/// significant digits. Returns the paths written.
/// @throws std::runtime_error naming the file that cannot be written.
std::vector<std::string> ExportPlanCsv(const Plan& plan, const std::string& directory);

}  // namespace wbp
