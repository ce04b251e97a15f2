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
#include "core/nlp/variable_block.h"

namespace wbp {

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

  /// Binds a constraint to blocks. @throws std::invalid_argument if the sizes do not match its
  /// block_sizes(), a block is bound twice, bounds are inconsistent, or a pattern entry falls
  /// outside its block.
  void AddConstraint(std::shared_ptr<const ConstraintBlock> constraint,
                     std::vector<BlockId> blocks);
  void AddCost(std::shared_ptr<const CostTerm> cost, std::vector<BlockId> blocks);
  /// Shared computations are updated in order of addition, before the terms are evaluated.
  void AddSharedComputation(std::shared_ptr<SharedComputation> computation,
                            std::vector<BlockId> blocks);

  /// Fixes the structure and allocates every buffer. Called by the solvers; calling it again
  /// after adding more terms is allowed.
  void Finalize();
  bool finalized() const;

  int num_variables() const;
  int num_constraints() const;
  const Eigen::VectorXd& x_lower() const;
  const Eigen::VectorXd& x_upper() const;
  const Eigen::VectorXd& x_initial() const;
  const Eigen::VectorXd& g_lower() const;
  const Eigen::VectorXd& g_upper() const;
  /// Global x offsets of unit quaternions (w, x, y, z).
  const std::vector<int>& unit_quaternion_offsets() const;
  /// "block[i]" for variable `index` of x; the block's own row name for constraint row `row`.
  std::string variable_name(int index) const;
  std::string constraint_row_name(int row) const;

  /// The constraint blocks as bound, with their first global row.
  struct ConstraintBinding {
    std::shared_ptr<const ConstraintBlock> constraint;
    std::vector<BlockId> blocks;
    int first_row = 0;
  };
  const std::vector<ConstraintBinding>& constraints() const;
  struct CostBinding {
    std::shared_ptr<const CostTerm> cost;
    std::vector<BlockId> blocks;
  };
  const std::vector<CostBinding>& costs() const;

  // ---- Evaluation at x (size num_variables()); @pre Finalize() was called. -----------------
  /// Cost; writes the dense gradient (size num_variables()) if `gradient` is non-null (resized
  /// if its size differs, which allocates: pass a correctly sized vector in hot loops).
  double EvaluateCost(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::VectorXd* gradient);
  /// g(x), size num_constraints().
  void EvaluateConstraints(const Eigen::Ref<const Eigen::VectorXd>& x,
                           Eigen::Ref<Eigen::VectorXd> g);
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
