#pragma once
/// @file
/// Base class of constraints that relate two postures (two q blocks of the same model), e.g.
/// "this frame does not move between knot a and knot b".

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "constraints/posture_kinematics.h"
#include "constraints/tangent_jacobian_map.h"
#include "core/nlp/constraint_block.h"

namespace wbp {

/// A constraint block bound to two q blocks [q_a, q_b] of one model, reading the shared
/// PostureKinematics of each (its two shared inputs, bound by the problem). Subclasses write g
/// and its tangent Jacobians (rows x nv for each posture); this base converts both to raw q on
/// structures restricted to the given dependencies, like PostureConstraint.
class TwoPostureConstraint : public ConstraintBlock {
 public:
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

  const Model& model() const { return *model_; }

 protected:
  /// Row bounds (default g = 0) and names, as in PostureConstraint.
  void SetRowBounds(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper);
  void SetRowNames(std::vector<std::string> names);

  /// Writes g and, if the Jacobians are non-null, dg/dq_a and dg/dq_b along the tangent
  /// (num_rows x nv each, zeroed by the caller).
  virtual void EvaluateTangent(const PostureKinematics& a, const PostureKinematics& b,
                               Eigen::Ref<Eigen::VectorXd> g, Eigen::MatrixXd* J_a,
                               Eigen::MatrixXd* J_b) const = 0;

 private:
  /// Per-binding workspace: the tangent Jacobians (num_rows x nv each).
  struct Data : TermData {
    Eigen::MatrixXd J_a, J_b;
  };

  std::shared_ptr<const Model> model_;
  int num_rows_;
  TangentJacobianMap map_a_;
  TangentJacobianMap map_b_;
  Eigen::VectorXd lower_;
  Eigen::VectorXd upper_;
  std::vector<std::string> row_names_;
};

}  // namespace wbp
