#include "constraints/trajectory/duration_constraint.h"

#include <limits>
#include <stdexcept>

#include "constraints/spec_reader.h"
#include "constraints/trajectory/trajectory_knots.h"

namespace wbp {

DurationConstraint::DurationConstraint(std::string name, int num_steps, double min, double max)
    : ConstraintBlock(std::move(name)), num_steps_(num_steps), min_(min), max_(max) {
  if (num_steps_ < 1) throw std::invalid_argument(this->name() + ": needs at least one step");
  if (!(min_ <= max_)) throw std::invalid_argument(this->name() + ": min exceeds max");
}

std::string DurationConstraint::row_name(int row) const {
  if (row != 0) return ConstraintBlock::row_name(row);
  return name() + "[duration]";
}

std::vector<SparsityPattern> DurationConstraint::jacobian_structure() const {
  std::vector<SparsityPattern> patterns(num_steps_);
  for (SparsityPattern& pattern : patterns) pattern.Add(0, 0);
  return patterns;
}

void DurationConstraint::Evaluate(const TermContext& x, Eigen::Ref<Eigen::VectorXd> g,
                                  const BlockOutputs* jacobian) const {
  double sum = 0.0;
  for (int i = 0; i < num_steps_; ++i) {
    sum += x[i][0];
    if (jacobian) (*jacobian)[i][0] = 1.0;
  }
  g[0] = sum;
}

ConstraintType DurationConstraintType() {
  ConstraintType type;
  type.name = "duration";
  type.summary = "the sum of the span's time steps h lies in [min, max] or equals value (s)";
  type.example_yaml = R"(type: duration
name: duration
min: 0.1
max: 0.5
)";
  type.factory = [](const YAML::Node& node, const SpecContext& context, const KnotSet& knots,
                    Problem& problem) {
    SpecReader reader(node, context);
    constexpr double kInf = std::numeric_limits<double>::infinity();
    double min = -kInf, max = kInf;
    if (reader.Has("value")) {
      if (reader.Has("min") || reader.Has("max")) {
        throw reader.Error("value", "give either value or min / max, not both");
      }
      min = max = reader.RequiredDouble("value");
      if (min < 0.0) throw reader.Error("value", "expected a duration >= 0 s");
    } else {
      if (reader.Has("min")) min = reader.RequiredDouble("min");
      if (reader.Has("max")) max = reader.RequiredDouble("max");
      if (!reader.Has("min") && !reader.Has("max")) {
        throw reader.MissingError("value", "missing: give value, or min and / or max (s)");
      }
      if (min > max) throw reader.Error("min", "min exceeds max");
    }
    reader.Get("value");
    reader.Get("min");
    reader.Get("max");
    reader.CheckNoUnknownFields();
    std::vector<BlockId> steps;
    for (const Knot& knot : knots.knots) {
      if (const std::optional<BlockId> h = knot.Find(trajectory_roles::kH)) steps.push_back(*h);
    }
    if (steps.empty()) {
      throw reader.Error(reader.node(), "type",
                         "type 'duration' needs the trajectory blocks: no knot of its span has "
                         "an 'h' block (the first knot has none)");
    }
    problem.AddConstraint(std::make_shared<DurationConstraint>(
                              reader.entry_name(), static_cast<int>(steps.size()), min, max),
                          steps);
  };
  return type;
}

}  // namespace wbp
