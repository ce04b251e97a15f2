#include "messaging/plan_publisher.h"

#include <lcm/lcm-cpp.hpp>
#include <stdexcept>

#include "messaging/plan_messages.h"

namespace wbp {

PlanPublisher::PlanPublisher(const std::string& url, const std::string& channel)
    : owned_(std::make_unique<lcm::LCM>(url)), bus_(owned_.get()), channel_(channel) {
  if (!bus_->good()) {
    throw std::runtime_error("cannot open the LCM bus '" + (url.empty() ? "default" : url) +
                             "' (docs/lcm.md: multicast route)");
  }
}

PlanPublisher::PlanPublisher(lcm::LCM& bus, const std::string& channel)
    : bus_(&bus), channel_(channel) {}

PlanPublisher::~PlanPublisher() = default;

PlanCheckReport PlanPublisher::Publish(const Plan& plan, const Model& model) {
  PlanCheckOptions options;
  options.tolerance = plan.tolerances.feasibility;
  const PlanCheckReport check = CheckPlan(plan, model, options);
  const bool solved = plan.solver.solved && check.ok();
  const lcmt_wbp_plan message = PlanToMessage(
      plan, model, &check, solved,
      solved ? "" : (check.ok() ? "the solver did not converge" : "check failed"), true);
  if (bus_->publish(channel_, &message) != 0) {
    throw std::runtime_error("publishing the plan on " + channel_ + " failed");
  }
  return check;
}

}  // namespace wbp
