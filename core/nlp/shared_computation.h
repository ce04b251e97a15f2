#pragma once
/// @file
/// Work shared by several terms at one point x (for example the kinematics of one knot,
/// computed once and read by every constraint of that knot), and how a term asks for it.

#include <string>
#include <vector>

#include "core/nlp/block_views.h"

namespace wbp {

/// How much a shared computation must provide: values only (for g(x) and f(x)), first
/// derivatives (Jacobians, gradients) or second derivatives (Hessians). A higher level
/// includes the lower ones.
enum class DerivativeLevel { kValues = 0, kFirst = 1, kSecond = 2 };

/// A computation bound to variable blocks whose results several terms read. The problem calls
/// Update only when the values of its own blocks changed since the last call, or when a
/// higher level is needed at the same values; terms receive it, up to date, at evaluation
/// (Problem binds each term to the computations it declares in `shared_inputs()`).
/// An instance holds the results for one binding (one per knot): it is the data, not a model.
class SharedComputation {
 public:
  virtual ~SharedComputation() = default;
  /// A stable name of the computation's type, e.g. "posture_kinematics"; terms ask by kind.
  virtual std::string kind() const = 0;
  /// Size of each variable block it is bound to, in binding order.
  virtual std::vector<int> block_sizes() const = 0;
  /// Recomputes everything `level` needs at x (the bound blocks' values).
  virtual void Update(const BlockValues& x, DerivativeLevel level) = 0;
};

/// What one shared input of a term must be: a computation of `kind` (checked to be a
/// `SharedType` instance through `is_instance`) bound to exactly the term's blocks at the
/// binding positions `positions`, in that order. Build it with `SharedInput::Of<T>(...)`.
struct SharedInput {
  std::string kind;
  std::vector<int> positions;
  bool (*is_instance)(const SharedComputation*) = nullptr;

  /// An input of type T (T::kKind names its kind) bound to the term's blocks at `positions`.
  template <typename T>
  static SharedInput Of(std::vector<int> positions) {
    SharedInput input;
    input.kind = T::kKind;
    input.positions = std::move(positions);
    input.is_instance = [](const SharedComputation* computation) {
      return dynamic_cast<const T*>(computation) != nullptr;
    };
    return input;
  }
};

}  // namespace wbp
