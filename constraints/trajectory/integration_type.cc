#include "constraints/trajectory/integration_type.h"

#include "constraints/spec_reader.h"
#include "constraints/trajectory/angular_momentum_integration_constraint.h"
#include "constraints/trajectory/com_integration_constraint.h"
#include "constraints/trajectory/configuration_integration_constraint.h"
#include "constraints/trajectory/trajectory_knots.h"
#include "constraints/trajectory/trajectory_support.h"

namespace wbp {
namespace {

struct Parts {
  bool configuration = true;
  bool angular_momentum = true;
  bool com = true;
};

Parts ReadParts(SpecReader& reader) {
  const YAML::Node node = reader.Get("parts");
  if (!node.IsDefined() || node.IsNull()) return {};
  const std::string expected = "a non-empty list of configuration, angular_momentum, com";
  if (!node.IsSequence() || node.size() == 0)
    throw reader.Error(node, "parts", "expected " + expected);
  Parts parts{false, false, false};
  for (const YAML::Node& item : node) {
    const std::string name = item.IsScalar() ? item.Scalar() : "";
    bool* flag = name == "configuration"      ? &parts.configuration
                 : name == "angular_momentum" ? &parts.angular_momentum
                 : name == "com"              ? &parts.com
                                              : nullptr;
    if (!flag) {
      throw reader.Error(item, "parts",
                         "unknown part '" + name +
                             "'; expected one of configuration, "
                             "angular_momentum, com");
    }
    if (*flag) throw reader.Error(item, "parts", "part '" + name + "' is listed twice");
    *flag = true;
  }
  return parts;
}

}  // namespace

ConstraintType IntegrationConstraintType() {
  ConstraintType type;
  type.name = "integration";
  type.summary =
      "backward Euler / trapezoidal integration of q, L, r, r' between consecutive knots "
      "(trajectory)";
  type.example_yaml = R"(type: integration
name: integration
parts: [configuration, angular_momentum, com]
)";
  type.factory = [](const YAML::Node& node, const SpecContext& context, const KnotSet& knots,
                    Problem& problem) {
    SpecReader reader(node, context);
    const Parts parts = ReadParts(reader);
    reader.CheckNoUnknownFields();
    namespace roles = trajectory_roles;
    const double weight = TrajectoryWeight(reader.model(), reader.entry_name());
    for (const Knot& knot : knots.knots) TrajectoryBlock(reader, knot, roles::kV);
    int pairs = 0;
    for (int i = 1; i < knots.size(); ++i) {
      const Knot& a = knots[i - 1];
      const Knot& b = knots[i];
      if (b.index != a.index + 1) continue;
      ++pairs;
      const std::string name = KnotEntryName(reader.entry_name(), b.index);
      const BlockId h = TrajectoryBlock(reader, b, roles::kH);
      if (parts.configuration) {
        problem.AddConstraint(
            std::make_shared<ConfigurationIntegrationConstraint>(name + ".configuration",
                                                                 context.model),
            {TrajectoryBlock(reader, a, roles::kQ), TrajectoryBlock(reader, b, roles::kQ),
             TrajectoryBlock(reader, b, roles::kV), h});
      }
      if (parts.angular_momentum) {
        problem.AddConstraint(std::make_shared<AngularMomentumIntegrationConstraint>(
                                  name + ".angular_momentum", weight),
                              {TrajectoryBlock(reader, a, roles::kAngularMomentum),
                               TrajectoryBlock(reader, b, roles::kAngularMomentum),
                               TrajectoryBlock(reader, b, roles::kAngularMomentumRate), h});
      }
      if (parts.com) {
        problem.AddConstraint(
            std::make_shared<ComIntegrationConstraint>(name + ".com"),
            {TrajectoryBlock(reader, a, roles::kCom), TrajectoryBlock(reader, b, roles::kCom),
             TrajectoryBlock(reader, a, roles::kComVelocity),
             TrajectoryBlock(reader, b, roles::kComVelocity),
             TrajectoryBlock(reader, b, roles::kComAcceleration), h});
      }
    }
    if (pairs == 0) {
      throw reader.Error(reader.node(), "knots",
                         "type 'integration' needs at least 2 consecutive knots in its span, "
                         "got " +
                             std::to_string(knots.size()) + " knot(s)");
    }
  };
  return type;
}

}  // namespace wbp
