#include "planning/plan_playback.h"

#include <algorithm>
#include <stdexcept>

#include "core/kinematics/configuration.h"

namespace wbp {

void InterpolateConfiguration(const Model& model, const Plan& plan, double t,
                              Eigen::Ref<Eigen::VectorXd> q_out) {
  if (plan.knots.empty()) throw std::invalid_argument("InterpolateConfiguration: empty plan");
  if (q_out.size() != model.nq) {
    throw std::invalid_argument("InterpolateConfiguration: q_out has size " +
                                std::to_string(q_out.size()) +
                                ", expected nq = " + std::to_string(model.nq));
  }
  if (t <= plan.knots.front().t) {
    q_out = plan.knots.front().q;
    return;
  }
  if (t >= plan.knots.back().t) {
    q_out = plan.knots.back().q;
    return;
  }
  // First knot k with t[k] >= t; then t lies in (t[k-1], t[k]].
  const auto it = std::lower_bound(plan.knots.begin(), plan.knots.end(), t,
                                   [](const PlanKnot& knot, double time) { return knot.t < time; });
  const PlanKnot& knot = *it;
  const PlanKnot& prev = *(it - 1);
  Integrate(model, prev.q, knot.v, t - prev.t, q_out);
}

}  // namespace wbp
