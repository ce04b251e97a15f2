#pragma once
/// @file
/// The variable blocks of a trajectory problem (docs/trajectory.md, "Variables") and their
/// roles in a Knot: one place that names and sizes them, used by the trajectory planner, the
/// trajectory constraint types' factories and their tests.
///
/// Roles per knot k (block name "<role>@<k>"):
/// | role | size | unit | present |
/// |---|---|---|---|
/// | q | nq | m, rad | every knot (unit quaternion marked; PostureKinematics bound) |
/// | v | nv | m/s, rad/s | every knot |
/// | h | 1 | s | k >= 1 (t[k] - t[k-1]) |
/// | com, com_velocity, com_acceleration | 3 | m, m/s, m/s^2 | every knot |
/// | angular_momentum, angular_momentum_rate | 3 | kg m^2/s, N m | every knot |
/// | contact/<name>/points | 3 m_j | m | every knot (point i at offset 3 i) |
/// | contact/<name>/force | 3 | N | knots where contact <name> may carry load |
/// | contact/<name>/torque | 3 | N m | as force, for surface and grasp contacts |
///
/// A scheduled contact is active exactly at the knots that have its force block; a contact
/// with a free schedule has a force block at every knot and complementarity decides.

#include <memory>
#include <string>
#include <vector>

#include "constraints/constraint_registry.h"
#include "constraints/posture_kinematics.h"
#include "core/model/model.h"
#include "core/nlp/problem.h"

namespace wbp {

/// Role names of the per-knot trajectory blocks (see the file comment).
namespace trajectory_roles {
inline constexpr const char* kQ = "q";
inline constexpr const char* kV = "v";
inline constexpr const char* kH = "h";
inline constexpr const char* kCom = "com";
inline constexpr const char* kComVelocity = "com_velocity";
inline constexpr const char* kComAcceleration = "com_acceleration";
inline constexpr const char* kAngularMomentum = "angular_momentum";
inline constexpr const char* kAngularMomentumRate = "angular_momentum_rate";
/// "contact/<name>/points", "contact/<name>/force", "contact/<name>/torque".
std::string ContactPoints(const std::string& contact);
std::string ContactForce(const std::string& contact);
std::string ContactTorque(const std::string& contact);
}  // namespace trajectory_roles

/// Which blocks one contact has: its number of points m_j, whether it has a torque (surface
/// and grasp contacts) and at which knots it has force (and torque) blocks.
struct TrajectoryContactLayout {
  std::string name;
  int num_points = 1;
  bool has_torque = false;
  std::vector<bool> has_force;  ///< per knot (size num_knots)
};

/// The shape of a trajectory problem: number of knots, the time of each knot (s; its initial
/// h[k] = t[k] - t[k-1], which must be > 0) and the contacts.
struct TrajectoryLayout {
  std::vector<double> times;
  std::vector<TrajectoryContactLayout> contacts;
  int num_knots() const { return static_cast<int>(times.size()); }
};

/// What AddTrajectoryBlocks added: the knots with every block by role (for the registry and
/// for the planner) and the PostureKinematics of each knot's q block.
struct TrajectoryBlocks {
  KnotSet knots;
  std::vector<SharedId> posture_kinematics;
  std::vector<std::shared_ptr<PostureKinematics>> kinematics;
};

/// Adds every block of `layout` to `problem` (names "<role>@<k>", e.g. "com_velocity@3",
/// "contact/left_foot/force@7"): free blocks, initial values zero except q (the model's
/// neutral configuration) and h (from the times), and one PostureKinematics per q block.
/// @throws std::invalid_argument for fewer than 2 knots, non-increasing times, an empty or
/// repeated contact name, num_points < 1 or a has_force of the wrong size.
TrajectoryBlocks AddTrajectoryBlocks(Problem& problem, std::shared_ptr<const Model> model,
                                     const TrajectoryLayout& layout);

/// The names of the contacts whose blocks knot `knot` has (from its "contact/<name>/points"
/// roles), sorted.
std::vector<std::string> ContactNamesAt(const Knot& knot);

}  // namespace wbp
