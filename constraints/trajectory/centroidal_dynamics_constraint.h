#pragma once
/// @file
/// `centroidal_dynamics`: Newton and Euler rows of one knot (docs/trajectory.md, "Dynamics").

#include <Eigen/Core>
#include <string>
#include <vector>

#include "constraints/constraint_registry.h"
#include "core/nlp/constraint_block.h"

namespace wbp {

/// The 6 centroidal dynamics rows of one knot, divided by the weight W_g = m |g| (N):
///   Newton (rows 0-2, unit g):  (m r'' - sum_j F_j - m g) / W_g
///   Euler  (rows 3-5, unit m):  (L' - sum_j ((c_j - r) x F_j + tau_j)) / W_g
/// world axes, c_j the mean of contact j's points (m), F_j (N) and tau_j (N m, about c_j).
/// Bound to [com (3), com_acceleration (3), angular_momentum_rate (3), then per contact:
/// points (3 m_j), force (3), torque (3, if the contact has one)]. Linear in all blocks but
/// the bilinear Euler term, whose exact Hessian is constant in the multipliers. Immutable.
class CentroidalDynamicsConstraint : public ConstraintBlock {
 public:
  /// One contact's blocks at the knot: its number of points and whether it has a torque.
  struct Contact {
    int num_points = 1;
    bool has_torque = false;
  };
  /// @param mass m (kg), @param gravity_W g (m/s^2, world), both from the model.
  /// @throws std::invalid_argument if m |g| <= 0 or a contact has no points.
  CentroidalDynamicsConstraint(std::string name, double mass, const Eigen::Vector3d& gravity_W,
                               std::vector<Contact> contacts);

  int num_rows() const override { return 6; }
  std::vector<int> block_sizes() const override;
  Eigen::VectorXd lower_bounds() const override { return Eigen::VectorXd::Zero(6); }
  Eigen::VectorXd upper_bounds() const override { return Eigen::VectorXd::Zero(6); }
  /// "<name>[newton_x]" .. "<name>[euler_z]".
  std::string row_name(int row) const override;
  std::vector<SparsityPattern> jacobian_structure() const override;
  void Evaluate(const TermContext& x, Eigen::Ref<Eigen::VectorXd> g,
                const BlockOutputs* jacobian) const override;

  bool has_hessian() const override { return true; }
  /// Pairs (force_j, com) and (force_j, points_j): the cross-product terms.
  std::vector<HessianBlockPattern> hessian_structure() const override;
  void EvaluateHessian(const TermContext& x, const Eigen::Ref<const Eigen::VectorXd>& lambda,
                       const BlockOutputs& hessian) const override;

 private:
  double mass_;
  Eigen::Vector3d gravity_W_;
  double weight_;
  std::vector<Contact> contacts_;
  std::vector<int> points_position_;  // binding position of each contact's points block
};

/// The registry entry of `centroidal_dynamics` (no fields but the span): one block per knot.
ConstraintType CentroidalDynamicsConstraintType();

}  // namespace wbp
