#pragma once
/// @file
/// Conversions between wbp's results and the LCM types of lcmtypes/ (docs/lcm.md): a Plan
/// with its independent check as lcmt_wbp_plan, the IK postures of a spec as lcmt_wbp_posture.
/// All quantities keep their units and frames (world frame W, SI units).

#include <cstdint>
#include <string>
#include <vector>

#include "core/model/model.h"
#include "planning/ik_sequence.h"
#include "planning/ik_spec.h"
#include "planning/plan.h"
#include "planning/plan_check.h"
#include "wbp/lcmt_wbp_plan.hpp"
#include "wbp/lcmt_wbp_posture.hpp"
#include "wbp/lcmt_wbp_residual.hpp"

namespace wbp {

/// Microseconds since the epoch (the utime of every message).
std::int64_t NowMicroseconds();

/// The names of the model's joints that have a coordinate, in body order.
std::vector<std::string> JointNames(const Model& model);

/// The categories of an independent plan check, one residual each.
std::vector<lcmt_wbp_residual> ResidualsOf(const PlanCheckReport& check);

/// `plan` as a message: names, per knot state and contacts (linear momentum m r' with the
/// model's mass), `check` (if given) as residuals, and the plan file's JSON text if
/// `include_json`. `solved` and `message` as given.
/// @throws std::runtime_error if the plan does not serialize (PlanToJson).
lcmt_wbp_plan PlanToMessage(const Plan& plan, const Model& model, const PlanCheckReport* check,
                            bool solved, const std::string& message, bool include_json);

/// The postures of an IK solve as a message: one sample per solution, the independent check of
/// each (worst violation, and per constraint for the last one), and the posture file
/// `wbp ik -o` writes (state JSON, or {times, states} for a sequence).
lcmt_wbp_posture PostureToMessage(const IkSpec& spec, const std::vector<IkSolution>& solutions,
                                  bool solved, const std::string& message);

/// The posture file text of `wbp ik -o` for these solutions.
std::string PostureFileText(const IkSpec& spec, const std::vector<IkSolution>& solutions);

}  // namespace wbp
