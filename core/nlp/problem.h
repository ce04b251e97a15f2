#pragma once
/// @file
/// A sparse nonlinear program assembled from variable blocks, constraint blocks and cost terms:
///   minimise sum_c f_c(x)  subject to  g_lower <= g(x) <= g_upper,  x_lower <= x <= x_upper.
/// The solver-facing side works on the stacked vector x (blocks in order of addition) with
/// triplet-form Jacobian and lower-triangular Lagrangian Hessian whose structures are fixed
/// once `Finalize` has run. Evaluation never allocates after Finalize.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "core/nlp/constraint_block.h"
#include "core/nlp/shared_computation.h"
#include "core/nlp/variable_block.h"

namespace wbp {

/// Handle of a constraint binding in one Problem (its index in order of addition).
struct ConstraintId {
  int index = -1;
  bool operator==(const ConstraintId& other) const { return index == other.index; }
};
/// Handle of a cost binding in one Problem.
struct CostId {
  int index = -1;
  bool operator==(const CostId& other) const { return index == other.index; }
};
/// Handle of a shared computation in one Problem.
struct SharedId {
  int index = -1;
  bool operator==(const SharedId& other) const { return index == other.index; }
};

/// A sparse NLP built from blocks. Not thread-safe: one Problem per thread (it owns the
/// evaluation buffers and the shared computations' state).
class Problem {
 public:
  Problem();
  ~Problem();
  Problem(Problem&&) noexcept;
  Problem& operator=(Problem&&) noexcept;

  /// Adds a block. @throws std::invalid_argument on a duplicate or empty name, inconsistent
  /// sizes, lower > upper, NaN, or a quaternion offset out of range.
  BlockId AddVariableBlock(VariableBlock block);
  /// The block with this name. @throws std::invalid_argument naming it if absent.
  BlockId GetBlockId(const std::string& name) const;
  const VariableBlock& block(BlockId id) const;
  int num_blocks() const;
  /// Offset of block `id` in the stacked x.
  int block_offset(BlockId id) const;

  /// Adds a shared computation bound to `blocks`. Shared computations are updated lazily: only
  /// when the values of their own blocks changed, or a higher derivative level is needed.
  /// @throws std::invalid_argument if the sizes do not match its block_sizes().
  SharedId AddSharedComputation(std::shared_ptr<SharedComputation> computation,
                                std::vector<BlockId> blocks);

  /// Binds a constraint to blocks and to the shared computations it declares in
  /// shared_inputs(): `shared` lists them in that order; if empty, each input is the one
  /// shared computation of that kind bound to exactly the required blocks. Creates the
  /// binding's workspace (CreateData). @throws std::invalid_argument if the sizes do not match
  /// its block_sizes(), a block is bound twice, bounds are inconsistent, a pattern entry falls
  /// outside its block, or a shared input is missing, ambiguous, of the wrong type or bound to
  /// other blocks than the ones the constraint requires.
  ConstraintId AddConstraint(std::shared_ptr<const ConstraintBlock> constraint,
                             std::vector<BlockId> blocks, std::vector<SharedId> shared = {});
  /// As AddConstraint, for a cost term.
  CostId AddCost(std::shared_ptr<const CostTerm> cost, std::vector<BlockId> blocks,
                 std::vector<SharedId> shared = {});

  // ---- Updates of a built problem: the structure stays, no new Finalize is needed. --------
  /// New row bounds of one constraint binding (sizes num_rows). @throws std::invalid_argument
  /// on a size mismatch, NaN or lower > upper.
  void SetConstraintBounds(ConstraintId id, const Eigen::VectorXd& lower,
                           const Eigen::VectorXd& upper);
  /// New bounds of a variable block (initial values are left as they are).
  void SetVariableBounds(BlockId id, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper);
  /// New initial values of a variable block (must be finite).
  void SetInitialValues(BlockId id, const Eigen::VectorXd& initial);
  /// Typical magnitudes of a variable block's entries (VariableBlock::scale; finite, > 0).
  /// @throws std::invalid_argument on a size mismatch or a value that is not finite and > 0.
  void SetVariableScales(BlockId id, const Eigen::VectorXd& scale);
  /// Replaces the evaluator of a constraint binding by one with the same structure (block
  /// sizes, rows, Jacobian and Hessian patterns, shared inputs): e.g. a new target. Takes the
  /// new evaluator's bounds and creates a new workspace. @throws std::invalid_argument naming
  /// what differs.
  void ReplaceConstraint(ConstraintId id, std::shared_ptr<const ConstraintBlock> constraint);
  /// As ReplaceConstraint, for a cost binding.
  void ReplaceCost(CostId id, std::shared_ptr<const CostTerm> cost);

  /// Fixes the structure and allocates every buffer. Called by the solvers; calling it again
  /// after adding more terms is allowed.
  void Finalize();
  bool finalized() const;

  int num_variables() const;
  int num_constraints() const;
  const Eigen::VectorXd& x_lower() const;
  const Eigen::VectorXd& x_upper() const;
  const Eigen::VectorXd& x_initial() const;
  /// Typical magnitude of every variable (VariableBlock::scale stacked; 1 where unset).
  const Eigen::VectorXd& x_scale() const;
  const Eigen::VectorXd& g_lower() const;
  const Eigen::VectorXd& g_upper() const;
  /// Global x offsets of unit quaternions (w, x, y, z).
  const std::vector<int>& unit_quaternion_offsets() const;
  /// "block[i]" for variable `index` of x; the block's own row name for constraint row `row`.
  std::string variable_name(int index) const;
  std::string constraint_row_name(int row) const;

  /// The constraint blocks as bound, with their shared inputs and first global row.
  struct ConstraintBinding {
    std::shared_ptr<const ConstraintBlock> constraint;
    std::vector<BlockId> blocks;
    std::vector<SharedId> shared;
    int first_row = 0;
  };
  const std::vector<ConstraintBinding>& constraints() const;
  struct CostBinding {
    std::shared_ptr<const CostTerm> cost;
    std::vector<BlockId> blocks;
    std::vector<SharedId> shared;
  };
  const std::vector<CostBinding>& costs() const;
  /// The shared computations as bound.
  struct SharedBinding {
    std::shared_ptr<SharedComputation> computation;
    std::vector<BlockId> blocks;
  };
  const std::vector<SharedBinding>& shared_computations() const;
  /// The constraint and cost bindings that read block `id` (in order of addition).
  const std::vector<ConstraintId>& constraints_of_block(BlockId id) const;
  const std::vector<CostId>& costs_of_block(BlockId id) const;
  /// Number of shared-computation updates run so far (for tests and benchmarks of laziness).
  long long num_shared_updates() const;

  // ---- Evaluation at x (size num_variables()); @pre Finalize() was called. -----------------
  /// Cost; writes the dense gradient (size num_variables()) if `gradient` is non-null (resized
  /// if its size differs, which allocates: pass a correctly sized vector in hot loops).
  double EvaluateCost(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::VectorXd* gradient);
  /// g(x), size num_constraints().
  void EvaluateConstraints(const Eigen::Ref<const Eigen::VectorXd>& x,
                           Eigen::Ref<Eigen::VectorXd> g);
  /// The x of the most recent EvaluateConstraints call, or nullptr before the first one: what
  /// an iteration callback can report on when its backend does not pass the iterate (with
  /// IPOPT, the last trial point evaluated, normally the accepted iterate).
  const Eigen::VectorXd* last_constraint_point() const;
  /// Jacobian triplets: rows/cols fixed after Finalize; values written in that order.
  const std::vector<int>& jacobian_rows() const;
  const std::vector<int>& jacobian_cols() const;
  void EvaluateJacobian(const Eigen::Ref<const Eigen::VectorXd>& x,
                        Eigen::Ref<Eigen::VectorXd> values);
  /// True if every constraint and cost term provides its Hessian.
  bool has_exact_hessian() const;
  /// Lower-triangular (row >= col) Hessian of the Lagrangian, unique triplets.
  const std::vector<int>& hessian_rows() const;
  const std::vector<int>& hessian_cols() const;
  /// values = sigma * sum_c d2f_c + sum_i lambda_i d2g_i, at the structure above.
  void EvaluateHessian(const Eigen::Ref<const Eigen::VectorXd>& x, double sigma,
                       const Eigen::Ref<const Eigen::VectorXd>& lambda,
                       Eigen::Ref<Eigen::VectorXd> values);

  // ---- One term at x (derivative checks, reports); shared inputs updated as needed. --------
  /// g of one constraint binding (size its num_rows) and, if `jacobian` is non-null, its
  /// Jacobian values: the entries jacobian_rows/cols()[constraint_jacobian_start(id) + k],
  /// k < constraint_jacobian_nnz(id).
  void EvaluateConstraintTerm(ConstraintId id, const Eigen::Ref<const Eigen::VectorXd>& x,
                              Eigen::Ref<Eigen::VectorXd> g, Eigen::VectorXd* jacobian);
  int constraint_jacobian_start(ConstraintId id) const;
  int constraint_jacobian_nnz(ConstraintId id) const;
  /// f of one cost binding; if `gradient` is non-null (size num_variables) ADDS its gradient.
  double EvaluateCostTerm(CostId id, const Eigen::Ref<const Eigen::VectorXd>& x,
                          Eigen::VectorXd* gradient);

  /// Evaluates every term on its own at x and describes the first whose value or first
  /// derivatives (or Hessian, if it provides one) are not finite, naming the term, the row and
  /// the variable, e.g. "constraint 'sqrt_domain' row 'sqrt_domain[0]': value is nan".
  /// Returns "" if everything is finite. Allocates: meant for error messages, not hot loops.
  std::string DescribeNonFinite(const Eigen::Ref<const Eigen::VectorXd>& x);

  /// Worst violation of the constraint bounds and variable bounds at x (>= 0; +infinity if a
  /// constraint value or x is NaN).
  double MaxViolation(const Eigen::Ref<const Eigen::VectorXd>& x);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace wbp
