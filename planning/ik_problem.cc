#include "planning/ik_problem.h"

#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "constraints/spec_error.h"
#include "constraints/spec_reader.h"
#include "constraints/time_span.h"
#include "planning/posture_cost.h"

namespace wbp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A problem with `from`'s blocks and shared computations (the same objects), for trial builds.
void CopyBlocksAndSharedComputations(const Problem& from, Problem& to) {
  for (BlockId id = 0; id < from.num_blocks(); ++id) to.AddVariableBlock(from.block(id));
  for (const Problem::SharedBinding& shared : from.shared_computations())
    to.AddSharedComputation(shared.computation, shared.blocks);
}

// The entry's span, or nothing if it has none that can be read (not a map, or a malformed
// span: the registry reports that when it builds the entry). Read once per call.
std::optional<TimeSpan> WellFormedSpan(const YAML::Node& entry, const SpecContext& context) {
  if (!entry.IsMap()) return std::nullopt;
  try {
    return ReadTimeSpan(SpecReader(entry, context));
  } catch (const SpecError&) {
    return std::nullopt;
  }
}

// False only when the entry has a well-formed span (`knots: [a, b]` or `time: [t0, t1]`) that
// excludes the free posture: its terms would involve fixed postures only.
bool SpanIncludes(const YAML::Node& entry, const SpecContext& context, int knot, double time) {
  const std::optional<TimeSpan> span = WellFormedSpan(entry, context);
  return !span || span->Includes(knot, time);
}

// Whether a sample after `knot` of the sequence lies in the entry's span (true for an entry
// without a well-formed span).
bool LaterSampleInSpan(const YAML::Node& entry, const SpecContext& context, int knot,
                       const std::vector<double>& sequence_times) {
  const int samples = static_cast<int>(sequence_times.size());
  if (knot + 1 >= samples) return false;
  const std::optional<TimeSpan> span = WellFormedSpan(entry, context);
  if (!span) return true;
  for (int k = knot + 1; k < samples; ++k) {
    if (span->Includes(k, sequence_times[k])) return true;
  }
  return false;
}

void CheckSize(const Eigen::VectorXd& v, int size, const std::string& what) {
  if (v.size() != size) {
    throw std::invalid_argument("IK problem: " + what + " has size " + std::to_string(v.size()) +
                                ", expected " + std::to_string(size));
  }
  if (!v.allFinite()) throw std::invalid_argument("IK problem: " + what + " is not finite");
}

}  // namespace

void PostureBounds(const Model& model, bool joint_limits, Eigen::VectorXd& lower,
                   Eigen::VectorXd& upper) {
  lower = Eigen::VectorXd::Constant(model.nq, -kInf);
  upper = Eigen::VectorXd::Constant(model.nq, kInf);
  // The floating base's quaternion coefficients stay free: the unit-norm row bounds them. Bounds
  // of [-1, 1] would repeat that, and at the identity orientation w <= 1 is active: IPOPT's
  // barrier then pushes w below 1, which tilts the base, and its bound relaxation lets w pass 1,
  // where the unit-norm row cannot be met (docs/ik.md "Bounds").
  for (const Body& body : model.bodies) {
    if (body.joint_type == JointType::kFloating) continue;
    if (body.idx_q >= 0 && joint_limits) {
      lower[body.idx_q] = body.limits.lower;
      upper[body.idx_q] = body.limits.upper;
    }
  }
}

Eigen::VectorXd IkCost::UniformWeights(const Model& model, double base_position,
                                       double base_orientation, double joint) {
  Eigen::VectorXd w = Eigen::VectorXd::Constant(model.nq, joint);
  if (model.floating_base) {
    w.head<3>().setConstant(base_position);
    w.segment<4>(3).setConstant(base_orientation);
  }
  return w;
}

IkProblem::IkProblem(std::shared_ptr<const Model> model, IkProblemOptions options)
    : model_(std::move(model)), options_(std::move(options)) {
  if (!model_) throw std::invalid_argument("IK problem: null model");
  const Model& m = *model_;
  CheckSize(options_.cost.q_nominal, m.nq, "nominal posture");
  CheckSize(options_.cost.weights, m.nq, "cost weights");
  if (options_.seed.size() == 0) options_.seed = options_.cost.q_nominal;
  CheckSize(options_.seed, m.nq, "seed");
  std::vector<int> quaternions;
  if (m.floating_base) quaternions.push_back(3);

  // Fixed postures are constants: no unit-quaternion row (they are unit already).
  auto add_posture = [&](VariableBlock block, double time, int knot, bool free) {
    if (free) block.unit_quaternions = quaternions;
    const BlockId id = problem_.AddVariableBlock(std::move(block));
    auto kinematics = std::make_shared<PostureKinematics>(model_);
    problem_.AddSharedComputation(kinematics, {id});
    kinematics_.push_back(kinematics);
    Knot entry;
    entry.index = knot;
    entry.time = time;
    entry.blocks["q"] = id;
    entry.fixed = !free;
    postures_.knots.push_back(entry);
    postures_.all_times.push_back(time);
    return id;
  };
  for (const FixedPosture& fixed : options_.fixed) {
    CheckSize(fixed.q, m.nq, "fixed posture " + std::to_string(fixed.knot));
    const std::string name = "q@" + std::to_string(fixed.knot);
    add_posture(VariableBlock::Bounded(name, fixed.q, fixed.q, fixed.q), fixed.time, fixed.knot,
                false);
  }
  num_fixed_ = static_cast<int>(options_.fixed.size());
  Eigen::VectorXd lower, upper;
  PostureBounds(m, options_.joint_limits, lower, upper);
  const std::string name = num_fixed_ == 0 ? "q" : "q@" + std::to_string(options_.knot);
  q_block_ = add_posture(VariableBlock::Bounded(name, lower, upper, options_.seed), options_.time,
                         options_.knot, true);
  problem_.AddCost(std::make_shared<const QuadraticPostureCost>(
                       "posture_cost", options_.cost.q_nominal, options_.cost.weights),
                   {q_block_});
}

void IkProblem::AddConstraints(const ConstraintRegistry& registry, const YAML::Node& entries,
                               const SpecContext& context) {
  if (!entries.IsDefined() || entries.IsNull()) return;
  if (!entries.IsSequence()) {
    throw SpecError(context.file, entries.Mark().line + 1, "constraints",
                    "expected a list of constraint entries");
  }
  // Builds one entry into `target`, deferring it (see IkProblemOptions::sequence_times) if it
  // fails while a later sample of its span is still to come.
  auto build = [&](const YAML::Node& entry, Problem& target) {
    if (!SpanIncludes(entry, context, options_.knot, options_.time)) return;
    const bool later_sample_in_span =
        LaterSampleInSpan(entry, context, options_.knot, options_.sequence_times);
    if (!later_sample_in_span) {
      registry.Build(entry, context, postures_, target);
      return;
    }
    // Build into a throw-away problem first so a failed entry leaves `target` untouched.
    Problem trial;
    CopyBlocksAndSharedComputations(target, trial);
    try {
      registry.Build(entry, context, postures_, trial);
    } catch (const SpecError&) {
      return;  // deferred to a later sample, which reports the error if it persists
    }
    registry.Build(entry, context, postures_, target);
  };
  if (num_fixed_ == 0) {
    for (const YAML::Node& entry : entries) build(entry, problem_);
    return;
  }
  if (pruned_) {
    throw std::logic_error(
        "IkProblem::AddConstraints: called twice on a problem with fixed postures (the first "
        "call removed the unused ones); add every entry in one call");
  }
  pruned_ = true;
  // Build into a scratch problem with the same blocks, then keep the terms that involve the
  // free posture or only auxiliary blocks (a factory's extra variables), and the auxiliary
  // blocks those terms use (renumbered in order).
  Problem scratch;
  CopyBlocksAndSharedComputations(problem_, scratch);
  const int num_postures = problem_.num_blocks();
  for (const YAML::Node& entry : entries) build(entry, scratch);
  auto keep = [&](const std::vector<BlockId>& blocks) {
    bool touches_fixed = false;
    for (BlockId id : blocks) {
      if (id == q_block_) return true;
      touches_fixed = touches_fixed || id < num_postures;
    }
    return !touches_fixed;
  };
  // The problem keeps only the fixed postures that a kept term reads: a sequence's sample k
  // would otherwise carry all k earlier postures as (bounded, constant) variables with their
  // kinematics, and a dense solver (SLSQP) would pay O(k^3) per iteration for them.
  std::vector<bool> used(scratch.num_blocks(), false);
  used[q_block_] = true;
  const auto mark = [&](const std::vector<BlockId>& blocks) {
    if (!keep(blocks)) return;
    for (BlockId id : blocks) used[id] = true;
  };
  for (const Problem::ConstraintBinding& binding : scratch.constraints()) mark(binding.blocks);
  for (const Problem::CostBinding& binding : scratch.costs()) mark(binding.blocks);
  for (const Problem::CostBinding& binding : problem_.costs()) mark(binding.blocks);
  Problem compact;
  std::vector<BlockId> new_id(scratch.num_blocks(), -1);
  for (BlockId id = 0; id < num_postures; ++id) {
    if (used[id]) new_id[id] = compact.AddVariableBlock(problem_.block(id));
  }
  for (const Problem::SharedBinding& shared : problem_.shared_computations()) {
    bool all_used = true;
    for (BlockId id : shared.blocks) all_used = all_used && used[id];
    if (!all_used) continue;
    std::vector<BlockId> blocks;
    for (BlockId id : shared.blocks) blocks.push_back(new_id[id]);
    compact.AddSharedComputation(shared.computation, blocks);
  }
  auto remap = [&](const std::vector<BlockId>& blocks) {
    std::vector<BlockId> out;
    for (BlockId id : blocks) {
      if (new_id[id] < 0) new_id[id] = compact.AddVariableBlock(scratch.block(id));
      out.push_back(new_id[id]);
    }
    return out;
  };
  for (const Problem::CostBinding& binding : problem_.costs()) {
    compact.AddCost(binding.cost, remap(binding.blocks));
  }
  for (const Problem::ConstraintBinding& binding : scratch.constraints()) {
    if (keep(binding.blocks)) compact.AddConstraint(binding.constraint, remap(binding.blocks));
  }
  for (const Problem::CostBinding& binding : scratch.costs()) {
    if (keep(binding.blocks)) compact.AddCost(binding.cost, remap(binding.blocks));
  }
  problem_ = std::move(compact);
  q_block_ = new_id[q_block_];
}

Eigen::VectorXd IkProblem::ExtractPosture(const Eigen::VectorXd& x) const {
  Eigen::VectorXd q = x.segment(problem_.block_offset(q_block_), model_->nq);
  if (model_->floating_base) {
    const double norm = q.segment<4>(3).norm();
    if (norm > 0.0) q.segment<4>(3) /= norm;
  }
  return q;
}

}  // namespace wbp
