#pragma once
/// @file
/// What the factories of the trajectory constraint types share: the weight W_g that scales
/// force rows (docs/trajectory.md, "Row scaling"), the check that the knots are those of a
/// trajectory problem, and a contact's blocks over an entry's span (trajectory_knots.h).

#include <optional>
#include <string>
#include <vector>

#include "constraints/constraint_registry.h"
#include "constraints/spec_reader.h"
#include "core/nlp/problem.h"

namespace wbp {

/// W_g = m |g| (N): total mass times the norm of the model's gravity.
/// @throws std::invalid_argument if it is not positive.
double TrajectoryWeight(const Model& model);

/// The blocks of one contact at one knot of an entry's span.
struct ContactAtKnot {
  int knot = 0;  ///< knot index in the problem
  BlockId points = -1;
  std::optional<BlockId> force;   ///< present: the contact may carry load (active) here
  std::optional<BlockId> torque;  ///< surface and grasp contacts, with the force
};

/// A contact's blocks over the knots of an entry's span, in order.
struct ContactBlocks {
  std::string name;
  int num_points = 0;
  std::vector<ContactAtKnot> knots;
  /// True if knots i - 1 and i of the span are consecutive knots of the problem.
  bool Consecutive(int i) const { return i >= 1 && knots[i].knot == knots[i - 1].knot + 1; }
};

/// @throws SpecError (naming the type) unless every knot of the span has the trajectory roles
/// (trajectory_knots.h): the type needs a trajectory problem, not IK postures.
void RequireTrajectoryKnots(const SpecReader& reader, const KnotSet& knots,
                            const std::vector<std::string>& roles);

/// Reads the contact name in field `key` and returns its blocks over the span.
/// @throws SpecError for a span without knots, a contact no knot of the span has (listing the
/// contacts it has), or a points block whose size is not a multiple of 3.
ContactBlocks ReadContact(SpecReader& reader, const KnotSet& knots, const Problem& problem,
                          const std::string& key = "contact");

/// "<entry>@<knot>": the name of an entry's block at one knot.
inline std::string AtKnot(const std::string& name, int knot) {
  return name + "@" + std::to_string(knot);
}

}  // namespace wbp
