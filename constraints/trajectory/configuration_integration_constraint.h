#pragma once
/// @file
/// The configuration rows of `integration`: backward Euler on the configuration manifold
/// between two consecutive knots (docs/trajectory.md, "Integration").

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "core/model/model.h"
#include "core/nlp/constraint_block.h"

namespace wbp {

/// nv rows, zero exactly when q[k] (-) (q[k-1] (+) v[k] h[k]) = 0, each of unit slope there,
/// row i for velocity coordinate i:
///   base rotation (rows 0-2, rad): 2 vec(conj(quat[k]) quat[k-1] exp(w_B h / 2)) (base axes
///     of q[k]; equal to minus the Difference to first order, sign reversed if the two raw
///     quaternions lie in opposite hemispheres);
///   base translation (rows 3-5, m): p[k] - p[k-1] - R_WB[k-1] v_B h (world axes);
///   joints (rad or m): q_j[k] - q_j[k-1] - v_j[k] h.
/// Quaternions enter normalised. Bound to [q[k-1] (nq), q[k] (nq), v[k] (nv), h[k] (1)].
/// Exact Jacobian and Hessian (the base rows by second-order forward differentiation,
/// base_integration_rows.h). Immutable, allocation-free evaluation.
class ConfigurationIntegrationConstraint : public ConstraintBlock {
 public:
  /// @throws std::invalid_argument for a null model or one without a floating base.
  ConfigurationIntegrationConstraint(std::string name, std::shared_ptr<const Model> model);

  int num_rows() const override { return model_->nv; }
  std::vector<int> block_sizes() const override;
  Eigen::VectorXd lower_bounds() const override { return Eigen::VectorXd::Zero(model_->nv); }
  Eigen::VectorXd upper_bounds() const override { return Eigen::VectorXd::Zero(model_->nv); }
  /// "<name>[configuration:<velocity name>]".
  std::string row_name(int row) const override;
  std::vector<SparsityPattern> jacobian_structure() const override;
  void Evaluate(const TermContext& x, Eigen::Ref<Eigen::VectorXd> g,
                const BlockOutputs* jacobian) const override;

  bool has_hessian() const override { return true; }
  std::vector<HessianBlockPattern> hessian_structure() const override;
  void EvaluateHessian(const TermContext& x, const Eigen::Ref<const Eigen::VectorXd>& lambda,
                       const BlockOutputs& hessian) const override;

 private:
  struct Joint {
    int idx_q, idx_v;
  };
  /// One declared Hessian entry: jet inputs (i, j), or i = -1 for a joint's -lambda_j term.
  struct HessianSource {
    int i, j;
  };
  struct HessianPair {
    HessianBlockPattern block;
    std::vector<HessianSource> sources;
  };

  std::shared_ptr<const Model> model_;
  std::vector<Joint> joints_;
  std::vector<HessianPair> hessian_pairs_;
};

}  // namespace wbp
