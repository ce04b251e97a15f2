#pragma once
/// @file
/// The immutable rigid-body model of a robot: a tree of bodies connected by 1-dof joints, with
/// an optional floating base, named frames and collision geometry. Built once (from a URDF by
/// `LoadUrdfModel`, or programmatically) and never changed by an algorithm; every algorithm's
/// intermediate results live in a `KinematicsData` (core/kinematics/kinematics_data.h).
///
/// Conventions (units SI: m, rad, kg, s):
/// - Configuration q (size nq). Floating base: q = [p_WB (3, base origin in world),
///   quaternion of R_WB as (w, x, y, z) (4), joint positions in body order]. Fixed base: q holds
///   joint positions only.
/// - Velocity v (size nv). Floating base: v = [w_WB expressed in B (3, angular velocity of the
///   base), v_WBo expressed in B (3, velocity of the base origin), joint rates]. Fixed base:
///   joint rates only. For body-frame base velocities, backward Euler is q+ = q (+) v dt with
///   p+ = p + R_WB v_B dt and R+ = R_WB exp([w_B] dt) (see core/kinematics/configuration.h).
/// - Each body's frame B coincides with its joint frame: at q = 0 it sits at `X_PB0` in the
///   parent body's frame; a revolute joint rotates B about `axis_B`, a prismatic one translates
///   it along `axis_B` (the axis is the same in the joint frame before and after the motion).
/// - Fixed-joint children (URDF) are merged into their parent body: their inertia is combined
///   into the parent's, and each merged link is kept as a named frame.
/// - A mimic joint follows another 1-dof joint (q_j = multiplier q_i + offset) and has no
///   coordinate in q or v.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace wbp {

/// Kind of joint that connects a body to its parent. `kFloating` is the root of a floating-base
/// model (6 dofs, 7 coordinates); `kFixed` is the root of a fixed-base model, welded to world.
enum class JointType { kRevolute, kPrismatic, kFloating, kFixed };

/// Limits of a 1-dof joint (rad or m, rad/s or m/s, N m or N). Absent limits are infinite.
struct JointLimits {
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  double velocity = std::numeric_limits<double>::infinity();
  double effort = std::numeric_limits<double>::infinity();
};

/// Mass properties of a body: mass (kg), centre of mass p_BBcm (m, in body frame B), and the
/// rotational inertia I_Bcm (kg m^2) about the centre of mass, expressed in B.
struct BodyInertia {
  double mass = 0.0;
  Eigen::Vector3d p_BBcm = Eigen::Vector3d::Zero();
  Eigen::Matrix3d I_Bcm = Eigen::Matrix3d::Zero();
};

/// A collision shape fixed on a body, placed at X_BG in the body frame. Sizes in metres. Box:
/// full side lengths `box_size`; sphere: `radius`; cylinder and capsule: `radius`, `length`
/// along the shape's z axis (capsule length excludes the caps); mesh: `mesh_path` (absolute,
/// `package://` resolved) and `mesh_scale`.
struct CollisionGeometry {
  enum class Type { kBox, kSphere, kCylinder, kCapsule, kMesh };
  Type type = Type::kBox;
  std::string name;  ///< URDF collision name, or "<link>_collision_<i>".
  Eigen::Isometry3d X_BG = Eigen::Isometry3d::Identity();
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();
  double radius = 0.0;
  double length = 0.0;
  std::string mesh_path;
  Eigen::Vector3d mesh_scale = Eigen::Vector3d::Ones();
};

/// A rigid body of the kinematic tree and the joint that connects it to its parent.
struct Body {
  std::string name;        ///< URDF link name of the body (the link that owns the joint).
  int parent = -1;         ///< Parent body index; -1 for the root (attached to world).
  std::string joint_name;  ///< URDF joint name; "" for the root.
  JointType joint_type = JointType::kFixed;
  Eigen::Isometry3d X_PB0 = Eigen::Isometry3d::Identity();  ///< Body frame in parent at q = 0.
  Eigen::Vector3d axis_B = Eigen::Vector3d::UnitZ();        ///< Unit joint axis, in B.
  int idx_q = -1;                             ///< First coordinate of this joint in q (-1 if none).
  int idx_v = -1;                             ///< First coordinate of this joint in v (-1 if none).
  JointLimits limits;                         ///< For 1-dof joints (unused by a mimic joint).
  BodyInertia inertia;                        ///< Includes all merged fixed-joint children.
  std::vector<CollisionGeometry> collisions;  ///< Includes merged children's, moved into B.
  /// Mimic joint (URDF `<mimic>`): a revolute or prismatic joint whose position follows
  /// mimic_multiplier * q_source + mimic_offset (rad or m), q_source being the position of the
  /// 1-dof joint of body `mimic_source`, itself not a mimic joint. A mimic joint has no
  /// coordinate of its own (idx_q = idx_v = -1). -1: an independent joint, for which Finalize
  /// sets the multiplier to 1 and the offset to 0 (its position is then 1 * q_self + 0).
  int mimic_source = -1;
  double mimic_multiplier = 1.0;
  double mimic_offset = 0.0;

  bool is_mimic() const { return mimic_source >= 0; }
};

/// A named frame F rigidly attached to body `body`, placed at X_BF in the body frame.
struct Frame {
  /// Where a frame comes from: the body itself, a URDF link merged through a fixed joint, a
  /// Drake-dialect `<frame>` element, or a user frame (frames YAML or C++).
  enum class Kind { kBody, kMergedLink, kUrdfFrame, kUser };
  std::string name;
  int body = -1;
  Eigen::Isometry3d X_BF = Eigen::Isometry3d::Identity();
  Kind kind = Kind::kBody;
};

/// The immutable robot model. Bodies are ordered so that a parent always precedes its
/// children; frames 0..num_bodies()-1 are the bodies' own frames, in the same order.
class Model {
 public:
  std::string name;
  bool floating_base = true;
  int nq = 0;
  int nv = 0;
  Eigen::Vector3d gravity_W{0.0, 0.0, -9.81};  ///< m/s^2, world frame.
  std::vector<Body> bodies;
  std::vector<Frame> frames;
  /// Names of q and v coordinates, e.g. "base_x", "base_qw", "<joint>".
  std::vector<std::string> q_names;
  std::vector<std::string> v_names;
  /// Sum of the masses of the moving bodies (kg). A fixed-base root is welded to world and does
  /// not move: like Pinocchio, it is left out of mass, CoM and momentum.
  double total_mass = 0.0;

  int num_bodies() const { return static_cast<int>(bodies.size()); }
  int num_frames() const { return static_cast<int>(frames.size()); }

  /// Index of the frame (body, merged link or extra frame) with this name, if any.
  std::optional<int> FindFrame(const std::string& frame_name) const;
  /// Index of the frame with this name. @throws std::invalid_argument naming the frame and
  /// listing the closest existing names.
  int GetFrame(const std::string& frame_name) const;
  /// Index of the body whose 1-dof joint has this name and its own coordinate, if any (a mimic
  /// joint is not found: see FindMimicJoint).
  std::optional<int> FindJoint(const std::string& joint_name) const;
  /// The 1-dof joints with a coordinate of their own (not mimic joints): joint name -> body
  /// index, ordered by name.
  std::map<std::string, int> CoordinateJoints() const;
  /// Index of the body whose mimic joint has this name, if any.
  std::optional<int> FindMimicJoint(const std::string& joint_name) const;
  /// For a mimic joint's name, a message for a user who named it where a joint with its own
  /// coordinate is needed: "'j' is a mimic joint of 's' (j = m * s + o, rad or m): it has no
  /// coordinate of its own; give 's' instead". Empty for any other name.
  std::string MimicJointMessage(const std::string& joint_name) const;

  /// Position (rad or m) of the 1-dof joint of body `body_index` at configuration q: q[idx_q],
  /// or multiplier * q_source + offset for a mimic joint. @pre the body has a 1-dof joint.
  double JointPosition(int body_index, const Eigen::Ref<const Eigen::VectorXd>& q) const {
    const Body& body = bodies[body_index];
    if (!body.is_mimic()) return q[body.idx_q];
    return body.mimic_multiplier * q[bodies[body.mimic_source].idx_q] + body.mimic_offset;
  }

  /// Bodies whose joint is a mimic joint, in body order (set by Finalize).
  std::vector<int> mimic_bodies;

  /// The nominal configuration: base at the origin with identity orientation, joints at 0
  /// clamped into their limits.
  Eigen::VectorXd NeutralConfiguration() const;

  /// Adds a user frame on body `body_index` at X_BF. @throws std::invalid_argument if the name
  /// is taken or the body index is out of range.
  void AddFrame(const std::string& frame_name, int body_index, const Eigen::Isometry3d& X_BF);

  /// Recomputes nq, nv, idx_q/idx_v, q/v names, mimic_bodies, total mass and body frames from
  /// `bodies` (used by builders). @throws std::invalid_argument if a parent does not precede a
  /// child, or a mimic joint is not a 1-dof joint following an independent 1-dof joint.
  void Finalize();
};

}  // namespace wbp
