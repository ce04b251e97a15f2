#pragma once
/// @file
/// What a term receives at evaluation (Crocoddyl's model/data split): the values of its bound
/// blocks, the shared computations bound to it (already up to date at x) and its own
/// per-binding workspace. Terms stay immutable; one instance may be bound at every knot.

#include <Eigen/Core>
#include <cassert>

#include "core/nlp/block_views.h"
#include "core/nlp/shared_computation.h"

namespace wbp {

/// Mutable workspace of one binding of a term, created once by the term (`CreateData`) when
/// it is added to a problem and handed to every evaluation of that binding. Sized at creation
/// so evaluation does not allocate.
class TermData {
 public:
  virtual ~TermData() = default;
};

/// The evaluation context of one binding. Reads like the BlockValues it wraps (`x[i]` is the
/// i-th bound block), plus `shared<T>(i)` and `data<D>()`.
class TermContext {
 public:
  TermContext() = default;
  TermContext(BlockValues x, const SharedComputation* const* shared, int num_shared, TermData* data,
              DerivativeLevel level)
      : x_(x), shared_(shared), num_shared_(num_shared), data_(data), level_(level) {}
  /// A context with blocks only (terms that read no shared computation and keep no data).
  explicit TermContext(BlockValues x) : x_(x) {}

  int size() const { return x_.size(); }
  Eigen::Map<const Eigen::VectorXd> operator[](int i) const { return x_[i]; }
  const BlockValues& values() const { return x_; }

  int num_shared() const { return num_shared_; }
  /// The i-th shared input, as declared in the term's shared_inputs(); the problem checked its
  /// type when the term was bound. @pre 0 <= i < num_shared().
  template <typename T>
  const T& shared(int i) const {
    assert(i >= 0 && i < num_shared_);
    return static_cast<const T&>(*shared_[i]);
  }
  /// This binding's workspace, as created by the term's CreateData(). @pre it created one.
  template <typename D>
  D& data() const {
    assert(data_ != nullptr);
    return static_cast<D&>(*data_);
  }
  bool has_data() const { return data_ != nullptr; }
  /// The derivative level the shared inputs were updated to.
  DerivativeLevel level() const { return level_; }

 private:
  BlockValues x_;
  const SharedComputation* const* shared_ = nullptr;
  int num_shared_ = 0;
  TermData* data_ = nullptr;
  DerivativeLevel level_ = DerivativeLevel::kSecond;
};

}  // namespace wbp
