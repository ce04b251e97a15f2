#pragma once
/// @file
/// `quasi_static`: the CoM's ground projection lies in the (shrunk) convex hull of the contact
/// points.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "constraints/constraint_registry.h"
#include "constraints/posture_kinematics.h"
#include "constraints/tangent_hessian_map.h"
#include "constraints/tangent_jacobian_map.h"
#include "core/nlp/constraint_block.h"

namespace wbp {

/// Quasi-static balance with contact points C_i (fixed on frames F_i at p_FC_i, m), their
/// xy centroid c = mean_i p_WC_i,xy and shrink factor s in (0, 1]: the CoM's ground projection
/// is a convex combination of the contact points shrunk toward c,
///   com_xy = c + s sum_i w_i (p_WC_i,xy - c),   sum_i w_i = 1,   w_i >= 0,
/// with the weights w (size N) an auxiliary variable block bounded to [0, 1]. This is smooth
/// (bilinear in w and the kinematics) and equivalent to com_xy in the hull shrunk by s.
/// Rows (all = 0): "<name>.com_xy[x]", "<name>.com_xy[y]", "<name>.sum_weights". Bound to
/// [q (nq), w (N)]. Derivatives: d/dq = J_com,xy - sum_i ((1 - s sum w)/N + s w_i) J_WC_i,xy;
/// d/dw_i = -s (p_WC_i,xy - c) and 1 for the sum row.
class QuasiStaticConstraint : public ConstraintBlock {
 public:
  /// @param contacts (frame index, p_FC) pairs, at least 1.
  QuasiStaticConstraint(std::string name, std::shared_ptr<const Model> model,
                        std::vector<std::pair<int, Eigen::Vector3d>> contacts,
                        double shrink_factor);

  int num_rows() const override { return 3; }
  std::vector<int> block_sizes() const override;
  Eigen::VectorXd lower_bounds() const override { return Eigen::VectorXd::Zero(3); }
  Eigen::VectorXd upper_bounds() const override { return Eigen::VectorXd::Zero(3); }
  std::string row_name(int row) const override;
  std::vector<SparsityPattern> jacobian_structure() const override;
  /// The posture kinematics of the q block (binding position 0).
  std::vector<SharedInput> shared_inputs() const override;
  /// The per-binding workspace (Jacobian and Hessian scratch, sized for the model).
  std::unique_ptr<TermData> CreateData() const override;
  void Evaluate(const TermContext& x, Eigen::Ref<Eigen::VectorXd> g,
                const BlockOutputs* jacobian) const override;

  /// Exact Hessian: with alpha_i = (1 - s sum w) / N + s w_i, lambda . g =
  /// lambda_xy . (com_xy - sum_i alpha_i p_i,xy) + lambda_2 (sum w - 1), so the q-q block is
  /// the CoM Hessian minus the alpha-weighted contact point Hessians (raw q through
  /// TangentHessianMap), the w-q block d/dw_j = lambda_xy . (s/N sum_i J_i - s J_j) (times G),
  /// and the w-w block is zero.
  bool has_hessian() const override { return true; }
  std::vector<HessianBlockPattern> hessian_structure() const override;
  void EvaluateHessian(const TermContext& x, const Eigen::Ref<const Eigen::VectorXd>& lambda,
                       const BlockOutputs& hessian) const override;

  int num_contacts() const { return static_cast<int>(contacts_.size()); }
  /// The weight block to add alongside: [0, 1]^N, starting at 1/N each.
  VariableBlock MakeWeightBlock(const std::string& block_name) const;

 private:
  struct Data : TermData {
    Eigen::Matrix3Xd J_C;            // 3 x nv
    Eigen::MatrixXd J_tangent;       // 2 x nv
    Eigen::Matrix2Xd p_C;            // xy of each contact point
    Eigen::MatrixXd H_tangent;       // nv x nv
    Eigen::MatrixXd H_point;         // nv x nv
    Eigen::VectorXd gradient;        // nv, tangent gradient of lambda . g
    Eigen::MatrixXd lambda_J;        // N x nv: lambda_xy . J_i,xy per contact
    Eigen::RowVectorXd row_raw;      // nq
    Eigen::RowVectorXd mean_row;     // nv
    Eigen::RowVectorXd row_tangent;  // nv
  };

  std::shared_ptr<const Model> model_;
  std::vector<std::pair<int, Eigen::Vector3d>> contacts_;
  double shrink_;
  TangentJacobianMap q_map_;
  TangentHessianMap hessian_map_;
};

/// The registry entry of `quasi_static`. Fields: contacts (list; each a frame name, meaning
/// its origin, or a map {frame: name, points: [[x, y, z], ...] in the frame, m}),
/// shrink_factor (in (0, 1], default 0.9). Adds a weight block "<name>.weights" per posture.
ConstraintType QuasiStaticConstraintType();

}  // namespace wbp
