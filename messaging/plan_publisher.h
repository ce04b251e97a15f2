#pragma once
/// @file
/// Publishing plans on LCM from C++ (for programs embedding wbp): a plan and its model become
/// an lcmt_wbp_plan on the plan channel (default WBP_PLAN), as `wbp publish` does.

#include <memory>
#include <string>

#include "core/model/model.h"
#include "planning/plan.h"
#include "planning/plan_check.h"

namespace lcm {
class LCM;
}  // namespace lcm

namespace wbp {

/// Publishes plans on one LCM channel. Not thread-safe (one publisher per thread).
class PlanPublisher {
 public:
  /// Opens the LCM bus at `url` ("" = LCM's default: $LCM_DEFAULT_URL or
  /// udpm://239.255.76.67:7667). @throws std::runtime_error if the bus cannot be opened (e.g.
  /// "LCM requires a valid multicast route"; see docs/lcm.md).
  explicit PlanPublisher(const std::string& url = "", const std::string& channel = "WBP_PLAN");
  /// Publishes on a bus owned by the caller (which must outlive this publisher).
  PlanPublisher(lcm::LCM& bus, const std::string& channel);
  ~PlanPublisher();
  PlanPublisher(const PlanPublisher&) = delete;
  PlanPublisher& operator=(const PlanPublisher&) = delete;

  /// Publishes `plan` (made for `model`) with its independent check (CheckPlan at the plan's
  /// tolerance; `solved` is plan.solver.solved and the check's verdict) and the plan file
  /// JSON. Returns the check. @throws std::runtime_error if publishing fails or the plan
  /// does not fit the model.
  PlanCheckReport Publish(const Plan& plan, const Model& model);

  const std::string& channel() const { return channel_; }

 private:
  std::unique_ptr<lcm::LCM> owned_;
  lcm::LCM* bus_ = nullptr;
  std::string channel_;
};

}  // namespace wbp
