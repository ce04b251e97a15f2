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

/// A constraint block bound to two q blocks [q_a, q_b], each with its own shared
/// PostureKinematics (which the problem updates before evaluation). Subclasses write g and its
/// tangent Jacobians (rows x nv for each posture); this base converts both to raw q on
/// structures restricted to the given dependencies, like PostureConstraint.
class TwoPostureConstraint : public ConstraintBlock {
 public:
  /// @param dependencies_a / dependencies_b velocity coordinates g depends on at each posture
  /// (empty = all). @throws std::invalid_argument for null kinematics or different models.
  TwoPostureConstraint(std::string name, std::shared_ptr<const PostureKinematics> kinematics_a,
                       std::shared_ptr<const PostureKinematics> kinematics_b, int num_rows,
                       std::vector<int> dependencies_a, std::vector<int> dependencies_b);

  int num_rows() const final { return num_rows_; }
  std::vector<int> block_sizes() const final;
  std::vector<SparsityPattern> jacobian_structure() const final;
  void Evaluate(const BlockValues& x, Eigen::Ref<Eigen::VectorXd> g,
                const BlockOutputs* jacobian) const final;
  Eigen::VectorXd lower_bounds() const override { return lower_; }
  Eigen::VectorXd upper_bounds() const override { return upper_; }
  std::string row_name(int row) const override;

  const Model& model() const { return kinematics_a_->model(); }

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
  std::shared_ptr<const PostureKinematics> kinematics_a_;
  std::shared_ptr<const PostureKinematics> kinematics_b_;
  int num_rows_;
  TangentJacobianMap map_a_;
  TangentJacobianMap map_b_;
  Eigen::VectorXd lower_;
  Eigen::VectorXd upper_;
  std::vector<std::string> row_names_;
  mutable Eigen::MatrixXd J_a_;
  mutable Eigen::MatrixXd J_b_;
};

}  // namespace wbp
