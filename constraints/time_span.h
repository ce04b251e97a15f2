#pragma once
/// @file
/// The optional time span of a spec entry: `knots: [first, last]` (knot indices, inclusive) or
/// `time: [t0, t1]` (seconds, inclusive, with a 1e-9 s tolerance).

#include "constraints/spec_reader.h"

namespace wbp {

/// Which knots a spec entry applies to.
struct TimeSpan {
  enum class Kind { kAll, kKnots, kTime };
  Kind kind = Kind::kAll;
  double first = 0.0;  ///< knot index or seconds
  double last = 0.0;
  /// Tolerance (s) of a `time` span.
  static constexpr double kTimeTolerance = 1e-9;

  /// True if the knot with this index and time (s) is in the span.
  bool Includes(int knot, double time) const;
};

/// Reads the entry's `knots` or `time` field (all knots if neither).
/// @throws SpecError naming the field (both given, not a pair, not integers, first > last).
TimeSpan ReadTimeSpan(const SpecReader& reader);

}  // namespace wbp
