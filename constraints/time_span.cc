#include "constraints/time_span.h"

#include <cmath>

namespace wbp {

bool TimeSpan::Includes(int knot, double time) const {
  switch (kind) {
    case Kind::kAll:
      return true;
    case Kind::kKnots:
      return knot >= first && knot <= last;
    case Kind::kTime:
      return time >= first - kTimeTolerance && time <= last + kTimeTolerance;
  }
  return true;
}

TimeSpan ReadTimeSpan(const SpecReader& reader) {
  const YAML::Node knots = reader.node()["knots"];
  const YAML::Node time = reader.node()["time"];
  const bool has_knots = knots.IsDefined() && !knots.IsNull();
  const bool has_time = time.IsDefined() && !time.IsNull();
  if (has_knots && has_time) {
    throw reader.Error(time, "time", "give either 'knots' or 'time', not both");
  }
  TimeSpan span;
  if (!has_knots && !has_time) return span;
  const std::string field = has_knots ? "knots" : "time";
  const YAML::Node pair = has_knots ? knots : time;
  if (!pair.IsSequence() || pair.size() != 2) {
    throw reader.Error(pair, field,
                       has_knots ? "expected [first, last] knot indices (inclusive)"
                                 : "expected [t0, t1] in seconds (inclusive)");
  }
  span.kind = has_knots ? TimeSpan::Kind::kKnots : TimeSpan::Kind::kTime;
  span.first = reader.ReadDouble(pair[0], field + "[0]");
  span.last = reader.ReadDouble(pair[1], field + "[1]");
  if (has_knots && (span.first != std::floor(span.first) || span.last != std::floor(span.last))) {
    throw reader.Error(pair, field, "knot indices must be integers");
  }
  if (span.first > span.last) throw reader.Error(pair, field, "first must not exceed last");
  return span;
}

}  // namespace wbp
