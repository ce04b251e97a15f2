#include "constraints/posture_bounds_type.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "constraints/factory_support.h"
#include "constraints/joint_bounds_constraint.h"
#include "constraints/spec_reader.h"

namespace wbp {

ConstraintType PostureBoundsConstraintType() {
  ConstraintType type;
  type.name = "posture";
  type.summary = "per-joint position bounds, intersected with the URDF limits";
  type.example_yaml = R"(type: posture
name: knees_bent
joints_deg:
  l_leg_kny: [20, 90]
  r_leg_kny: [20, null]
joints:
  back_bky: [-0.1, 0.1]
)";
  type.factory = [](const YAML::Node& node, const SpecContext& context, const KnotSet& knots,
                    Problem& problem) {
    SpecReader reader(node, context);
    const Model& model = reader.model();
    // body index -> [lower, upper], in SI.
    std::map<int, std::pair<double, double>> bounds;
    for (const char* key : {"joints", "joints_deg"}) {
      const bool degrees = std::string(key) == "joints_deg";
      const YAML::Node map = reader.Get(key);
      if (!map.IsDefined() || map.IsNull()) continue;
      if (!map.IsMap()) {
        throw reader.Error(map, key, "expected a map joint name -> [lower, upper]");
      }
      for (const auto& entry : map) {
        const std::string joint = entry.first.Scalar();
        const std::string field = std::string(key) + "." + joint;
        const auto body_index = model.FindJoint(joint);
        if (!body_index) {
          const std::string mimic = model.MimicJointMessage(joint);
          if (!mimic.empty()) throw reader.Error(entry.first, field, mimic);
          std::ostringstream names;
          for (const Body& body : model.bodies) {
            if (JointBoundsConstraint::IsOneDof(body)) names << " " << body.joint_name;
          }
          throw reader.Error(entry.first, field,
                             "model '" + model.name + "' has no revolute or prismatic joint '" +
                                 joint + "'; joints:" + names.str());
        }
        const Body& body = model.bodies[*body_index];
        if (degrees && body.joint_type != JointType::kRevolute) {
          throw reader.Error(entry.first, field,
                             "joints_deg is for revolute joints; give prismatic joints in m "
                             "under 'joints'");
        }
        if (bounds.count(*body_index)) {
          throw reader.Error(entry.first, field, "joint given twice");
        }
        const YAML::Node range = entry.second;
        if (!range.IsSequence() || range.size() != 2) {
          throw reader.Error(range, field, "expected [lower, upper] (null = URDF limit)");
        }
        const double scale = degrees ? M_PI / 180.0 : 1.0;
        double lo = body.limits.lower, up = body.limits.upper;
        if (!range[0].IsNull()) lo = std::max(lo, scale * reader.ReadDouble(range[0], field));
        if (!range[1].IsNull()) up = std::min(up, scale * reader.ReadDouble(range[1], field));
        if (lo > up) {
          std::ostringstream message;
          message << "bounds [" << lo << ", " << up
                  << "] (SI) are empty after intersection with the URDF limits ["
                  << body.limits.lower << ", " << body.limits.upper << "]";
          throw reader.Error(range, field, message.str());
        }
        bounds[*body_index] = {lo, up};
      }
    }
    reader.CheckNoUnknownFields();  // first: a misspelt 'joints' is the likely cause below
    if (bounds.empty()) {
      throw reader.Error(node, "joints", "give at least one joint under 'joints' or 'joints_deg'");
    }
    std::vector<int> bodies;
    Eigen::VectorXd lower(bounds.size()), upper(bounds.size());
    for (const auto& [body, range] : bounds) {
      lower[bodies.size()] = range.first;
      upper[bodies.size()] = range.second;
      bodies.push_back(body);
    }
    AddForEachPosture(reader.entry_name(), knots, problem, [&](const std::string& name) {
      return std::make_shared<JointBoundsConstraint>(name, context.model, bodies, lower, upper);
    });
  };
  return type;
}

}  // namespace wbp
