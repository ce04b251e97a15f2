#pragma once
/// @file
/// Turns a Hessian in the configuration tangent chart q (+) delta (nv x nv) into the Hessian
/// with respect to the raw coordinates of q (nq x nq, the 4 quaternion coefficients included),
/// on the lower triangle of the raw columns a constraint depends on.

#include <Eigen/Core>
#include <vector>

#include "core/model/model.h"
#include "core/nlp/sparsity_pattern.h"

namespace wbp {

/// For F(q) = f(q (+) delta(q)), with delta(q) the tangent that takes the evaluation point to
/// the raw q (delta = G dq to first order, core/kinematics/configuration.h):
///   d2F/dq2 = G' H G + sum_m (df/d delta_m) d2 delta_m / dq2.
/// The second term is non-zero only on the quaternion block of a floating base: with
/// r the raw quaternion, r_hat = r / |r| and the base rotation delta_w = 2 log(conj(r_hat) r'),
/// it is -(a r_hat' + r_hat a') / |r| with a = G_w' df/d delta_w (G_w: rows of the three base
/// rotation dofs, quaternion columns). The base translation delta_v = R_WB' (p' - p) is linear
/// in the raw coordinates and adds nothing.
class TangentHessianMap {
 public:
  /// @param raw_columns the raw columns the function depends on (ascending; from
  /// TangentJacobianMap::raw_columns()).
  TangentHessianMap(const Model& model, std::vector<int> raw_columns);

  /// Lower triangle (row >= col) of raw_columns x raw_columns, row-major: the order Convert
  /// writes.
  SparsityPattern Pattern() const;
  /// Writes the declared entries of the raw Hessian. `H_tangent` nv x nv (symmetric),
  /// `gradient_tangent` df/d delta (nv), `q` the raw configuration, `G` its tangent map
  /// (nv x nq). Allocation-free and without workspace: each declared entry is computed
  /// directly (the 7 x 7 base block on the stack).
  void Convert(const Eigen::MatrixXd& H_tangent, const Eigen::VectorXd& gradient_tangent,
               const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::MatrixXd& G,
               Eigen::Ref<Eigen::VectorXd> values) const;

 private:
  bool floating_;
  std::vector<int> raw_columns_;
};

}  // namespace wbp
