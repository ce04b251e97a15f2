#include "constraints/trajectory/trajectory_entry.h"

#include <set>
#include <stdexcept>

#include "constraints/trajectory/trajectory_knots.h"

namespace wbp {

double TrajectoryWeight(const Model& model) {
  const double weight = model.total_mass * model.gravity_W.norm();
  if (!(weight > 0.0)) {
    throw std::invalid_argument("trajectory rows: the model's weight m |g| must be positive");
  }
  return weight;
}

void RequireTrajectoryKnots(const SpecReader& reader, const KnotSet& knots,
                            const std::vector<std::string>& roles) {
  for (int i = 0; i < knots.size(); ++i) {
    for (const std::string& role : roles) {
      if (!knots[i].Find(role)) {
        throw reader.Error(reader.node(), "type",
                           "type '" + reader.type() +
                               "' needs a trajectory problem (knots with the blocks of "
                               "constraints/trajectory/trajectory_knots.h), but knot " +
                               std::to_string(knots[i].index) + " has no '" + role + "' block");
      }
    }
  }
}

ContactBlocks ReadContact(SpecReader& reader, const KnotSet& knots, const Problem& problem,
                          const std::string& key) {
  namespace roles = trajectory_roles;
  ContactBlocks out;
  out.name = reader.RequiredString(key);
  if (knots.size() == 0) {
    throw reader.Error(key, "the entry's span holds no knot");
  }
  std::set<std::string> known;
  for (int i = 0; i < knots.size(); ++i) {
    for (const std::string& name : ContactNamesAt(knots[i])) known.insert(name);
  }
  if (!known.count(out.name)) {
    std::string list;
    for (const std::string& name : known) list += (list.empty() ? "" : ", ") + name;
    throw reader.Error(key, "unknown contact '" + out.name + "' (the problem's contacts: " +
                                (list.empty() ? "none" : list) + ")");
  }
  for (int i = 0; i < knots.size(); ++i) {
    const std::optional<BlockId> points = knots[i].Find(roles::ContactPoints(out.name));
    if (!points) {
      throw reader.Error(key, "contact '" + out.name + "' has no points block at knot " +
                                  std::to_string(knots[i].index));
    }
    const int size = problem.block(*points).size();
    if (size % 3 != 0 || size == 0) {
      throw reader.Error(key, "the points block of contact '" + out.name + "' has " +
                                  std::to_string(size) + " entries, not 3 per point");
    }
    if (out.num_points == 0) out.num_points = size / 3;
    ContactAtKnot at;
    at.knot = knots[i].index;
    at.points = *points;
    at.force = knots[i].Find(roles::ContactForce(out.name));
    at.torque = knots[i].Find(roles::ContactTorque(out.name));
    out.knots.push_back(at);
  }
  return out;
}

}  // namespace wbp
