#include "constraints/trajectory/friction_cone_constraint.h"

#include <cmath>
#include <limits>
#include <optional>

#include "constraints/factory_support.h"
#include "constraints/spec_reader.h"
#include "constraints/trajectory/knot_rows.h"
#include "constraints/trajectory/surface_geometry.h"
#include "constraints/trajectory/trajectory_entry.h"
#include "core/geometry/plane_tangent_basis.h"

namespace wbp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

ConstraintType FrictionConeConstraintType() {
  ConstraintType type;
  type.name = "friction_cone";
  type.summary =
      "contact force in the friction cone (exact or linearised) and centre of pressure in the "
      "hull of the contact's points, where the contact carries load";
  type.example_yaml = R"(type: friction_cone
name: left_foot_friction
contact: left_foot
normal: [0, 0, 1]
mu: 0.7
cone: exact
center_of_pressure: true
torsion: 0.05
)";
  type.factory = [](const YAML::Node& node, const SpecContext& context, const KnotSet& knots,
                    Problem& problem) {
    SpecReader reader(node, context);
    RequireTrajectoryKnots(reader, knots, {"q", "v"});
    const ContactBlocks contact = ReadContact(reader, knots, problem);
    if (reader.Has("normal") && reader.Has("surface")) {
      throw reader.Error("surface", "give either 'normal' or 'surface', not both");
    }
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
    if (reader.Has("surface")) {
      normal = ReadSurfaceGeometry(reader, "surface", true).normal;
    } else {
      normal = reader.OptionalDirection("normal", Eigen::Vector3d::UnitZ());
    }
    const double mu = reader.RequiredDouble("mu");
    if (!(mu > 0.0))
      throw reader.Error("mu", "the friction coefficient must be > 0, got " + std::to_string(mu));
    const std::string cone = reader.OptionalString("cone", "exact");
    if (cone != "exact" && cone != "linear") {
      throw reader.Error("cone", "expected 'exact' or 'linear', got '" + cone + "'");
    }
    const bool linear = cone == "linear";
    int edges = 4;
    if (reader.Has("edges")) {
      const double value = reader.RequiredDouble("edges");
      if (!linear) throw reader.Error("edges", "only a linear cone has edges");
      if (value != std::floor(value) || value < 3 || value > 15) {
        throw reader.Error("edges", "expected an integer in [3, 15], got " + std::to_string(value));
      }
      edges = static_cast<int>(value);
    }
    double smoothing = 1e-2;
    if (reader.Has("smoothing")) {
      if (linear) throw reader.Error("smoothing", "only the exact cone is smoothed");
      smoothing = reader.RequiredDouble("smoothing");
      if (!(smoothing > 0.0) || smoothing > 0.1) {
        throw reader.Error("smoothing", "expected a fraction of the weight in (0, 0.1], got " +
                                            std::to_string(smoothing));
      }
    }
    const bool center_of_pressure = reader.OptionalBool("center_of_pressure", true);
    std::optional<double> torsion;
    if (reader.Has("torsion")) torsion = reader.OptionalNonNegative("torsion", 0.0);
    reader.CheckNoUnknownFields();
    const int m = contact.num_points;
    if (center_of_pressure && 4 * m + 6 > 32) {
      bool any_torque = false;
      for (const ContactAtKnot& at : contact.knots) any_torque = any_torque || at.torque;
      if (any_torque) {
        throw reader.Error("center_of_pressure", "supports contacts of at most 6 points, '" +
                                                     contact.name + "' has " + std::to_string(m));
      }
    }
    const std::string entry = reader.entry_name();
    const double inv_weight = 1.0 / TrajectoryWeight(*context.model);
    Eigen::Vector3d t1, t2;
    PlaneTangentBasis(normal, t1, t2);
    for (const ContactAtKnot& at : contact.knots) {
      if (!at.force) continue;
      KnotRowsLayout layout;
      layout.block_sizes = {3};
      layout.entries = {{0, 0}, {0, 1}, {0, 2}};
      if (linear) {
        LinearFrictionConeRows rows;
        rows.normal = normal;
        rows.mu_cos = mu * std::cos(M_PI / edges);
        rows.inv_weight = inv_weight;
        for (int i = 0; i < edges; ++i) {
          const double angle = (2 * i + 1) * M_PI / edges;
          rows.directions.push_back(std::cos(angle) * t1 + std::sin(angle) * t2);
          layout.row_names.push_back(AtKnot(entry + ".facet[" + std::to_string(i) + "]", at.knot));
        }
        layout.row_names.push_back(AtKnot(entry + ".normal_force", at.knot));
        layout.lower = Eigen::VectorXd::Constant(edges + 1, -kInf);
        layout.upper = Eigen::VectorXd::Zero(edges + 1);
        layout.lower[edges] = 0.0;
        layout.upper[edges] = kInf;
        layout.linear = true;
        problem.AddConstraint(
            MakeKnotRows(AtKnot(entry + ".cone", at.knot), std::move(layout), rows), {*at.force});
      } else {
        ExactFrictionConeRows rows{normal, mu, smoothing, inv_weight};
        layout.lower = Eigen::VectorXd::Zero(1);
        layout.upper = Eigen::VectorXd::Constant(1, kInf);
        layout.row_names = {AtKnot(entry + ".cone", at.knot)};
        problem.AddConstraint(
            MakeKnotRows(AtKnot(entry + ".cone", at.knot), std::move(layout), rows), {*at.force});
      }
      if (torsion && at.torque) {
        KnotRowsLayout twist;
        twist.block_sizes = {3, 3};
        twist.entries = {{0, 0}, {0, 1}, {0, 2}, {1, 0}, {1, 1}, {1, 2}};
        twist.lower = Eigen::VectorXd::Zero(2);
        twist.upper = Eigen::VectorXd::Constant(2, kInf);
        twist.linear = true;
        twist.row_names = {AtKnot(entry + ".torsion[+]", at.knot),
                           AtKnot(entry + ".torsion[-]", at.knot)};
        problem.AddConstraint(MakeKnotRows(AtKnot(entry + ".torsion", at.knot), std::move(twist),
                                           TorsionalFrictionRows{normal, *torsion, inv_weight}),
                              {*at.force, *at.torque});
      }
      if (!center_of_pressure || !at.torque) continue;
      VariableBlock shares_block = VariableBlock::Bounded(
          AtKnot(entry + "/normal_force_shares", at.knot), Eigen::VectorXd::Zero(m),
          Eigen::VectorXd::Constant(m, kInf), Eigen::VectorXd::Zero(m));
      // Forces (N): the same typical magnitude as the contact's force (Problem's variable
      // scales, docs/trajectory.md "Row scaling").
      const Eigen::VectorXd& force_scale = problem.block(*at.force).scale;
      if (force_scale.size() > 0) shares_block.scale = Eigen::VectorXd::Constant(m, force_scale[2]);
      const BlockId shares = problem.AddVariableBlock(std::move(shares_block));
      KnotRowsLayout cop;
      cop.block_sizes = {m, 3 * m, 3, 3};
      for (int i = 0; i < m; ++i) cop.entries.push_back({0, i});
      for (int i = 0; i < 3 * m; ++i) cop.entries.push_back({1, i});
      for (int b = 2; b <= 3; ++b) {
        for (int a = 0; a < 3; ++a) cop.entries.push_back({b, a});
      }
      cop.lower = cop.upper = Eigen::VectorXd::Zero(3);
      cop.row_names = {AtKnot(entry + ".force_shares", at.knot),
                       AtKnot(entry + ".center_of_pressure[t1]", at.knot),
                       AtKnot(entry + ".center_of_pressure[t2]", at.knot)};
      CenterOfPressureRows rows{normal, t1, t2, m, inv_weight};
      problem.AddConstraint(
          MakeKnotRows(AtKnot(entry + ".center_of_pressure", at.knot), std::move(cop), rows),
          {shares, at.points, *at.force, *at.torque});
    }
  };
  return type;
}

}  // namespace wbp
