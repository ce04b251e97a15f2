#pragma once
/// @file
/// Base class of constraints on one posture q that read a shared PostureKinematics.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "constraints/kinematic_input.h"
#include "constraints/posture_kinematics.h"
#include "constraints/second_order_jet.h"
#include "constraints/tangent_hessian_map.h"
#include "constraints/tangent_jacobian_map.h"
#include "core/nlp/constraint_block.h"

namespace wbp {

/// A constraint block bound to one q block (size nq) that reads the shared
/// `PostureKinematics` of that posture (its one shared input: the problem binds the posture
/// kinematics registered on the same q block and updates it before evaluation). The tangent
/// Jacobian and Hessian live in the per-binding workspace. Subclasses compute g and its
/// Jacobian along the configuration tangent (rows x nv, as kinematics Jacobians are); this
/// base turns it into the raw-q Jacobian (J_tangent * G) on a structure restricted to the
/// velocity coordinates the rows depend on. Subclasses that also give the tangent Hessian of
/// lambda . g (EvaluateTangentHessian) get the exact raw-q Lagrangian Hessian from this base
/// (TangentHessianMap: G' H G plus the curvature of the quaternion chart).
/// Rows written as functions of a few kinematic 3-vectors (points, frame-fixed vectors, the
/// CoM: `KinematicInput`) use EvaluateInputRows / AddInputRowsHessian, which give the value,
/// the Jacobian and the Hessian from one templated row function (second_order_jet.h).
/// The kinematic-input scratch of EvaluateInputRows is still a `mutable` member: an instance
/// may be bound at many knots of one problem, but is used by one thread at a time.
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
  /// tests and users evaluating a constraint directly. Allocates a workspace if the subclass
  /// uses one.
  void EvaluateAt(const PostureKinematics& kinematics, Eigen::Ref<Eigen::VectorXd> g) const {
    const std::unique_ptr<TermData> workspace = CreateWorkspace();
    EvaluateTangentIn(kinematics, workspace.get(), g, nullptr);
  }

  /// True if the subclass provides EvaluateTangentHessian.
  bool has_hessian() const final { return has_tangent_hessian(); }
  /// The lower triangle of the raw q columns the rows depend on (one block pair (0, 0)).
  std::vector<HessianBlockPattern> hessian_structure() const final;
  /// sum_i lambda_i d2 g_i / dq dq' on raw q (quaternion coefficients included), exact.
  void EvaluateHessian(const TermContext& x, const Eigen::Ref<const Eigen::VectorXd>& lambda,
                       const BlockOutputs& hessian) const final;

  /// The tangent Hessian sum_i lambda_i d2 g_i / d delta^2 (nv x nv) in the chart
  /// q (+) delta at delta = 0, at the given kinematics (tests; zero if none is provided).
  Eigen::MatrixXd TangentHessian(const PostureKinematics& kinematics,
                                 const Eigen::Ref<const Eigen::VectorXd>& lambda) const;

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
  /// (num_rows x nv; columns outside the declared dependencies are ignored). The shared
  /// kinematics are up to date for the current q.
  /// Subclasses override this one, or, if they need scratch space, CreateWorkspace and
  /// EvaluateTangentIn.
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

  /// True if EvaluateTangentHessian is implemented.
  virtual bool has_tangent_hessian() const { return false; }
  /// Adds sum_i lambda_i d2 g_i / d delta^2 (nv x nv, symmetric) in the tangent chart
  /// q (+) delta at delta = 0 to `H_tangent` (zeroed by the caller).
  virtual void EvaluateTangentHessian(const PostureKinematics& kinematics,
                                      const Eigen::Ref<const Eigen::VectorXd>& lambda,
                                      Eigen::MatrixXd& H_tangent) const {}

  /// Declares the kinematic 3-vectors the rows are functions of (sizes the workspace).
  void SetInputs(std::vector<KinematicInput> inputs);
  const std::vector<KinematicInput>& inputs() const { return inputs_; }

  /// Rows g = rows(y) of the inputs y (kNumInputs = inputs().size() 3-vectors): writes g and,
  /// if J_tangent is non-null, J = (d rows / d y) J_y. `rows(y, out)` is a generic callable
  /// taking `const Vec3<T>* y` and writing num_rows values `T* out`, for T = double and
  /// Jet1<3 kNumInputs>.
  template <int kNumInputs, typename Rows>
  void EvaluateInputRows(const PostureKinematics& kinematics, const Rows& rows,
                         Eigen::Ref<Eigen::VectorXd> g, Eigen::MatrixXd* J_tangent) const;
  /// Adds the tangent Hessian of lambda . rows(y) to H_tangent: the inputs' own Hessians
  /// weighted by d(lambda . rows)/dy plus J_y' d2(lambda . rows)/dy2 J_y (T = Jet2<3 kNumInputs>).
  template <int kNumInputs, typename Rows>
  void AddInputRowsHessian(const PostureKinematics& kinematics, const Rows& rows,
                           const Eigen::Ref<const Eigen::VectorXd>& lambda,
                           Eigen::MatrixXd& H_tangent) const;

  /// Values (3 per input, in input order) and, if `jacobian`, tangent Jacobians (3 per input
  /// x nv) of the inputs, in the base's workspace (valid until the next call).
  void ComputeInputs(const PostureKinematics& kinematics, bool jacobian) const;
  const Eigen::VectorXd& input_values() const { return input_values_; }
  const Eigen::MatrixXd& input_jacobian() const { return input_jacobian_; }
  /// For a scalar function phi(y) of all inputs with gradient `gamma` (size 3 per input) and
  /// Hessian `Gamma` (column-major, that size squared): adds the tangent Hessian of phi(y(q)),
  /// sum_k gamma_k d2 y_k / d delta^2 + J_y' Gamma J_y, to H. @pre ComputeInputs(.., true).
  void AddInputHessians(const PostureKinematics& kinematics, const double* gamma,
                        const double* Gamma, int size, Eigen::MatrixXd& H) const;
  /// Workspace for a subclass that builds gamma (3 per input) and Gamma (square) by hand.
  Eigen::VectorXd& input_gradient_workspace() const { return input_gradient_; }
  Eigen::MatrixXd& input_curvature_workspace() const { return input_curvature_; }

 private:
  /// Per-binding workspace: the tangent derivatives and the subclass's own workspace.
  struct Data : TermData {
    Eigen::MatrixXd J_tangent;         // num_rows x nv
    Eigen::MatrixXd H_tangent;         // nv x nv
    Eigen::VectorXd g_scratch;         // num_rows
    Eigen::VectorXd gradient_tangent;  // nv
    std::unique_ptr<TermData> workspace;
  };

  std::shared_ptr<const Model> model_;
  int num_rows_;
  TangentJacobianMap jacobian_map_;
  TangentHessianMap hessian_map_;
  Eigen::VectorXd lower_;
  Eigen::VectorXd upper_;
  std::vector<std::string> row_names_;
  std::vector<KinematicInput> inputs_;
  // Scratch of the kinematic-input helpers (one place for every subclass).
  mutable Eigen::VectorXd input_values_;     // 3 per input
  mutable Eigen::MatrixXd input_jacobian_;   // 3 per input x nv
  mutable Eigen::MatrixXd row_jacobian_;     // num_rows x 3 per input
  mutable Eigen::MatrixXd input_hessian_;    // nv x nv, one input's weighted Hessian
  mutable Eigen::MatrixXd gamma_jacobian_;   // 3 per input x nv
  mutable Eigen::VectorXd input_gradient_;   // 3 per input
  mutable Eigen::MatrixXd input_curvature_;  // 3 per input, square
  mutable Matrix6Xd J_frame_;                // 6 x nv
  mutable Eigen::Matrix3Xd J_point_;         // 3 x nv
};

template <int kNumInputs, typename Rows>
void PostureConstraint::EvaluateInputRows(const PostureKinematics& kinematics, const Rows& rows,
                                          Eigen::Ref<Eigen::VectorXd> g,
                                          Eigen::MatrixXd* J_tangent) const {
  constexpr int N = 3 * kNumInputs;
  ComputeInputs(kinematics, J_tangent != nullptr);
  if (!J_tangent) {
    Vec3<double> y[kNumInputs];
    for (int k = 0; k < kNumInputs; ++k) {
      y[k] = {input_values_[3 * k], input_values_[3 * k + 1], input_values_[3 * k + 2]};
    }
    double out[16];
    rows(y, out);
    for (int r = 0; r < num_rows_; ++r) g[r] = out[r];
    return;
  }
  using T = Jet1<N>;
  Vec3<T> y[kNumInputs];
  for (int k = 0; k < kNumInputs; ++k) {
    y[k] = {T::Variable(input_values_[3 * k], 3 * k),
            T::Variable(input_values_[3 * k + 1], 3 * k + 1),
            T::Variable(input_values_[3 * k + 2], 3 * k + 2)};
  }
  T out[16];
  rows(y, out);
  for (int r = 0; r < num_rows_; ++r) {
    g[r] = out[r].v;
    row_jacobian_.row(r) = out[r].d.transpose();
  }
  J_tangent->noalias() = row_jacobian_ * input_jacobian_;
}

template <int kNumInputs, typename Rows>
void PostureConstraint::AddInputRowsHessian(const PostureKinematics& kinematics, const Rows& rows,
                                            const Eigen::Ref<const Eigen::VectorXd>& lambda,
                                            Eigen::MatrixXd& H_tangent) const {
  constexpr int N = 3 * kNumInputs;
  using T = Jet2<N>;
  ComputeInputs(kinematics, true);
  Vec3<T> y[kNumInputs];
  for (int k = 0; k < kNumInputs; ++k) {
    y[k] = {T::Variable(input_values_[3 * k], 3 * k),
            T::Variable(input_values_[3 * k + 1], 3 * k + 1),
            T::Variable(input_values_[3 * k + 2], 3 * k + 2)};
  }
  T out[16];
  rows(y, out);
  T weighted(0.0);
  for (int r = 0; r < num_rows_; ++r) weighted = weighted + lambda[r] * out[r];
  AddInputHessians(kinematics, weighted.d.data(), weighted.h.data(), N, H_tangent);
}

}  // namespace wbp
