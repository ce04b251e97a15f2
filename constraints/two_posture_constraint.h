#pragma once
/// @file
/// Base class of constraints that relate two postures (two q blocks of the same model), e.g.
/// "this frame does not move between knot a and knot b".

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "constraints/posture_kinematics.h"
#include "constraints/tangent_hessian_map.h"
#include "constraints/tangent_jacobian_map.h"
#include "core/kinematics/kinematics_data.h"
#include "core/nlp/constraint_block.h"

namespace wbp {

/// A constraint block bound to two q blocks [q_a, q_b] of one model, reading the shared
/// PostureKinematics of each (its two shared inputs, bound by the problem). Subclasses write g
/// and its tangent Jacobians (rows x nv for each posture); this base converts both to raw q on
/// structures restricted to the given dependencies, like PostureConstraint. Every scratch
/// matrix lives in the per-binding data (CreateData), so one instance may be bound to many
/// pairs; the subclasses' scratch is handed to them as a `Scratch`.
class TwoPostureConstraint : public ConstraintBlock {
 public:
  /// Scratch space for a subclass's derivatives, one per binding (sized for the model): an
  /// nv x nv matrix, three 9 x nv matrices (e.g. the Jacobians of up to three frame vectors per
  /// posture), a 6 x nv frame Jacobian and a 3 x nv point Jacobian.
  struct Scratch {
    Eigen::MatrixXd hessian;                               // nv x nv
    Eigen::MatrixXd vector_jacobian_a, vector_jacobian_b;  // 9 x nv
    Eigen::MatrixXd vector_jacobian_tmp;                   // 9 x nv
    Matrix6Xd frame_jacobian;                              // 6 x nv
    Eigen::Matrix3Xd point_jacobian;                       // 3 x nv
  };

  /// @param dependencies_a / dependencies_b velocity coordinates g depends on at each posture
  /// (empty = all). @throws std::invalid_argument for a null model.
  TwoPostureConstraint(std::string name, std::shared_ptr<const Model> model, int num_rows,
                       std::vector<int> dependencies_a, std::vector<int> dependencies_b);

  int num_rows() const final { return num_rows_; }
  std::vector<int> block_sizes() const final;
  std::vector<SparsityPattern> jacobian_structure() const final;
  std::vector<SharedInput> shared_inputs() const final;
  std::unique_ptr<TermData> CreateData() const final;
  void Evaluate(const TermContext& x, Eigen::Ref<Eigen::VectorXd> g,
                const BlockOutputs* jacobian) const final;
  Eigen::VectorXd lower_bounds() const override { return lower_; }
  Eigen::VectorXd upper_bounds() const override { return upper_; }
  std::string row_name(int row) const override;

  /// True if the subclass provides EvaluateTangentHessian.
  bool has_hessian() const final { return has_tangent_hessian(); }
  /// Pairs (0, 0) and (1, 1): lower triangles of each posture's raw columns; (1, 0): raw
  /// columns of b x raw columns of a.
  std::vector<HessianBlockPattern> hessian_structure() const final;
  /// sum_i lambda_i d2 g_i on raw q_a, q_b (quaternions included), exact: each diagonal block
  /// through TangentHessianMap, the mixed block as G_b' H_ba G_a (no chart curvature there).
  void EvaluateHessian(const TermContext& x, const Eigen::Ref<const Eigen::VectorXd>& lambda,
                       const BlockOutputs& hessian) const final;

  const Model& model() const { return *model_; }

 protected:
  /// Row bounds (default g = 0) and names, as in PostureConstraint.
  void SetRowBounds(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper);
  void SetRowNames(std::vector<std::string> names);

  /// Writes g and, if the Jacobians are non-null, dg/dq_a and dg/dq_b along the tangent
  /// (num_rows x nv each, zeroed by the caller).
  /// `scratch` is this binding's (contents undefined on entry).
  virtual void EvaluateTangent(const PostureKinematics& a, const PostureKinematics& b,
                               Scratch& scratch, Eigen::Ref<Eigen::VectorXd> g,
                               Eigen::MatrixXd* J_a, Eigen::MatrixXd* J_b) const = 0;

  /// True if EvaluateTangentHessian is implemented.
  virtual bool has_tangent_hessian() const { return false; }
  /// Adds the tangent Hessian blocks of lambda . g in the charts q_a (+) delta_a, q_b (+) delta_b
  /// (each nv x nv, zeroed by the caller): H_aa, H_bb (symmetric) and
  /// H_ba(i, j) = d2 / d delta_b,i d delta_a,j.
  virtual void EvaluateTangentHessian(const PostureKinematics& a, const PostureKinematics& b,
                                      Scratch& scratch,
                                      const Eigen::Ref<const Eigen::VectorXd>& lambda,
                                      Eigen::MatrixXd& H_aa, Eigen::MatrixXd& H_bb,
                                      Eigen::MatrixXd& H_ba) const {}

  /// A Scratch sized for the model (CreateData; tests).
  Scratch MakeScratch() const;

 private:
  /// Per-binding workspace: the tangent derivatives of the base and the subclass's Scratch.
  struct Data : TermData {
    Eigen::MatrixXd J_a, J_b;          // num_rows x nv
    Eigen::MatrixXd H_aa, H_bb, H_ba;  // nv x nv
    Eigen::MatrixXd H_ba_G_a;          // nv x nq
    Eigen::MatrixXd H_ba_raw;          // nq x nq
    Eigen::VectorXd g, gradient_a, gradient_b;
    Scratch scratch;
  };

  std::shared_ptr<const Model> model_;
  int num_rows_;
  TangentJacobianMap map_a_;
  TangentJacobianMap map_b_;
  Eigen::VectorXd lower_;
  Eigen::VectorXd upper_;
  std::vector<std::string> row_names_;
  TangentHessianMap hessian_map_a_;
  TangentHessianMap hessian_map_b_;
};

}  // namespace wbp
