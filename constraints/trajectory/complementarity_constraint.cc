#include "constraints/trajectory/complementarity_constraint.h"

#include <limits>

#include "constraints/factory_support.h"
#include "constraints/spec_reader.h"
#include "constraints/trajectory/contact_constraint.h"
#include "constraints/trajectory/knot_rows.h"
#include "constraints/trajectory/trajectory_entry.h"
#include "core/geometry/plane_tangent_basis.h"

namespace wbp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<LocalEntry> Entries3(int block, int offset) {
  return {{block, offset}, {block, offset + 1}, {block, offset + 2}};
}

}  // namespace

ConstraintType ComplementarityConstraintType() {
  ConstraintType type;
  type.name = "complementarity";
  type.summary =
      "free-schedule contact: gap >= 0, normal force >= 0, gap x force <= eps, no slip while "
      "loaded (eps in the bounds only)";
  type.example_yaml = R"(type: complementarity
name: right_hand_complementarity
contact: right_hand
surface: {type: plane, point: [0.5, 0, 0], normal: [-1, 0, 0]}
eps: 1.0e-4
knots: [1, 2]
)";
  type.factory = [](const YAML::Node& node, const SpecContext& context, const KnotSet& knots,
                    Problem& problem) {
    SpecReader reader(node, context);
    RequireTrajectoryKnots(reader, knots, {"q", "v"});
    const ContactBlocks contact = ReadContact(reader, knots, problem);
    const SurfaceGeometry surface = ReadSurfaceGeometry(reader, "surface", true);
    const double eps = reader.OptionalDouble("eps", 1e-4);
    if (!(eps > 0.0)) throw reader.Error("eps", "must be > 0 N m, got " + std::to_string(eps));
    reader.CheckNoUnknownFields();
    for (const ContactAtKnot& at : contact.knots) {
      if (!at.force) {
        throw reader.Error("contact", "contact '" + contact.name + "' has no force block at knot " +
                                          std::to_string(at.knot) +
                                          ": complementarity needs a free schedule (a force "
                                          "block at every knot of its span)");
      }
    }
    const std::string entry = reader.entry_name();
    const double inv_weight = 1.0 / TrajectoryWeight(*context.model);
    const double bound = eps * inv_weight;
    const int m = contact.num_points;
    Eigen::Vector3d t1, t2;
    PlaneTangentBasis(surface.normal, t1, t2);
    for (int i = 0; i < static_cast<int>(contact.knots.size()); ++i) {
      const ContactAtKnot& at = contact.knots[i];
      for (int p = 0; p < m; ++p) {
        const std::string base = m > 1 ? entry + ".p" + std::to_string(p) : entry;
        KnotRowsLayout gap;
        gap.block_sizes = {3 * m};
        gap.entries = Entries3(0, 3 * p);
        gap.lower = Eigen::VectorXd::Zero(1);
        gap.upper = Eigen::VectorXd::Constant(1, kInf);
        gap.row_names = {AtKnot(base + ".gap", at.knot)};
        gap.linear = true;
        problem.AddConstraint(MakeKnotRows(AtKnot(base + ".gap", at.knot), std::move(gap),
                                           SurfacePointRows{surface, true, false}),
                              {at.points});
        KnotRowsLayout product;
        product.block_sizes = {3 * m, 3};
        product.entries = Entries3(0, 3 * p);
        for (const LocalEntry& e : Entries3(1, 0)) product.entries.push_back(e);
        const int rows = 1 + surface.num_region_rows();
        product.lower = Eigen::VectorXd::Constant(rows, -kInf);
        product.upper = Eigen::VectorXd::Constant(rows, bound);
        product.row_names.push_back(AtKnot(base + ".complementarity", at.knot));
        for (int j = 1; j < rows; ++j) {
          product.row_names.push_back(
              AtKnot(base + ".loaded_region[" + std::to_string(j - 1) + "]", at.knot));
        }
        problem.AddConstraint(MakeKnotRows(AtKnot(base + ".complementarity", at.knot),
                                           std::move(product), GapForceRows{surface, inv_weight}),
                              {at.points, *at.force});
      }
      KnotRowsLayout normal;
      normal.block_sizes = {3};
      normal.entries = Entries3(0, 0);
      normal.lower = Eigen::VectorXd::Zero(1);
      normal.upper = Eigen::VectorXd::Constant(1, kInf);
      normal.row_names = {AtKnot(entry + ".normal_force", at.knot)};
      normal.linear = true;
      problem.AddConstraint(
          MakeKnotRows(AtKnot(entry + ".normal_force", at.knot), std::move(normal),
                       NormalForceRows{surface.normal, inv_weight}),
          {*at.force});
      if (!contact.Consecutive(i)) continue;
      const ContactAtKnot& prev = contact.knots[i - 1];
      VariableBlock load_block =
          VariableBlock::Bounded(AtKnot(entry + "/slip_load", at.knot), Eigen::VectorXd::Zero(1),
                                 Eigen::VectorXd::Constant(1, kInf), Eigen::VectorXd::Zero(1));
      // A load (N): the same typical magnitude as the contact's force (Problem's variable
      // scales, docs/trajectory.md "Row scaling").
      const Eigen::VectorXd& force_scale = problem.block(*at.force).scale;
      if (force_scale.size() > 0) load_block.scale = Eigen::VectorXd::Constant(1, force_scale[2]);
      const BlockId load = problem.AddVariableBlock(std::move(load_block));
      KnotRowsLayout between;
      between.block_sizes = {1, 3, 3};
      between.entries = {{0, 0}};
      for (const LocalEntry& e : Entries3(1, 0)) between.entries.push_back(e);
      for (const LocalEntry& e : Entries3(2, 0)) between.entries.push_back(e);
      between.lower = Eigen::VectorXd::Constant(1, -kInf);
      between.upper = Eigen::VectorXd::Zero(1);
      between.row_names = {AtKnot(entry + ".slip_load", at.knot)};
      problem.AddConstraint(MakeKnotRows(AtKnot(entry + ".slip_load", at.knot), std::move(between),
                                         SlipLoadRows{surface.normal, inv_weight}),
                            {load, *prev.force, *at.force});
      for (int p = 0; p < m; ++p) {
        const std::string base = m > 1 ? entry + ".p" + std::to_string(p) : entry;
        KnotRowsLayout slip;
        slip.block_sizes = {1, 3 * m, 3 * m};
        slip.entries = {{0, 0}};
        for (const LocalEntry& e : Entries3(1, 3 * p)) slip.entries.push_back(e);
        for (const LocalEntry& e : Entries3(2, 3 * p)) slip.entries.push_back(e);
        slip.lower = Eigen::VectorXd::Constant(2, -bound);
        slip.upper = Eigen::VectorXd::Constant(2, bound);
        slip.row_names = {AtKnot(base + ".slip[t1]", at.knot), AtKnot(base + ".slip[t2]", at.knot)};
        problem.AddConstraint(MakeKnotRows(AtKnot(base + ".slip", at.knot), std::move(slip),
                                           LoadedSlipRows{t1, t2, inv_weight}),
                              {load, prev.points, at.points});
      }
    }
  };
  return type;
}

}  // namespace wbp
