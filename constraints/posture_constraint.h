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

/// A constraint block bound to one q block (size nq) that reads the shared
/// `PostureKinematics` of that posture (its one shared input: the problem binds the posture
/// kinematics registered on the same q block and updates it before evaluation). Subclasses
/// compute g and its Jacobian along the configuration tangent (rows x nv, as kinematics
/// Jacobians are); this base turns it into the raw-q Jacobian (J_tangent * G) on a structure
/// restricted to the velocity coordinates the rows depend on. The tangent Jacobian lives in
/// the per-binding workspace, so one instance may be bound at every knot.
class PostureConstraint : public ConstraintBlock {
 public:
  /// @param tangent_dependencies velocity coordinates g may depend on; empty = all.
  /// @throws std::invalid_argument for a null model.
  PostureConstraint(std::string name, std::shared_ptr<const Model> model, int num_rows,
                    std::vector<int> tangent_dependencies = {});

  int num_rows() const final { return num_rows_; }
  std::vector<int> block_sizes() const final { return {model_->nq}; }
  std::vector<SparsityPattern> jacobian_structure() const final;
  std::vector<SharedInput> shared_inputs() const final;
  std::unique_ptr<TermData> CreateData() const final;
  void Evaluate(const TermContext& x, Eigen::Ref<Eigen::VectorXd> g,
                const BlockOutputs* jacobian) const final;

  /// g at the posture whose kinematics are given (up to date), without a problem: for tools,
  /// tests and users evaluating a constraint directly.
  /// Allocates a workspace if the subclass uses one.
  void EvaluateAt(const PostureKinematics& kinematics, Eigen::Ref<Eigen::VectorXd> g) const {
    const std::unique_ptr<TermData> workspace = CreateWorkspace();
    EvaluateTangentIn(kinematics, workspace.get(), g, nullptr);
  }

  /// Row bounds set by SetRowBounds (default: g = 0 on every row).
  Eigen::VectorXd lower_bounds() const override { return lower_; }
  Eigen::VectorXd upper_bounds() const override { return upper_; }
  /// The name set by SetRowNames, or "<name>[<row>]".
  std::string row_name(int row) const override;

  const Model& model() const { return *model_; }
  const std::shared_ptr<const Model>& model_ptr() const { return model_; }

  /// The velocity coordinates a frame's pose depends on: its body's and all ancestors' dofs.
  static std::vector<int> FrameDependencies(const Model& model, int frame_index);
  /// *model. @throws std::invalid_argument (naming `owner`) if null.
  static const Model& ModelOf(const std::shared_ptr<const Model>& model, const std::string& owner);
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
  /// (num_rows x nv, zeroed by the caller; columns outside the declared dependencies are
  /// ignored). The shared kinematics are up to date for the current q. Subclasses override
  /// this one, or, if they need scratch space, CreateWorkspace and EvaluateTangentIn.
  virtual void EvaluateTangent(const PostureKinematics& kinematics, Eigen::Ref<Eigen::VectorXd> g,
                               Eigen::MatrixXd* J_tangent) const;

  /// A subclass's per-binding scratch space (sized for the model; may allocate), or nullptr.
  virtual std::unique_ptr<TermData> CreateWorkspace() const { return nullptr; }
  /// As EvaluateTangent, with this binding's workspace from CreateWorkspace (or nullptr).
  /// Default: EvaluateTangent(kinematics, g, J_tangent).
  virtual void EvaluateTangentIn(const PostureKinematics& kinematics, TermData* workspace,
                                 Eigen::Ref<Eigen::VectorXd> g, Eigen::MatrixXd* J_tangent) const {
    EvaluateTangent(kinematics, g, J_tangent);
  }

 private:
  /// Per-binding workspace: the tangent Jacobian (num_rows x nv) and the subclass's own.
  struct Data : TermData {
    Eigen::MatrixXd J_tangent;
    std::unique_ptr<TermData> workspace;
  };

  std::shared_ptr<const Model> model_;
  int num_rows_;
  TangentJacobianMap jacobian_map_;
  Eigen::VectorXd lower_;
  Eigen::VectorXd upper_;
  std::vector<std::string> row_names_;
};

}  // namespace wbp
