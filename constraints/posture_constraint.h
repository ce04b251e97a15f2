#pragma once
/// @file
/// Base class of constraints on one posture q that read a shared PostureKinematics.

#include <Eigen/Core>
#include <cassert>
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
/// No evaluation scratch lives in the instance: the base's lives in the per-binding data, a
/// subclass's in its workspace (CreateWorkspace; by default the kinematic-input scratch,
/// `InputScratch`), so one instance may be bound at every knot.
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
  /// Subclasses override this one, or, if they need scratch space (the kinematic-input helpers
  /// do), EvaluateTangentIn and possibly CreateWorkspace.
  virtual void EvaluateTangent(const PostureKinematics& kinematics, Eigen::Ref<Eigen::VectorXd> g,
                               Eigen::MatrixXd* J_tangent) const;

  /// A subclass's per-binding scratch space (sized for the model; may allocate), or nullptr.
  /// Default: an InputScratch sized for the declared inputs (SetInputs), or nullptr if none.
  /// A subclass that needs more derives its workspace from InputScratch and sizes the base
  /// part with SizeInputScratch.
  virtual std::unique_ptr<TermData> CreateWorkspace() const;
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
  /// As EvaluateTangentHessian, with this binding's workspace from CreateWorkspace (or
  /// nullptr). Default: EvaluateTangentHessian(kinematics, lambda, H_tangent).
  virtual void EvaluateTangentHessianIn(const PostureKinematics& kinematics, TermData* workspace,
                                        const Eigen::Ref<const Eigen::VectorXd>& lambda,
                                        Eigen::MatrixXd& H_tangent) const {
    EvaluateTangentHessian(kinematics, lambda, H_tangent);
  }

  /// Scratch of the kinematic-input helpers, one per binding (the default workspace).
  struct InputScratch : TermData {
    Eigen::VectorXd values;          // 3 per input
    Eigen::MatrixXd jacobian;        // 3 per input x nv
    Eigen::MatrixXd row_jacobian;    // num_rows x 3 per input
    Eigen::MatrixXd input_hessian;   // nv x nv, one input's weighted Hessian
    Eigen::MatrixXd gamma_jacobian;  // 3 per input x nv
    Eigen::VectorXd gradient;        // 3 per input: for a subclass's own gamma
    Eigen::MatrixXd curvature;       // 3 per input, square: for a subclass's own Gamma
    Matrix6Xd J_frame;               // 6 x nv
    Eigen::Matrix3Xd J_point;        // 3 x nv
  };
  /// Sizes `scratch` for the declared inputs and the model.
  void SizeInputScratch(InputScratch& scratch) const;
  /// The InputScratch of a workspace made by CreateWorkspace. @pre it is (derived from) one.
  static InputScratch& Inputs(TermData* workspace) {
    assert(workspace != nullptr);
    return static_cast<InputScratch&>(*workspace);
  }

  /// Declares the kinematic 3-vectors the rows are functions of (sizes the workspace).
  void SetInputs(std::vector<KinematicInput> inputs);
  const std::vector<KinematicInput>& inputs() const { return inputs_; }

  /// Rows g = rows(y) of the inputs y (kNumInputs = inputs().size() 3-vectors): writes g and,
  /// if J_tangent is non-null, J = (d rows / d y) J_y. `rows(y, out)` is a generic callable
  /// taking `const Vec3<T>* y` and writing num_rows values `T* out`, for T = double and
  /// Jet1<3 kNumInputs>.
  template <int kNumInputs, typename Rows>
  void EvaluateInputRows(const PostureKinematics& kinematics, InputScratch& scratch,
                         const Rows& rows, Eigen::Ref<Eigen::VectorXd> g,
                         Eigen::MatrixXd* J_tangent) const;
  /// Adds the tangent Hessian of lambda . rows(y) to H_tangent: the inputs' own Hessians
  /// weighted by d(lambda . rows)/dy plus J_y' d2(lambda . rows)/dy2 J_y (T = Jet2<3 kNumInputs>).
  template <int kNumInputs, typename Rows>
  void AddInputRowsHessian(const PostureKinematics& kinematics, InputScratch& scratch,
                           const Rows& rows, const Eigen::Ref<const Eigen::VectorXd>& lambda,
                           Eigen::MatrixXd& H_tangent) const;

  /// Values (3 per input, in input order) and, if `jacobian`, tangent Jacobians (3 per input
  /// x nv) of the inputs, into scratch.values and scratch.jacobian.
  void ComputeInputs(const PostureKinematics& kinematics, InputScratch& scratch,
                     bool jacobian) const;
  /// For a scalar function phi(y) of all inputs with gradient `gamma` (size 3 per input) and
  /// Hessian `Gamma` (column-major, that size squared): adds the tangent Hessian of phi(y(q)),
  /// sum_k gamma_k d2 y_k / d delta^2 + J_y' Gamma J_y, to H.
  /// @pre ComputeInputs(kinematics, scratch, true). gamma / Gamma may be scratch.gradient /
  /// scratch.curvature.
  void AddInputHessians(const PostureKinematics& kinematics, InputScratch& scratch,
                        const double* gamma, const double* Gamma, int size,
                        Eigen::MatrixXd& H) const;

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
};

template <int kNumInputs, typename Rows>
void PostureConstraint::EvaluateInputRows(const PostureKinematics& kinematics,
                                          InputScratch& scratch, const Rows& rows,
                                          Eigen::Ref<Eigen::VectorXd> g,
                                          Eigen::MatrixXd* J_tangent) const {
  constexpr int N = 3 * kNumInputs;
  ComputeInputs(kinematics, scratch, J_tangent != nullptr);
  const Eigen::VectorXd& values = scratch.values;
  if (!J_tangent) {
    Vec3<double> y[kNumInputs];
    for (int k = 0; k < kNumInputs; ++k) {
      y[k] = {values[3 * k], values[3 * k + 1], values[3 * k + 2]};
    }
    double out[16];
    rows(y, out);
    for (int r = 0; r < num_rows_; ++r) g[r] = out[r];
    return;
  }
  using T = Jet1<N>;
  Vec3<T> y[kNumInputs];
  for (int k = 0; k < kNumInputs; ++k) {
    y[k] = {T::Variable(values[3 * k], 3 * k), T::Variable(values[3 * k + 1], 3 * k + 1),
            T::Variable(values[3 * k + 2], 3 * k + 2)};
  }
  T out[16];
  rows(y, out);
  for (int r = 0; r < num_rows_; ++r) {
    g[r] = out[r].v;
    scratch.row_jacobian.row(r) = out[r].d.transpose();
  }
  J_tangent->noalias() = scratch.row_jacobian * scratch.jacobian;
}

template <int kNumInputs, typename Rows>
void PostureConstraint::AddInputRowsHessian(const PostureKinematics& kinematics,
                                            InputScratch& scratch, const Rows& rows,
                                            const Eigen::Ref<const Eigen::VectorXd>& lambda,
                                            Eigen::MatrixXd& H_tangent) const {
  constexpr int N = 3 * kNumInputs;
  using T = Jet2<N>;
  ComputeInputs(kinematics, scratch, true);
  const Eigen::VectorXd& values = scratch.values;
  Vec3<T> y[kNumInputs];
  for (int k = 0; k < kNumInputs; ++k) {
    y[k] = {T::Variable(values[3 * k], 3 * k), T::Variable(values[3 * k + 1], 3 * k + 1),
            T::Variable(values[3 * k + 2], 3 * k + 2)};
  }
  T out[16];
  rows(y, out);
  T weighted(0.0);
  for (int r = 0; r < num_rows_; ++r) weighted = weighted + lambda[r] * out[r];
  AddInputHessians(kinematics, scratch, weighted.d.data(), weighted.h.data(), N, H_tangent);
}

}  // namespace wbp
