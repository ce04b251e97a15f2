#pragma once
/// @file
/// The nonzero structure of one Jacobian or Hessian block, declared once and never changed.

#include <vector>

namespace wbp {

/// Entries (rows[k], cols[k]) of a block, in the order the block writes its values. Rows and
/// columns are local: rows of the constraint, columns within the variable block (ifopt style).
struct SparsityPattern {
  std::vector<int> rows;
  std::vector<int> cols;

  int nnz() const { return static_cast<int>(rows.size()); }
  void Add(int row, int col) {
    rows.push_back(row);
    cols.push_back(col);
  }
  /// A dense num_rows x num_cols block starting at (row0, col0), row-major value order.
  void AddDense(int num_rows, int num_cols, int row0 = 0, int col0 = 0) {
    for (int r = 0; r < num_rows; ++r)
      for (int c = 0; c < num_cols; ++c) Add(row0 + r, col0 + c);
  }
  /// A dense num_rows x num_cols pattern, row-major.
  static SparsityPattern Dense(int num_rows, int num_cols) {
    SparsityPattern pattern;
    pattern.AddDense(num_rows, num_cols);
    return pattern;
  }
  /// The lower triangle (row >= col) of a dense n x n block, row-major: for Hessian diagonals.
  static SparsityPattern LowerTriangle(int n) {
    SparsityPattern pattern;
    for (int r = 0; r < n; ++r)
      for (int c = 0; c <= r; ++c) pattern.Add(r, c);
    return pattern;
  }
};

}  // namespace wbp
