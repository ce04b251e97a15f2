#pragma once
/// @file
/// A block of constraint rows lower <= g(x) <= upper over the variable blocks it is bound to.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "core/nlp/block_views.h"
#include "core/nlp/shared_computation.h"
#include "core/nlp/sparsity_pattern.h"
#include "core/nlp/term_context.h"

namespace wbp {

/// Which block pair a Hessian pattern covers: entries (row in bound block `block_a`, col in
/// bound block `block_b`). Each unordered pair is declared at most once; for a == b only the
/// lower triangle (row >= col) is declared. Indices are binding positions, not BlockIds.
struct HessianBlockPattern {
  int block_a = 0;
  int block_b = 0;
  SparsityPattern pattern;
};

/// A block of constraint rows g(x) with bounds, bound to variable blocks when added to a
/// `Problem` (Drake-style evaluator/binding split: one instance may be bound many times).
/// Structure (sizes, bounds, sparsity, shared inputs) is declared once; evaluation is const,
/// reads its shared inputs and per-binding workspace from the TermContext, writes into the
/// given buffers and must not allocate.
class ConstraintBlock {
 public:
  explicit ConstraintBlock(std::string name) : name_(std::move(name)) {}
  virtual ~ConstraintBlock() = default;

  const std::string& name() const { return name_; }

  /// Number of rows of g.
  virtual int num_rows() const = 0;
  /// Size of each variable block this constraint expects to be bound to, in binding order.
  virtual std::vector<int> block_sizes() const = 0;
  /// Row bounds (size num_rows(); lower == upper for equalities; +-infinity allowed).
  virtual Eigen::VectorXd lower_bounds() const = 0;
  virtual Eigen::VectorXd upper_bounds() const = 0;
  /// Name of row `row` for reports, e.g. "left_foot_position[z]". Default: "<name>[<row>]".
  virtual std::string row_name(int row) const;
  /// Nonzero structure of dg/dx_b for each bound block b (one pattern per bound block; an
  /// empty pattern for a block the rows do not depend on).
  virtual std::vector<SparsityPattern> jacobian_structure() const = 0;

  /// The shared computations this constraint reads, in the order `TermContext::shared` indexes
  /// them. Default: none.
  virtual std::vector<SharedInput> shared_inputs() const { return {}; }
  /// A new workspace for one binding (nullptr: none needed). Called when the constraint is
  /// added to a problem; may allocate.
  virtual std::unique_ptr<TermData> CreateData() const { return nullptr; }

  /// Writes g(x) into `g` (size num_rows()) and, if `jacobian` is non-null, the values of the
  /// declared Jacobian entries, one output per bound block, in declared order.
  virtual void Evaluate(const TermContext& x, Eigen::Ref<Eigen::VectorXd> g,
                        const BlockOutputs* jacobian) const = 0;

  /// True if this block provides the second derivatives of g.
  virtual bool has_hessian() const { return false; }
  /// Structure of sum_i lambda_i d2g_i/dx dx' (see HessianBlockPattern).
  virtual std::vector<HessianBlockPattern> hessian_structure() const { return {}; }
  /// Writes the values of sum_i lambda_i d2g_i/dx dx' for the declared patterns.
  virtual void EvaluateHessian(const TermContext& x,
                               const Eigen::Ref<const Eigen::VectorXd>& lambda,
                               const BlockOutputs& hessian) const {}

 private:
  std::string name_;
};

/// A scalar cost term f(x) over the blocks it is bound to; the problem minimises their sum.
class CostTerm {
 public:
  explicit CostTerm(std::string name) : name_(std::move(name)) {}
  virtual ~CostTerm() = default;

  const std::string& name() const { return name_; }
  /// Size of each variable block this term expects to be bound to, in binding order.
  virtual std::vector<int> block_sizes() const = 0;
  /// As ConstraintBlock::shared_inputs and CreateData.
  virtual std::vector<SharedInput> shared_inputs() const { return {}; }
  virtual std::unique_ptr<TermData> CreateData() const { return nullptr; }

  /// Returns f(x); if `gradient` is non-null writes df/dx_b (dense, size of block b) for each
  /// bound block b.
  virtual double Evaluate(const TermContext& x, const BlockOutputs* gradient) const = 0;

  virtual bool has_hessian() const { return false; }
  virtual std::vector<HessianBlockPattern> hessian_structure() const { return {}; }
  /// Writes sigma * d2f/dx dx' for the declared patterns.
  virtual void EvaluateHessian(const TermContext& x, double sigma,
                               const BlockOutputs& hessian) const {}

 private:
  std::string name_;
};

}  // namespace wbp
