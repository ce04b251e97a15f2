#include "constraints/trajectory/contact_constraint.h"

#include <limits>

#include "constraints/factory_support.h"
#include "constraints/spec_reader.h"
#include "constraints/trajectory/knot_rows.h"
#include "constraints/trajectory/trajectory_entry.h"

namespace wbp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<LocalEntry> PointEntries(int block, int point) {
  return {{block, 3 * point}, {block, 3 * point + 1}, {block, 3 * point + 2}};
}

std::string PointName(const std::string& entry, int num_points, int i) {
  return num_points > 1 ? entry + ".p" + std::to_string(i) : entry;
}

}  // namespace

ConstraintType ContactConstraintType() {
  ConstraintType type;
  type.name = "contact";
  type.summary =
      "contact points follow their frame; on the surface, inside its region and not slipping "
      "while active (force block), above a clearance while inactive";
  type.example_yaml = R"(type: contact
name: left_foot_contact
contact: left_foot
frame: l_foot_sole
points: [[0.12, 0.06, 0], [0.12, -0.06, 0], [-0.12, 0.06, 0], [-0.12, -0.06, 0]]
surface: {type: plane, point: [0, 0, 0], normal: [0, 0, 1],
          region: [[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]]}
clearance: 0.02
)";
  type.factory = [](const YAML::Node& node, const SpecContext& context, const KnotSet& knots,
                    Problem& problem) {
    SpecReader reader(node, context);
    RequireTrajectoryKnots(reader, knots, {"q", "v"});
    const ContactBlocks contact = ReadContact(reader, knots, problem);
    const int frame = reader.RequiredFrame("frame");
    if (!reader.Has("points")) {
      throw reader.MissingError("points",
                                "required list of the contact's points [[x, y, z], ...] "
                                "(m, in the frame) is missing");
    }
    const std::vector<Eigen::Vector3d> points = reader.OptionalPoints("points", {});
    if (static_cast<int>(points.size()) != contact.num_points) {
      throw reader.Error("points", std::to_string(points.size()) + " points given, but contact '" +
                                       contact.name + "' has " +
                                       std::to_string(contact.num_points) +
                                       " (its points block holds " +
                                       std::to_string(3 * contact.num_points) + " entries)");
    }
    const SurfaceGeometry surface = ReadSurfaceGeometry(reader, "surface", false);
    std::optional<double> clearance;
    if (reader.Has("clearance")) clearance = reader.OptionalNonNegative("clearance", 0.0);
    bool free_schedule = false;
    if (reader.Has("schedule")) {
      const std::string schedule = reader.RequiredString("schedule");
      if (schedule != "free") {
        throw reader.Error("schedule",
                           "expected 'free' (or no schedule field: the force blocks "
                           "give the schedule), got '" +
                               schedule + "'");
      }
      free_schedule = true;
    }
    reader.CheckNoUnknownFields();
    if (free_schedule && clearance) {
      throw reader.Error("clearance",
                         "a free schedule has no clearance rows (complementarity "
                         "decides where the contact is)");
    }
    const std::string entry = reader.entry_name();
    const int m = contact.num_points;
    const bool linear_gap = surface.type == SurfaceGeometry::Type::kPlane;
    for (int i = 0; i < static_cast<int>(contact.knots.size()); ++i) {
      const ContactAtKnot& at = contact.knots[i];
      const BlockId q = knots[i].q();
      for (int p = 0; p < m; ++p) {
        const std::string base = PointName(entry, m, p);
        KnotRowsLayout layout;
        layout.model = context.model;
        layout.inputs = {KinematicInput::Point(frame, points[p])};
        layout.block_sizes.assign(1, 3 * m);
        layout.entries = PointEntries(0, p);
        layout.lower = layout.upper = Eigen::VectorXd::Zero(3);
        for (int a = 0; a < 3; ++a) {
          layout.row_names.push_back(AtKnot(base + ".c-p[" + AxisName(a) + "]", at.knot));
        }
        problem.AddConstraint(
            MakeKnotRows(AtKnot(base + ".point", at.knot), std::move(layout), ContactPointRows{}),
            {q, at.points});
      }
      if (free_schedule) continue;
      const bool active = at.force.has_value();
      if (active || clearance) {
        for (int p = 0; p < m; ++p) {
          const std::string base = PointName(entry, m, p);
          // Active on a bar's axis (radius 0): two linear rows across the axis, not the
          // distance, whose square root has no derivative on the axis.
          const bool axis = active && surface.is_axis();
          SurfacePointRows rows{surface, true, active && surface.num_region_rows() > 0, axis};
          const int num_gap = axis ? 2 : 1;
          const int num_rows = num_gap + (rows.region ? surface.num_region_rows() : 0);
          KnotRowsLayout layout;
          layout.block_sizes.assign(1, 3 * m);
          layout.entries = PointEntries(0, p);
          layout.lower = Eigen::VectorXd::Zero(num_rows);
          layout.upper = Eigen::VectorXd::Zero(num_rows);
          layout.linear = linear_gap || axis;
          if (axis) {
            layout.row_names.push_back(AtKnot(base + ".axis[0]", at.knot));
            layout.row_names.push_back(AtKnot(base + ".axis[1]", at.knot));
          } else if (active) {
            layout.row_names.push_back(AtKnot(base + ".gap", at.knot));
          } else {
            layout.lower[0] = *clearance;
            layout.upper[0] = kInf;
            layout.row_names.push_back(AtKnot(base + ".clearance", at.knot));
          }
          for (int j = num_gap; j < num_rows; ++j) {
            layout.lower[j] = surface.RegionLower();
            layout.upper[j] = surface.RegionUpper();
            layout.row_names.push_back(
                AtKnot(base + ".region[" + std::to_string(j - num_gap) + "]", at.knot));
          }
          const std::string name = base + (active ? ".on_surface" : ".clearance");
          problem.AddConstraint(MakeKnotRows(AtKnot(name, at.knot), std::move(layout), rows),
                                {at.points});
        }
      }
      if (active && contact.Consecutive(i) && contact.knots[i - 1].force) {
        for (int p = 0; p < m; ++p) {
          const std::string base = PointName(entry, m, p);
          KnotRowsLayout layout;
          layout.block_sizes.assign(2, 3 * m);
          layout.entries = PointEntries(0, p);
          for (const LocalEntry& e : PointEntries(1, p)) layout.entries.push_back(e);
          layout.lower = layout.upper = Eigen::VectorXd::Zero(3);
          layout.linear = true;
          for (int a = 0; a < 3; ++a) {
            layout.row_names.push_back(AtKnot(base + ".no_slip[" + AxisName(a) + "]", at.knot));
          }
          problem.AddConstraint(
              MakeKnotRows(AtKnot(base + ".no_slip", at.knot), std::move(layout), NoSlipRows{}),
              {contact.knots[i - 1].points, at.points});
        }
      }
    }
  };
  return type;
}

}  // namespace wbp
