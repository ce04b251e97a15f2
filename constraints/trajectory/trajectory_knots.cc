#include "constraints/trajectory/trajectory_knots.h"

#include <set>
#include <stdexcept>

namespace wbp {

namespace trajectory_roles {
std::string ContactPoints(const std::string& contact) { return "contact/" + contact + "/points"; }
std::string ContactForce(const std::string& contact) { return "contact/" + contact + "/force"; }
std::string ContactTorque(const std::string& contact) { return "contact/" + contact + "/torque"; }
}  // namespace trajectory_roles

namespace {

BlockId AddZeroBlock(Problem& problem, Knot& knot, const std::string& role, int size) {
  const BlockId id =
      problem.AddVariableBlock(VariableBlock::Free(role + "@" + std::to_string(knot.index), size));
  knot.blocks[role] = id;
  return id;
}

void CheckLayout(const Model& model, const TrajectoryLayout& layout) {
  const int n = layout.num_knots();
  if (n < 2) {
    throw std::invalid_argument("trajectory layout: needs at least 2 knots, got " +
                                std::to_string(n));
  }
  for (int k = 1; k < n; ++k) {
    if (!(layout.times[k] > layout.times[k - 1])) {
      throw std::invalid_argument("trajectory layout: knot times must increase, but t[" +
                                  std::to_string(k) + "] = " + std::to_string(layout.times[k]) +
                                  " <= t[" + std::to_string(k - 1) + "]");
    }
  }
  if (!model.floating_base) {
    throw std::invalid_argument(
        "trajectory layout: the model's root must be a floating base (centroidal dynamics "
        "needs the base's 6 degrees of freedom)");
  }
  std::set<std::string> names;
  for (const TrajectoryContactLayout& contact : layout.contacts) {
    if (contact.name.empty() || contact.name.find('/') != std::string::npos ||
        contact.name.find('@') != std::string::npos) {
      throw std::invalid_argument("trajectory layout: contact name '" + contact.name +
                                  "' must be non-empty without '/' or '@'");
    }
    if (!names.insert(contact.name).second) {
      throw std::invalid_argument("trajectory layout: contact '" + contact.name +
                                  "' is listed twice");
    }
    if (contact.num_points < 1) {
      throw std::invalid_argument("trajectory layout: contact '" + contact.name +
                                  "' needs at least one point");
    }
    if (static_cast<int>(contact.has_force.size()) != n) {
      throw std::invalid_argument("trajectory layout: contact '" + contact.name + "' has " +
                                  std::to_string(contact.has_force.size()) + " force flags for " +
                                  std::to_string(n) + " knots");
    }
  }
}

}  // namespace

TrajectoryBlocks AddTrajectoryBlocks(Problem& problem, std::shared_ptr<const Model> model,
                                     const TrajectoryLayout& layout) {
  if (!model) throw std::invalid_argument("trajectory layout: null model");
  CheckLayout(*model, layout);
  namespace roles = trajectory_roles;
  TrajectoryBlocks out;
  const Eigen::VectorXd q_neutral = model->NeutralConfiguration();
  for (int k = 0; k < layout.num_knots(); ++k) {
    Knot knot;
    knot.index = k;
    knot.time = layout.times[k];
    VariableBlock q = VariableBlock::Free("q@" + std::to_string(k), model->nq, q_neutral);
    q.unit_quaternions = {3};  // base_qw..base_qz (docs/model.md)
    const BlockId q_id = problem.AddVariableBlock(std::move(q));
    knot.blocks[roles::kQ] = q_id;
    auto kinematics = std::make_shared<PostureKinematics>(model);
    out.posture_kinematics.push_back(problem.AddSharedComputation(kinematics, {q_id}));
    out.kinematics.push_back(std::move(kinematics));
    AddZeroBlock(problem, knot, roles::kV, model->nv);
    if (k >= 1) {
      const BlockId h = AddZeroBlock(problem, knot, roles::kH, 1);
      problem.SetInitialValues(h,
                               Eigen::VectorXd::Constant(1, layout.times[k] - layout.times[k - 1]));
    }
    AddZeroBlock(problem, knot, roles::kCom, 3);
    AddZeroBlock(problem, knot, roles::kComVelocity, 3);
    AddZeroBlock(problem, knot, roles::kComAcceleration, 3);
    AddZeroBlock(problem, knot, roles::kAngularMomentum, 3);
    AddZeroBlock(problem, knot, roles::kAngularMomentumRate, 3);
    for (const TrajectoryContactLayout& contact : layout.contacts) {
      AddZeroBlock(problem, knot, roles::ContactPoints(contact.name), 3 * contact.num_points);
      if (contact.has_force[k]) {
        AddZeroBlock(problem, knot, roles::ContactForce(contact.name), 3);
        if (contact.has_torque) AddZeroBlock(problem, knot, roles::ContactTorque(contact.name), 3);
      }
    }
    out.knots.all_times.push_back(knot.time);
    out.knots.knots.push_back(std::move(knot));
  }
  return out;
}

std::vector<std::string> ContactNamesAt(const Knot& knot) {
  std::vector<std::string> names;
  const std::string prefix = "contact/";
  const std::string suffix = "/points";
  for (const auto& [role, id] : knot.blocks) {
    if (role.size() > prefix.size() + suffix.size() &&
        role.compare(0, prefix.size(), prefix) == 0 &&
        role.compare(role.size() - suffix.size(), suffix.size(), suffix) == 0) {
      names.push_back(role.substr(prefix.size(), role.size() - prefix.size() - suffix.size()));
    }
  }
  return names;  // std::map iterates in sorted order
}

}  // namespace wbp
