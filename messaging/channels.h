#pragma once
/// @file
/// The LCM channel names of `wbp serve` and its clients (docs/lcm.md): a prefix (default
/// "WBP_") followed by REQUEST, CANCEL (in), PROGRESS, RESULT, STATUS (out) and PLAN (plans
/// for viewers and controllers).

#include <string>

namespace wbp {

/// The channel prefix of the defaults (WBP_REQUEST, ...).
inline constexpr const char* kDefaultChannelPrefix = "WBP_";

/// The channels of one planner server.
struct PlannerChannels {
  std::string request;   ///< lcmt_wbp_plan_request, client -> server
  std::string cancel;    ///< lcmt_wbp_cancel, client -> server
  std::string progress;  ///< lcmt_wbp_progress, server -> clients
  std::string result;    ///< lcmt_wbp_result, server -> clients (one per request)
  std::string status;    ///< lcmt_wbp_server_status, server heartbeat
  std::string plan;      ///< lcmt_wbp_plan: solved plans, `wbp publish`, PlanPublisher

  /// The channels named `prefix` + REQUEST, CANCEL, PROGRESS, RESULT, STATUS, PLAN.
  static PlannerChannels WithPrefix(const std::string& prefix = kDefaultChannelPrefix) {
    return {prefix + "REQUEST", prefix + "CANCEL", prefix + "PROGRESS",
            prefix + "RESULT",  prefix + "STATUS", prefix + "PLAN"};
  }
};

}  // namespace wbp
