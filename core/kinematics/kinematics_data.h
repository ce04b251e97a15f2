#pragma once
/// @file
/// The preallocated workspace of the kinematics algorithms (Pinocchio-style Model/Data split).
/// One `KinematicsData` per thread (or per trajectory knot); the `Model` is shared and const.
/// Every field is sized by the constructor: the algorithms in kinematics.h never allocate.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "core/model/model.h"

namespace wbp {

/// 6 x nv matrix whose columns are spatial vectors [angular (3); linear (3)].
using Matrix6Xd = Eigen::Matrix<double, 6, Eigen::Dynamic>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

/// Number of velocity coordinates of a body's joint: 6 floating, 1 revolute or prismatic, 0 fixed
/// or mimic (a mimic joint has no coordinate; its motion is a dof column of S_W all the same).
inline int NumJointDofs(const Body& body) {
  switch (body.joint_type) {
    case JointType::kFloating:
      return 6;
    case JointType::kRevolute:
    case JointType::kPrismatic:
      return body.is_mimic() ? 0 : 1;
    case JointType::kFixed:
      return 0;
  }
  return 0;
}

/// A spatial inertia about the world origin, world axes, in compact form: mass (kg), first mass
/// moment m p_WCm (kg m) and rotational inertia about the world origin I_O (kg m^2). As a 6 x 6
/// matrix it maps a twist [w; v_O] to the momentum [I_O w + h x v_O; m v_O - h x w].
struct WorldInertia {
  double mass = 0.0;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
  Eigen::Matrix3d I_O = Eigen::Matrix3d::Zero();

  /// Momentum [angular about the world origin; linear] of a twist [w; v_O] about the origin.
  template <typename Twist>
  Vector6d Momentum(const Eigen::MatrixBase<Twist>& twist) const {
    const Eigen::Vector3d w = twist.template head<3>();
    const Eigen::Vector3d v = twist.template tail<3>();
    Vector6d out;
    out.head<3>().noalias() = I_O * w;
    out.head<3>() += first_moment.cross(v);
    out.tail<3>() = mass * v - first_moment.cross(w);
    return out;
  }
  WorldInertia& operator+=(const WorldInertia& other) {
    mass += other.mass;
    first_moment += other.first_moment;
    I_O += other.I_O;
    return *this;
  }
  /// The 6 x 6 matrix form (for tests and debugging).
  Eigen::Matrix<double, 6, 6> Matrix() const;
};

/// Results and intermediates of the kinematics algorithms, valid for the q (and v) of the last
/// call. Which fields an algorithm fills is stated on the algorithm.
struct KinematicsData {
  explicit KinematicsData(const Model& model);

  /// Pose of each body frame B in world W (after ForwardKinematics). Other frames' poses come
  /// from FramePose (core/kinematics/kinematics.h), computed where they are read.
  std::vector<Eigen::Isometry3d, Eigen::aligned_allocator<Eigen::Isometry3d>> X_WB;
  /// Column i (a "dof"): the spatial axis of one joint motion in world coordinates, Plücker
  /// [angular; linear] about the world origin (after ForwardKinematics). Columns 0..nv-1 are the
  /// velocity coordinates; columns nv.. (num_dofs - nv of them) are the mimic joints, in the
  /// order of Model::mimic_bodies. The twist of body b is the sum over the dofs of b and its
  /// ancestors of S_W.col(i) * dof_scale[i] * v[dof_coordinate[i]].
  Matrix6Xd S_W;
  /// Number of dofs (columns of S_W): nv plus the number of mimic joints.
  int num_dofs = 0;
  /// For each dof: the index of the body whose joint owns it.
  std::vector<int> dof_body;
  /// For each dof: the velocity coordinate that drives it (itself, or a mimic joint's source),
  /// and the factor (1, or the mimic multiplier): d(dof position) = dof_scale d(q coordinate).
  std::vector<int> dof_coordinate;
  std::vector<double> dof_scale;
  /// For each body: its joint's dofs are [body_dof_begin[b], body_dof_end[b]) (empty if fixed).
  std::vector<int> body_dof_begin;
  std::vector<int> body_dof_end;
  /// For each body: 1 if b or one of its ancestors is moved by a mimic joint (so a Jacobian of a
  /// frame on b has mimic contributions), else 0; derived from the model at construction.
  std::vector<std::uint8_t> mimic_in_chain;
  /// For each body: true for body j if j is b or one of its ancestors (row b, column j),
  /// derived from the model at construction.
  std::vector<std::vector<bool>> is_ancestor_or_self;

  /// Centre of mass in world (m) and its Jacobian d p_WCm / d v (3 x nv) (after CenterOfMass).
  Eigen::Vector3d p_WCm = Eigen::Vector3d::Zero();
  Eigen::Matrix3Xd J_com;

  /// Centroidal momentum matrix (6 x nv): rows [linear momentum; angular momentum about the CoM],
  /// world axes, kg m/s and kg m^2/s per unit v (after CentroidalMomentumMatrix).
  Matrix6Xd A;
  /// Centroidal momentum h = A(q) v, [linear; angular about CoM], world axes (after
  /// CentroidalMomentumDerivatives).
  Vector6d h = Vector6d::Zero();
  /// d h / d q along the configuration tangent (6 x nv): column i is the derivative of
  /// A(q (+) e_i t) v at t = 0, v held fixed (after CentroidalMomentumDerivatives).
  Matrix6Xd dh_dq;
  /// d H_O / d dof (6 x num_dofs): column i is the derivative of the total spatial momentum
  /// about the world origin, [angular; linear], world axes, when dof i alone moves (v fixed);
  /// for i < nv without mimic joints this is the tangent derivative along coordinate i (after
  /// CentroidalMomentumDerivatives; used by the second-order terms).
  Matrix6Xd dmomentum_origin_dq;

  /// Spatial velocity of each body, world axes, Plücker [angular; linear] about the world origin
  /// (after CentroidalMomentumDerivatives).
  Matrix6Xd V_W;
  /// Centre of mass of each body in world (m) (after CenterOfMass or CentroidalMomentumMatrix).
  Eigen::Matrix3Xd p_WBcm;
  /// Mass (kg) and first mass moment sum m p_WBcm (kg m) of each body's subtree, world axes
  /// (after CenterOfMass or CentroidalMomentumMatrix). A welded root counts as massless.
  Eigen::VectorXd subtree_mass;
  Eigen::Matrix3Xd subtree_first_moment_W;
  /// Spatial momentum [angular about world origin; linear] of each body's subtree, world axes
  /// (after CentroidalMomentumDerivatives).
  Matrix6Xd subtree_momentum_W;

  /// Scratch space for the algorithms (sized at construction).
  Matrix6Xd scratch6;
  /// Per-dof vectors of the second-order algorithms (30 x num_dofs; see second_order.cc).
  Eigen::MatrixXd second_order_workspace;
  /// Spatial inertia of each body about the world origin, world axes (after
  /// CentroidalMomentumMatrix; a welded root is massless).
  std::vector<WorldInertia, Eigen::aligned_allocator<WorldInertia>> body_inertia_W;
  /// Composite inertia of each body's subtree, about the world origin, world axes (after
  /// CentroidalMomentumMatrix).
  std::vector<WorldInertia, Eigen::aligned_allocator<WorldInertia>> subtree_inertia_W;
};

}  // namespace wbp
