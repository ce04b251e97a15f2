#pragma once
/// @file
/// Allocation-free views through which a term reads its variable blocks and writes its
/// derivative values. The problem builds them once per binding; they only point into buffers.

#include <Eigen/Core>
#include <cassert>

namespace wbp {

/// The values of the variable blocks a term is bound to, in binding order.
class BlockValues {
 public:
  BlockValues() = default;
  BlockValues(const double* x, const int* offsets, const int* sizes, int count)
      : x_(x), offsets_(offsets), sizes_(sizes), count_(count) {}
  int size() const { return count_; }
  Eigen::Map<const Eigen::VectorXd> operator[](int i) const {
    assert(i >= 0 && i < count_);
    return Eigen::Map<const Eigen::VectorXd>(x_ + offsets_[i], sizes_[i]);
  }

 private:
  const double* x_ = nullptr;
  const int* offsets_ = nullptr;
  const int* sizes_ = nullptr;
  int count_ = 0;
};

/// Writable value arrays, one per declared pattern (per bound block for Jacobians and
/// gradients, per declared block pair for Hessians), in the order of that pattern's entries.
class BlockOutputs {
 public:
  BlockOutputs() = default;
  BlockOutputs(double* values, const int* offsets, const int* sizes, int count)
      : values_(values), offsets_(offsets), sizes_(sizes), count_(count) {}
  int size() const { return count_; }
  Eigen::Map<Eigen::VectorXd> operator[](int i) const {
    assert(i >= 0 && i < count_);
    return Eigen::Map<Eigen::VectorXd>(values_ + offsets_[i], sizes_[i]);
  }
  /// The values of pattern i seen as a row-major num_rows x num_cols matrix; valid when the
  /// pattern was declared with SparsityPattern::Dense(num_rows, num_cols).
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> Dense(
      int i, int num_rows, int num_cols) const {
    assert(i >= 0 && i < count_ && sizes_[i] == num_rows * num_cols);
    return {values_ + offsets_[i], num_rows, num_cols};
  }

 private:
  double* values_ = nullptr;
  const int* offsets_ = nullptr;
  const int* sizes_ = nullptr;
  int count_ = 0;
};

}  // namespace wbp
