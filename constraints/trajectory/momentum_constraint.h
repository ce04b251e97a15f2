#pragma once
/// @file
/// `momentum`: the centroidal state of a knot is that of its configuration and velocity
/// (docs/trajectory.md, "Dynamics": r = com(q), L = A_ang(q) v).

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "constraints/constraint_registry.h"
#include "core/model/model.h"
#include "core/nlp/constraint_block.h"

namespace wbp {

/// 6 rows of one knot, world axes:
///   rows 0-2 (m):    r - com(q)
///   rows 3-5 (m s):  (L - A_ang(q) v) / W_g, A_ang the angular rows of the centroidal
///                    momentum matrix (about the CoM), W_g = m |g|.
/// Bound to [q (nq), v (nv), com (3), angular_momentum (3)]; reads the PostureKinematics of
/// the q block (CoM, tangent map) and keeps a KinematicsData per binding for the momentum
/// (CentroidalMomentumDerivatives / CentroidalMomentumHessians). Derivatives on raw q
/// (quaternion coefficients included), exact Hessians (q-q and q-v). Immutable.
class MomentumConstraint : public ConstraintBlock {
 public:
  /// @throws std::invalid_argument for a null model, a fixed base or m |g| <= 0.
  MomentumConstraint(std::string name, std::shared_ptr<const Model> model);

  int num_rows() const override { return 6; }
  std::vector<int> block_sizes() const override;
  Eigen::VectorXd lower_bounds() const override { return Eigen::VectorXd::Zero(6); }
  Eigen::VectorXd upper_bounds() const override { return Eigen::VectorXd::Zero(6); }
  /// "<name>[com_x]" .. "<name>[angular_momentum_z]".
  std::string row_name(int row) const override;
  std::vector<SparsityPattern> jacobian_structure() const override;
  std::vector<SharedInput> shared_inputs() const override;
  std::unique_ptr<TermData> CreateData() const override;
  void Evaluate(const TermContext& x, Eigen::Ref<Eigen::VectorXd> g,
                const BlockOutputs* jacobian) const override;

  bool has_hessian() const override { return true; }
  /// Pairs (q, q) lower triangle of all nq raw columns and (v, q) dense nv x nq.
  std::vector<HessianBlockPattern> hessian_structure() const override;
  void EvaluateHessian(const TermContext& x, const Eigen::Ref<const Eigen::VectorXd>& lambda,
                       const BlockOutputs& hessian) const override;

 private:
  struct Data;
  std::shared_ptr<const Model> model_;
  double weight_;
};

/// The registry entry of `momentum` (no fields but the span): one block per knot.
ConstraintType MomentumConstraintType();

}  // namespace wbp
