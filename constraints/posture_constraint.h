#pragma once
/// @file
/// Base class of constraints on one posture q that read a shared PostureKinematics.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "constraints/posture_kinematics.h"
#include "constraints/tangent_jacobian_map.h"
#include "core/nlp/constraint_block.h"

namespace wbp {

/// A constraint block bound to one q block (size nq) whose kinematics come from the shared
/// `PostureKinematics` of that posture (which the problem updates before evaluation; add it
/// with Problem::AddSharedComputation bound to the same q block). Subclasses compute g and its
/// Jacobian along the configuration tangent (rows x nv, as kinematics Jacobians are); this
/// base turns it into the raw-q Jacobian (J_tangent * G) on a structure restricted to the
/// velocity coordinates the rows depend on. An instance is used by one thread at a time.
class PostureConstraint : public ConstraintBlock {
 public:
  /// @param tangent_dependencies velocity coordinates g may depend on; empty = all.
  PostureConstraint(std::string name, std::shared_ptr<const PostureKinematics> kinematics,
                    int num_rows, std::vector<int> tangent_dependencies = {});

  int num_rows() const final { return num_rows_; }
  std::vector<int> block_sizes() const final { return {kinematics_->model().nq}; }
  std::vector<SparsityPattern> jacobian_structure() const final;
  void Evaluate(const BlockValues& x, Eigen::Ref<Eigen::VectorXd> g,
                const BlockOutputs* jacobian) const final;

  /// Row bounds set by SetRowBounds (default: g = 0 on every row).
  Eigen::VectorXd lower_bounds() const override { return lower_; }
  Eigen::VectorXd upper_bounds() const override { return upper_; }
  /// The name set by SetRowNames, or "<name>[<row>]".
  std::string row_name(int row) const override;

  const PostureKinematics& kinematics() const { return *kinematics_; }
  const std::shared_ptr<const PostureKinematics>& kinematics_ptr() const { return kinematics_; }
  const Model& model() const { return kinematics_->model(); }

  /// The velocity coordinates a frame's pose depends on: its body's and all ancestors' dofs.
  static std::vector<int> FrameDependencies(const Model& model, int frame_index);
  /// The model of `kinematics`. @throws std::invalid_argument (naming `owner`) if null.
  static const Model& ModelOf(const std::shared_ptr<const PostureKinematics>& kinematics,
                              const std::string& owner);
  /// @throws std::invalid_argument (naming `owner`) unless 0 <= frame < num_frames, or
  /// frame == -1 (world) when `allow_world`.
  static void CheckFrameIndex(const Model& model, int frame, bool allow_world,
                              const std::string& owner);

 protected:
  /// Sets the bounds of the rows. @throws std::invalid_argument on a size mismatch or
  /// lower > upper.
  void SetRowBounds(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper);
  /// Sets the names of the rows (size num_rows), e.g. "<name>.p_W[x]".
  void SetRowNames(std::vector<std::string> names);

  /// Writes g (num_rows) and, if J_tangent is non-null, dg/dq along the tangent
  /// (num_rows x nv; columns outside the declared dependencies are ignored). The shared
  /// kinematics are up to date for the current q.
  virtual void EvaluateTangent(const PostureKinematics& kinematics, Eigen::Ref<Eigen::VectorXd> g,
                               Eigen::MatrixXd* J_tangent) const = 0;

 private:
  std::shared_ptr<const PostureKinematics> kinematics_;
  int num_rows_;
  TangentJacobianMap jacobian_map_;
  Eigen::VectorXd lower_;
  Eigen::VectorXd upper_;
  std::vector<std::string> row_names_;
  mutable Eigen::MatrixXd J_tangent_;  // workspace, num_rows x nv
};

}  // namespace wbp
