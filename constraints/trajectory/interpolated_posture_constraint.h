#pragma once
/// @file
/// A posture constraint evaluated between two knots: at the configuration reached from
/// q[k-1] by a fraction alpha of the step k, q_alpha = q[k-1] (+) alpha h[k] v[k] (the backward
/// Euler step of the `integration` rows, docs/trajectory.md, cut at alpha; at alpha = 1 it is
/// q[k] wherever those rows hold). Used for collision clearance between knots
/// (`collision_avoidance_between_knots`, docs/constraints.md).

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "constraints/posture_kinematics.h"
#include "core/model/model.h"
#include "core/nlp/constraint_block.h"

namespace wbp {

/// g(q_alpha(q[k-1], v[k], h[k])) for an inner constraint g bound to one q block that reads
/// that posture's PostureKinematics as its only shared input (every PostureConstraint).
/// Bound to [q[k-1] (nq), v[k] (nv), h[k] (1)]; rows, bounds and units are the inner
/// constraint's. The interpolation is Integrate of core/kinematics/configuration.h: joints
/// q_j + alpha h v_j; floating base p + R_WB v_B alpha h (world), quaternion
/// quat exp(w_B alpha h / 2) (the input quaternion used normalised; q_alpha's is unit).
/// Derivatives: the chain rule through q_alpha in raw coordinates, J = J_g(q_alpha) D and
/// H = D' H_g(q_alpha) D + sum_i (J_g' lambda)_i d2 q_alpha,i (D the raw Jacobian of q_alpha;
/// the base part and its second derivatives by second-order forward differentiation), exact
/// wherever the inner constraint's are (its Hessian is required: has_hessian()). The inner
/// evaluation runs on this binding's own PostureKinematics at q_alpha (one forward kinematics
/// per evaluation).
class InterpolatedPostureConstraint : public ConstraintBlock {
 public:
  /// @throws std::invalid_argument for a null model or inner constraint, an inner constraint
  /// not bound to one block of size nq with one posture_kinematics input, without a Hessian,
  /// alpha outside (0, 1], or a model with joints other than 1-dof and one floating base.
  InterpolatedPostureConstraint(std::string name, std::shared_ptr<const Model> model,
                                std::shared_ptr<const ConstraintBlock> inner, double alpha);

  int num_rows() const override { return inner_->num_rows(); }
  std::vector<int> block_sizes() const override { return {model_->nq, model_->nv, 1}; }
  Eigen::VectorXd lower_bounds() const override { return inner_->lower_bounds(); }
  Eigen::VectorXd upper_bounds() const override { return inner_->upper_bounds(); }
  /// "<name>[<inner row name>]".
  std::string row_name(int row) const override;
  std::vector<SparsityPattern> jacobian_structure() const override;
  std::unique_ptr<TermData> CreateData() const override;
  void Evaluate(const TermContext& x, Eigen::Ref<Eigen::VectorXd> g,
                const BlockOutputs* jacobian) const override;
  bool has_hessian() const override { return true; }
  std::vector<HessianBlockPattern> hessian_structure() const override;
  void EvaluateHessian(const TermContext& x, const Eigen::Ref<const Eigen::VectorXd>& lambda,
                       const BlockOutputs& hessian) const override;

  const ConstraintBlock& inner() const { return *inner_; }
  double alpha() const { return alpha_; }

  /// q_alpha = q (+) alpha h v (raw, unit quaternion) without derivatives (tools, checker).
  static void Interpolate(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& q,
                          const Eigen::Ref<const Eigen::VectorXd>& v, double h, double alpha,
                          Eigen::Ref<Eigen::VectorXd> q_alpha);

 private:
  struct Data;
  /// q_alpha into data.q_alpha; with `level` >= 1 also D (nq x (nq + nv + 1)), with 2 also
  /// the base outputs' second derivatives; then the inner kinematics at q_alpha.
  void Interpolate(const TermContext& x, Data& data, int level) const;
  /// Inner g and its raw Jacobian (dense, num_rows x nq) at q_alpha.
  void EvaluateInner(Data& data, DerivativeLevel level, Eigen::Ref<Eigen::VectorXd> g,
                     bool jacobian) const;

  std::shared_ptr<const Model> model_;
  std::shared_ptr<const ConstraintBlock> inner_;
  double alpha_;
  int base_q_ = -1;  ///< first q coordinate of the floating base (-1: none)
  int base_v_ = -1;
  std::vector<int> joint_q_, joint_v_;  ///< the 1-dof joints' own coordinates
  SparsityPattern inner_jacobian_;
  SparsityPattern inner_hessian_;
};

}  // namespace wbp
