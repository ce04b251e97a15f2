#include "constraints/joint_bounds_constraint.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "constraints/factory_support.h"
#include "constraints/spec_reader.h"

namespace wbp {
namespace {

std::vector<int> JointDependencies(const std::shared_ptr<const Model>& model_ptr,
                                   const std::string& owner, const std::vector<int>& bodies) {
  const Model& model = PostureConstraint::ModelOf(model_ptr, owner);
  std::vector<int> deps;
  for (int b : bodies) {
    if (b < 0 || b >= model.num_bodies() || !JointBoundsConstraint::IsOneDof(model.bodies[b])) {
      throw std::invalid_argument(owner + ": body " + std::to_string(b) +
                                  " has no revolute or prismatic joint");
    }
    deps.push_back(model.bodies[b].idx_v);
  }
  std::sort(deps.begin(), deps.end());
  return deps;
}

}  // namespace

bool JointBoundsConstraint::IsOneDof(const Body& body) {
  return (body.joint_type == JointType::kRevolute || body.joint_type == JointType::kPrismatic) &&
         !body.is_mimic();  // a mimic joint has no coordinate of its own
}

JointBoundsConstraint::JointBoundsConstraint(std::string name,
                                             std::shared_ptr<const Model> model_ptr,
                                             std::vector<int> joint_bodies,
                                             const Eigen::VectorXd& lower,
                                             const Eigen::VectorXd& upper)
    : PostureConstraint(name, model_ptr, static_cast<int>(joint_bodies.size()),
                        JointDependencies(model_ptr, name, joint_bodies)) {
  if (joint_bodies.empty()) throw std::invalid_argument(this->name() + ": no joints");
  std::vector<std::string> names;
  for (int b : joint_bodies) {
    const Body& body = model().bodies[b];
    idx_q_.push_back(body.idx_q);
    idx_v_.push_back(body.idx_v);
    names.push_back(this->name() + "." + body.joint_name);
  }
  SetRowBounds(lower, upper);
  SetRowNames(std::move(names));
}

std::shared_ptr<JointBoundsConstraint> JointBoundsConstraint::UrdfLimits(
    std::string name, std::shared_ptr<const Model> model_ptr) {
  const Model& model = ModelOf(model_ptr, name);
  std::vector<int> bodies;
  std::vector<double> lower, upper;
  for (int b = 0; b < model.num_bodies(); ++b) {
    const Body& body = model.bodies[b];
    if (!JointBoundsConstraint::IsOneDof(body)) continue;
    if (!std::isfinite(body.limits.lower) && !std::isfinite(body.limits.upper)) continue;
    bodies.push_back(b);
    lower.push_back(body.limits.lower);
    upper.push_back(body.limits.upper);
  }
  if (bodies.empty()) return nullptr;
  return std::make_shared<JointBoundsConstraint>(
      std::move(name), std::move(model_ptr), std::move(bodies),
      Eigen::Map<const Eigen::VectorXd>(lower.data(), static_cast<int>(lower.size())),
      Eigen::Map<const Eigen::VectorXd>(upper.data(), static_cast<int>(upper.size())));
}

void JointBoundsConstraint::EvaluateTangent(const PostureKinematics& kinematics,
                                            Eigen::Ref<Eigen::VectorXd> g,
                                            Eigen::MatrixXd* J_tangent) const {
  const Eigen::VectorXd& q = kinematics.q();
  for (size_t i = 0; i < idx_q_.size(); ++i) {
    g[i] = q[idx_q_[i]];
    if (J_tangent) (*J_tangent)(i, idx_v_[i]) = 1.0;
  }
}

ConstraintType JointLimitsConstraintType() {
  ConstraintType type;
  type.name = "joint_limits";
  type.summary = "every joint within its URDF limits";
  type.example_yaml = "type: joint_limits\n";
  type.factory = [](const YAML::Node& node, const SpecContext& context, const KnotSet& knots,
                    Problem& problem) {
    SpecReader reader(node, context);
    reader.CheckNoUnknownFields();
    AddForEachPosture(reader.entry_name(), knots, problem, [&](const std::string& name) {
      return JointBoundsConstraint::UrdfLimits(name, context.model);
    });
  };
  return type;
}

}  // namespace wbp
