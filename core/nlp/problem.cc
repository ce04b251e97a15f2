#include "core/nlp/problem.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>
#include <stdexcept>
#include <unordered_map>
#include <utility>

namespace wbp {
namespace {

std::string Quote(const std::string& name) { return "'" + name + "'"; }

/// Per-binding index data, built when a term is added (x offsets) and at Finalize (buffers).
struct BindingData {
  std::vector<int> x_offsets;  // Global offset of each bound block.
  std::vector<int> x_sizes;
  // First-derivative outputs (Jacobian patterns of a constraint, dense gradients of a cost):
  // offsets relative to `first_start`, sizes per bound block.
  std::vector<int> first_offsets;
  std::vector<int> first_sizes;
  int first_start = 0;
  // Hessian patterns: offsets relative to `hessian_start` in the per-term Hessian buffer.
  std::vector<HessianBlockPattern> hessian_patterns;
  std::vector<int> hessian_offsets;
  std::vector<int> hessian_sizes;
  int hessian_start = 0;
  bool has_hessian = false;
  // Cached declarations (queried once, at AddConstraint).
  std::vector<SparsityPattern> jacobian_patterns;
  Eigen::VectorXd lower;
  Eigen::VectorXd upper;
  int num_rows = 0;
  // True if the same evaluator is bound more than once (row names then name the first block).
  bool evaluator_reused = false;
  // Shared inputs (indices into Impl::shared and their pointers, in declared order) and the
  // binding's workspace.
  std::vector<int> shared_index;
  std::vector<const SharedComputation*> shared_pointers;
  std::unique_ptr<TermData> term_data;
};

/// The lazy-update state of one shared computation: the values of its blocks it last saw and
/// the level it reached there (-1: never updated).
struct SharedState {
  Eigen::VectorXd seen;
  int level = -1;
};

BlockValues MakeValues(const double* x, const BindingData& data) {
  return BlockValues(x, data.x_offsets.data(), data.x_sizes.data(),
                     static_cast<int>(data.x_offsets.size()));
}

TermContext MakeContext(const double* x, const BindingData& data, DerivativeLevel level) {
  return TermContext(MakeValues(x, data), data.shared_pointers.data(),
                     static_cast<int>(data.shared_pointers.size()), data.term_data.get(), level);
}

}  // namespace

struct Problem::Impl {
  // Blocks.
  std::vector<VariableBlock> blocks;
  std::vector<int> block_offsets;
  std::unordered_map<std::string, BlockId> block_ids;
  int num_variables = 0;

  // Terms.
  std::vector<ConstraintBinding> constraints;
  std::vector<BindingData> constraint_data;
  std::vector<CostBinding> costs;
  std::vector<BindingData> cost_data;
  std::vector<SharedBinding> shared;
  std::vector<BindingData> shared_data;
  std::vector<SharedState> shared_state;
  long long shared_updates = 0;
  int num_constraints = 0;
  // Bindings reading each block.
  std::vector<std::vector<ConstraintId>> constraints_of_block;
  std::vector<std::vector<CostId>> costs_of_block;

  // Built by Finalize.
  bool finalized = false;
  // The x of the last EvaluateConstraints call (size num_variables after Finalize).
  Eigen::VectorXd last_constraint_point;
  bool has_constraint_point = false;
  Eigen::VectorXd x_lower, x_upper, x_initial, x_scale, g_lower, g_upper;
  std::vector<int> quaternion_offsets;
  std::vector<int> jacobian_rows, jacobian_cols;
  std::vector<int> hessian_rows, hessian_cols;
  std::vector<int> hessian_scatter;  // Term Hessian entry k -> unique triplet index.
  Eigen::VectorXd hessian_term_values;
  Eigen::VectorXd gradient_term_values;
  Eigen::VectorXd g_scratch;
  bool exact_hessian = true;

  void CheckBlockId(BlockId id, const std::string& context) const {
    if (id < 0 || id >= static_cast<int>(blocks.size()))
      throw std::invalid_argument(context + ": block id " + std::to_string(id) +
                                  " does not exist (the problem has " +
                                  std::to_string(blocks.size()) + " blocks)");
  }

  /// Validates the bound blocks of a term against its declared sizes; fills x offsets/sizes.
  void BindBlocks(const std::string& context, const std::vector<int>& expected_sizes,
                  const std::vector<BlockId>& ids, BindingData* data) const {
    if (expected_sizes.size() != ids.size())
      throw std::invalid_argument(context + ": expects " + std::to_string(expected_sizes.size()) +
                                  " blocks (block_sizes()), got " + std::to_string(ids.size()));
    for (size_t i = 0; i < ids.size(); ++i) {
      CheckBlockId(ids[i], context);
      for (size_t j = 0; j < i; ++j)
        if (ids[j] == ids[i])
          throw std::invalid_argument(context + ": block " + Quote(blocks[ids[i]].name) +
                                      " is bound twice (positions " + std::to_string(j) + " and " +
                                      std::to_string(i) + ")");
      const int size = blocks[ids[i]].size();
      if (size != expected_sizes[i])
        throw std::invalid_argument(
            context + ": binding position " + std::to_string(i) + " expects a block of size " +
            std::to_string(expected_sizes[i]) + ", block " + Quote(blocks[ids[i]].name) +
            " has size " + std::to_string(size));
      data->x_offsets.push_back(block_offsets[ids[i]]);
      data->x_sizes.push_back(size);
    }
  }

  /// Checks one pattern: entries inside [0,num_rows) x [0,num_cols), no duplicates.
  static void CheckPattern(const std::string& context, const SparsityPattern& pattern, int num_rows,
                           int num_cols, bool lower_triangle) {
    if (pattern.rows.size() != pattern.cols.size())
      throw std::invalid_argument(context + ": rows and cols have different lengths");
    std::set<std::pair<int, int>> seen;
    for (int k = 0; k < pattern.nnz(); ++k) {
      const int r = pattern.rows[k], c = pattern.cols[k];
      if (r < 0 || r >= num_rows || c < 0 || c >= num_cols)
        throw std::invalid_argument(context + ": entry " + std::to_string(k) + " (" +
                                    std::to_string(r) + ", " + std::to_string(c) +
                                    ") is outside the " + std::to_string(num_rows) + " x " +
                                    std::to_string(num_cols) + " block");
      if (lower_triangle && r < c)
        throw std::invalid_argument(context + ": entry " + std::to_string(k) + " (" +
                                    std::to_string(r) + ", " + std::to_string(c) +
                                    ") of a diagonal Hessian block must have row >= col");
      if (!seen.insert({r, c}).second)
        throw std::invalid_argument(context + ": entry (" + std::to_string(r) + ", " +
                                    std::to_string(c) + ") is declared twice");
    }
  }

  static void CheckHessianPatterns(const std::string& context,
                                   const std::vector<HessianBlockPattern>& patterns,
                                   const std::vector<int>& sizes) {
    const int count = static_cast<int>(sizes.size());
    std::set<std::pair<int, int>> pairs;
    for (size_t p = 0; p < patterns.size(); ++p) {
      const HessianBlockPattern& hp = patterns[p];
      const std::string where = context + " Hessian pattern " + std::to_string(p) + " (blocks " +
                                std::to_string(hp.block_a) + ", " + std::to_string(hp.block_b) +
                                ")";
      if (hp.block_a < 0 || hp.block_a >= count || hp.block_b < 0 || hp.block_b >= count)
        throw std::invalid_argument(where + ": binding position out of range [0, " +
                                    std::to_string(count) + ")");
      const auto key = std::minmax(hp.block_a, hp.block_b);
      if (!pairs.insert({key.first, key.second}).second)
        throw std::invalid_argument(where + ": block pair declared twice");
      CheckPattern(where, hp.pattern, sizes[hp.block_a], sizes[hp.block_b],
                   hp.block_a == hp.block_b);
    }
  }

  /// Brings shared computation `s` up to `level` at x: re-runs it only if the values of its
  /// own blocks changed since it last ran, or it ran at a lower level.
  void UpdateShared(int s, const double* x, DerivativeLevel level) {
    const BindingData& data = shared_data[s];
    SharedState& state = shared_state[s];
    bool same = state.level >= 0;
    for (size_t b = 0, k = 0; same && b < data.x_offsets.size(); ++b)
      for (int i = 0; i < data.x_sizes[b]; ++i, ++k)
        if (!(state.seen[k] == x[data.x_offsets[b] + i])) {
          same = false;
          break;
        }
    if (same && state.level >= static_cast<int>(level)) return;
    if (!same)
      for (size_t b = 0, k = 0; b < data.x_offsets.size(); ++b)
        for (int i = 0; i < data.x_sizes[b]; ++i, ++k) state.seen[k] = x[data.x_offsets[b] + i];
    state.level = static_cast<int>(level);
    ++shared_updates;
    shared[s].computation->Update(MakeValues(x, data), level);
  }
  void UpdateAllShared(const double* x, DerivativeLevel level) {
    for (size_t s = 0; s < shared.size(); ++s) UpdateShared(static_cast<int>(s), x, level);
  }
  void UpdateSharedOf(const BindingData& data, const double* x, DerivativeLevel level) {
    for (int s : data.shared_index) UpdateShared(s, x, level);
  }

  /// Resolves and checks the shared inputs a term declares; fills data->shared_*.
  void BindShared(const std::string& context, const std::vector<SharedInput>& inputs,
                  const std::vector<BlockId>& term_blocks, const std::vector<SharedId>& given,
                  BindingData* data) const {
    if (!given.empty() && given.size() != inputs.size())
      throw std::invalid_argument(context + ": declares " + std::to_string(inputs.size()) +
                                  " shared inputs (shared_inputs()), " +
                                  std::to_string(given.size()) + " given");
    for (size_t i = 0; i < inputs.size(); ++i) {
      const SharedInput& input = inputs[i];
      const std::string where =
          context + " shared input " + std::to_string(i) + " ('" + input.kind + "')";
      std::vector<BlockId> required;
      for (int position : input.positions) {
        if (position < 0 || position >= static_cast<int>(term_blocks.size()))
          throw std::invalid_argument(where + ": binding position " + std::to_string(position) +
                                      " out of range [0, " + std::to_string(term_blocks.size()) +
                                      ")");
        required.push_back(term_blocks[position]);
      }
      auto describe_blocks = [&](const std::vector<BlockId>& ids) {
        std::string names;
        for (size_t k = 0; k < ids.size(); ++k)
          names += (k ? ", " : "") + Quote(blocks[ids[k]].name);
        return "(" + names + ")";
      };
      auto matches = [&](int s) {
        return shared[s].computation->kind() == input.kind &&
               (!input.is_instance || input.is_instance(shared[s].computation.get()));
      };
      int chosen = -1;
      if (!given.empty()) {
        chosen = given[i].index;
        if (chosen < 0 || chosen >= static_cast<int>(shared.size()))
          throw std::invalid_argument(where + ": shared id " + std::to_string(chosen) +
                                      " does not exist (the problem has " +
                                      std::to_string(shared.size()) + ")");
        if (!matches(chosen))
          throw std::invalid_argument(where + ": shared computation " + std::to_string(chosen) +
                                      " is a '" + shared[chosen].computation->kind() +
                                      "', not a '" + input.kind + "'");
        if (shared[chosen].blocks != required)
          throw std::invalid_argument(where + ": shared computation " + std::to_string(chosen) +
                                      " is bound to " + describe_blocks(shared[chosen].blocks) +
                                      ", the term requires it on " + describe_blocks(required));
      } else {
        for (size_t s = 0; s < shared.size(); ++s) {
          if (!matches(static_cast<int>(s)) || shared[s].blocks != required) continue;
          if (chosen >= 0)
            throw std::invalid_argument(where + ": more than one '" + input.kind +
                                        "' is bound to " + describe_blocks(required) +
                                        "; pass the one to use");
          chosen = static_cast<int>(s);
        }
        if (chosen < 0)
          throw std::invalid_argument(where + ": no '" + input.kind + "' is bound to " +
                                      describe_blocks(required) +
                                      "; add one with Problem::AddSharedComputation");
      }
      data->shared_index.push_back(chosen);
      data->shared_pointers.push_back(shared[chosen].computation.get());
    }
  }
  BindingData DeclareConstraint(const std::string& context, const ConstraintBlock& constraint,
                                const std::vector<BlockId>& ids) const;
  BindingData DeclareCost(const std::string& context, const CostTerm& cost,
                          const std::vector<BlockId>& ids) const;
  void CheckConstraintId(ConstraintId id, const std::string& context) const {
    if (id.index < 0 || id.index >= static_cast<int>(constraints.size()))
      throw std::invalid_argument(context + ": constraint id " + std::to_string(id.index) +
                                  " does not exist (the problem has " +
                                  std::to_string(constraints.size()) + " constraints)");
  }
  void CheckCostId(CostId id, const std::string& context) const {
    if (id.index < 0 || id.index >= static_cast<int>(costs.size()))
      throw std::invalid_argument(context + ": cost id " + std::to_string(id.index) +
                                  " does not exist (the problem has " +
                                  std::to_string(costs.size()) + " costs)");
  }

  void CheckReady(const char* function, Eigen::Index x_size) const {
    if (!finalized)
      throw std::logic_error(std::string("Problem::") + function +
                             ": call Finalize() after the last Add* and before evaluating");
    if (x_size != num_variables)
      throw std::invalid_argument(std::string("Problem::") + function + ": x has size " +
                                  std::to_string(x_size) + ", the problem has " +
                                  std::to_string(num_variables) + " variables");
  }
};

Problem::Problem() : impl_(std::make_unique<Impl>()) {}
Problem::~Problem() = default;
Problem::Problem(Problem&&) noexcept = default;
Problem& Problem::operator=(Problem&&) noexcept = default;

BlockId Problem::AddVariableBlock(VariableBlock block) {
  Impl& d = *impl_;
  const std::string context = "variable block " + Quote(block.name);
  if (block.name.empty()) throw std::invalid_argument("variable block: the name is empty");
  if (d.block_ids.count(block.name))
    throw std::invalid_argument(context + ": a block with this name already exists");
  const int n = block.size();
  if (block.lower.size() != n || block.upper.size() != n)
    throw std::invalid_argument(context + ": lower (" + std::to_string(block.lower.size()) +
                                ") and upper (" + std::to_string(block.upper.size()) +
                                ") must have the size of initial (" + std::to_string(n) + ")");
  for (int i = 0; i < n; ++i) {
    const std::string entry = context + " entry " + std::to_string(i);
    if (std::isnan(block.lower[i]) || std::isnan(block.upper[i]))
      throw std::invalid_argument(entry + ": bound is NaN");
    if (!std::isfinite(block.initial[i]))
      throw std::invalid_argument(entry + ": initial value is not finite");
    if (block.lower[i] > block.upper[i])
      throw std::invalid_argument(entry + ": lower bound " + std::to_string(block.lower[i]) +
                                  " > upper bound " + std::to_string(block.upper[i]));
  }
  if (block.scale.size() != 0 && block.scale.size() != n)
    throw std::invalid_argument(context + ": scale (" + std::to_string(block.scale.size()) +
                                ") must be empty or have the size of initial (" +
                                std::to_string(n) + ")");
  for (int i = 0; i < block.scale.size(); ++i) {
    if (!(std::isfinite(block.scale[i]) && block.scale[i] > 0.0))
      throw std::invalid_argument(context + " entry " + std::to_string(i) +
                                  ": scale must be finite and positive");
  }
  std::vector<int> sorted = block.unit_quaternions;
  std::sort(sorted.begin(), sorted.end());
  for (size_t q = 0; q < sorted.size(); ++q) {
    if (sorted[q] < 0 || sorted[q] + 4 > n)
      throw std::invalid_argument(context + ": unit quaternion offset " +
                                  std::to_string(sorted[q]) + " does not leave 4 entries in " +
                                  "a block of size " + std::to_string(n));
    if (q > 0 && sorted[q] < sorted[q - 1] + 4)
      throw std::invalid_argument(context + ": unit quaternions at offsets " +
                                  std::to_string(sorted[q - 1]) + " and " +
                                  std::to_string(sorted[q]) + " overlap");
  }
  const BlockId id = static_cast<BlockId>(d.blocks.size());
  d.block_ids.emplace(block.name, id);
  d.block_offsets.push_back(d.num_variables);
  d.num_variables += n;
  d.blocks.push_back(std::move(block));
  d.constraints_of_block.emplace_back();
  d.costs_of_block.emplace_back();
  d.finalized = false;
  return id;
}

BlockId Problem::GetBlockId(const std::string& name) const {
  const auto it = impl_->block_ids.find(name);
  if (it == impl_->block_ids.end())
    throw std::invalid_argument("Problem: no variable block named " + Quote(name));
  return it->second;
}

const VariableBlock& Problem::block(BlockId id) const {
  impl_->CheckBlockId(id, "Problem::block");
  return impl_->blocks[id];
}

int Problem::num_blocks() const { return static_cast<int>(impl_->blocks.size()); }

int Problem::block_offset(BlockId id) const {
  impl_->CheckBlockId(id, "Problem::block_offset");
  return impl_->block_offsets[id];
}

namespace {

/// Row bounds checks shared by AddConstraint, SetConstraintBounds and ReplaceConstraint.
void CheckRowBounds(const std::string& context, const ConstraintBlock& constraint,
                    const Eigen::VectorXd& lower, const Eigen::VectorXd& upper, int num_rows) {
  if (lower.size() != num_rows || upper.size() != num_rows)
    throw std::invalid_argument(context + ": lower bounds have size " +
                                std::to_string(lower.size()) + " and upper bounds " +
                                std::to_string(upper.size()) + ", num_rows() is " +
                                std::to_string(num_rows));
  for (int r = 0; r < num_rows; ++r) {
    if (std::isnan(lower[r]) || std::isnan(upper[r]))
      throw std::invalid_argument(context + " row " + Quote(constraint.row_name(r)) +
                                  ": bound is NaN");
    if (lower[r] > upper[r])
      throw std::invalid_argument(context + " row " + Quote(constraint.row_name(r)) +
                                  ": lower bound " + std::to_string(lower[r]) + " > upper bound " +
                                  std::to_string(upper[r]));
  }
}

bool SamePattern(const SparsityPattern& a, const SparsityPattern& b) {
  return a.rows == b.rows && a.cols == b.cols;
}

bool SameHessianPatterns(const std::vector<HessianBlockPattern>& a,
                         const std::vector<HessianBlockPattern>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i].block_a != b[i].block_a || a[i].block_b != b[i].block_b ||
        !SamePattern(a[i].pattern, b[i].pattern))
      return false;
  return true;
}

bool SameInputs(const std::vector<SharedInput>& a, const std::vector<SharedInput>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i].kind != b[i].kind || a[i].positions != b[i].positions) return false;
  return true;
}

}  // namespace

BindingData Problem::Impl::DeclareConstraint(const std::string& context,
                                             const ConstraintBlock& constraint,
                                             const std::vector<BlockId>& ids) const {
  BindingData data;
  BindBlocks(context, constraint.block_sizes(), ids, &data);
  data.num_rows = constraint.num_rows();
  if (data.num_rows < 0) throw std::invalid_argument(context + ": num_rows() is negative");
  data.lower = constraint.lower_bounds();
  data.upper = constraint.upper_bounds();
  CheckRowBounds(context, constraint, data.lower, data.upper, data.num_rows);
  data.jacobian_patterns = constraint.jacobian_structure();
  if (data.jacobian_patterns.size() != ids.size())
    throw std::invalid_argument(context + ": jacobian_structure() returned " +
                                std::to_string(data.jacobian_patterns.size()) + " patterns for " +
                                std::to_string(ids.size()) +
                                " bound blocks (one per block expected)");
  for (size_t b = 0; b < ids.size(); ++b)
    CheckPattern(context + " Jacobian pattern for block " + Quote(blocks[ids[b]].name),
                 data.jacobian_patterns[b], data.num_rows, data.x_sizes[b], false);
  data.has_hessian = constraint.has_hessian();
  if (data.has_hessian) {
    data.hessian_patterns = constraint.hessian_structure();
    CheckHessianPatterns(context, data.hessian_patterns, data.x_sizes);
  }
  return data;
}

BindingData Problem::Impl::DeclareCost(const std::string& context, const CostTerm& cost,
                                       const std::vector<BlockId>& ids) const {
  BindingData data;
  BindBlocks(context, cost.block_sizes(), ids, &data);
  data.has_hessian = cost.has_hessian();
  if (data.has_hessian) {
    data.hessian_patterns = cost.hessian_structure();
    CheckHessianPatterns(context, data.hessian_patterns, data.x_sizes);
  }
  return data;
}

ConstraintId Problem::AddConstraint(std::shared_ptr<const ConstraintBlock> constraint,
                                    std::vector<BlockId> blocks, std::vector<SharedId> shared) {
  Impl& d = *impl_;
  if (!constraint) throw std::invalid_argument("Problem::AddConstraint: null constraint");
  const std::string context = "constraint " + Quote(constraint->name());
  BindingData data = d.DeclareConstraint(context, *constraint, blocks);
  d.BindShared(context, constraint->shared_inputs(), blocks, shared, &data);
  data.term_data = constraint->CreateData();
  for (size_t c = 0; c < d.constraints.size(); ++c)
    if (d.constraints[c].constraint == constraint)
      data.evaluator_reused = d.constraint_data[c].evaluator_reused = true;
  const ConstraintId id{static_cast<int>(d.constraints.size())};
  ConstraintBinding binding;
  binding.constraint = std::move(constraint);
  binding.blocks = std::move(blocks);
  for (int s : data.shared_index) binding.shared.push_back(SharedId{s});
  binding.first_row = d.num_constraints;
  for (BlockId b : binding.blocks) d.constraints_of_block[b].push_back(id);
  d.num_constraints += data.num_rows;
  d.constraints.push_back(std::move(binding));
  d.constraint_data.push_back(std::move(data));
  d.finalized = false;
  return id;
}

CostId Problem::AddCost(std::shared_ptr<const CostTerm> cost, std::vector<BlockId> blocks,
                        std::vector<SharedId> shared) {
  Impl& d = *impl_;
  if (!cost) throw std::invalid_argument("Problem::AddCost: null cost term");
  const std::string context = "cost " + Quote(cost->name());
  BindingData data = d.DeclareCost(context, *cost, blocks);
  d.BindShared(context, cost->shared_inputs(), blocks, shared, &data);
  data.term_data = cost->CreateData();
  const CostId id{static_cast<int>(d.costs.size())};
  CostBinding binding;
  binding.cost = std::move(cost);
  binding.blocks = std::move(blocks);
  for (int s : data.shared_index) binding.shared.push_back(SharedId{s});
  for (BlockId b : binding.blocks) d.costs_of_block[b].push_back(id);
  d.costs.push_back(std::move(binding));
  d.cost_data.push_back(std::move(data));
  d.finalized = false;
  return id;
}

SharedId Problem::AddSharedComputation(std::shared_ptr<SharedComputation> computation,
                                       std::vector<BlockId> blocks) {
  Impl& d = *impl_;
  if (!computation)
    throw std::invalid_argument("Problem::AddSharedComputation: null shared computation");
  BindingData data;
  d.BindBlocks(
      "shared computation " + std::to_string(d.shared.size()) + " ('" + computation->kind() + "')",
      computation->block_sizes(), blocks, &data);
  SharedState state;
  int size = 0;
  for (int s : data.x_sizes) size += s;
  state.seen = Eigen::VectorXd::Zero(size);
  const SharedId id{static_cast<int>(d.shared.size())};
  d.shared.push_back({std::move(computation), std::move(blocks)});
  d.shared_data.push_back(std::move(data));
  d.shared_state.push_back(std::move(state));
  d.finalized = false;
  return id;
}

void Problem::SetConstraintBounds(ConstraintId id, const Eigen::VectorXd& lower,
                                  const Eigen::VectorXd& upper) {
  Impl& d = *impl_;
  d.CheckConstraintId(id, "Problem::SetConstraintBounds");
  BindingData& data = d.constraint_data[id.index];
  const ConstraintBinding& binding = d.constraints[id.index];
  CheckRowBounds("constraint " + Quote(binding.constraint->name()), *binding.constraint, lower,
                 upper, data.num_rows);
  data.lower = lower;
  data.upper = upper;
  if (d.finalized) {
    d.g_lower.segment(binding.first_row, data.num_rows) = lower;
    d.g_upper.segment(binding.first_row, data.num_rows) = upper;
  }
}

void Problem::SetVariableBounds(BlockId id, const Eigen::VectorXd& lower,
                                const Eigen::VectorXd& upper) {
  Impl& d = *impl_;
  d.CheckBlockId(id, "Problem::SetVariableBounds");
  VariableBlock& block = d.blocks[id];
  const std::string context = "variable block " + Quote(block.name);
  if (lower.size() != block.size() || upper.size() != block.size())
    throw std::invalid_argument(context + ": bounds must have size " +
                                std::to_string(block.size()));
  for (int i = 0; i < block.size(); ++i) {
    if (std::isnan(lower[i]) || std::isnan(upper[i]))
      throw std::invalid_argument(context + " entry " + std::to_string(i) + ": bound is NaN");
    if (lower[i] > upper[i])
      throw std::invalid_argument(context + " entry " + std::to_string(i) + ": lower bound " +
                                  std::to_string(lower[i]) + " > upper bound " +
                                  std::to_string(upper[i]));
  }
  block.lower = lower;
  block.upper = upper;
  if (d.finalized) {
    d.x_lower.segment(d.block_offsets[id], block.size()) = lower;
    d.x_upper.segment(d.block_offsets[id], block.size()) = upper;
  }
}

void Problem::SetInitialValues(BlockId id, const Eigen::VectorXd& initial) {
  Impl& d = *impl_;
  d.CheckBlockId(id, "Problem::SetInitialValues");
  VariableBlock& block = d.blocks[id];
  if (initial.size() != block.size())
    throw std::invalid_argument("variable block " + Quote(block.name) +
                                ": initial values must have size " + std::to_string(block.size()));
  if (!initial.allFinite())
    throw std::invalid_argument("variable block " + Quote(block.name) +
                                ": initial values must be finite");
  block.initial = initial;
  if (d.finalized) d.x_initial.segment(d.block_offsets[id], block.size()) = initial;
}

void Problem::SetVariableScales(BlockId id, const Eigen::VectorXd& scale) {
  Impl& d = *impl_;
  d.CheckBlockId(id, "Problem::SetVariableScales");
  VariableBlock& block = d.blocks[id];
  if (scale.size() != block.size())
    throw std::invalid_argument("variable block " + Quote(block.name) + ": scales must have size " +
                                std::to_string(block.size()));
  for (int i = 0; i < block.size(); ++i) {
    if (!(std::isfinite(scale[i]) && scale[i] > 0.0))
      throw std::invalid_argument("variable block " + Quote(block.name) + " entry " +
                                  std::to_string(i) + ": scale must be finite and positive");
  }
  block.scale = scale;
  if (d.finalized) d.x_scale.segment(d.block_offsets[id], block.size()) = scale;
}

void Problem::ReplaceConstraint(ConstraintId id,
                                std::shared_ptr<const ConstraintBlock> constraint) {
  Impl& d = *impl_;
  d.CheckConstraintId(id, "Problem::ReplaceConstraint");
  if (!constraint) throw std::invalid_argument("Problem::ReplaceConstraint: null constraint");
  ConstraintBinding& binding = d.constraints[id.index];
  BindingData& data = d.constraint_data[id.index];
  const std::string context = "constraint " + Quote(binding.constraint->name()) + " replaced by " +
                              Quote(constraint->name());
  BindingData fresh = d.DeclareConstraint(context, *constraint, binding.blocks);
  if (fresh.num_rows != data.num_rows)
    throw std::invalid_argument(context + ": has " + std::to_string(fresh.num_rows) +
                                " rows, the binding " + std::to_string(data.num_rows));
  for (size_t b = 0; b < fresh.jacobian_patterns.size(); ++b)
    if (!SamePattern(fresh.jacobian_patterns[b], data.jacobian_patterns[b]))
      throw std::invalid_argument(context + ": Jacobian pattern for block " +
                                  Quote(d.blocks[binding.blocks[b]].name) + " differs");
  if (fresh.has_hessian != data.has_hessian ||
      (fresh.has_hessian && !SameHessianPatterns(fresh.hessian_patterns, data.hessian_patterns)))
    throw std::invalid_argument(context + ": Hessian structure differs");
  if (!SameInputs(constraint->shared_inputs(), binding.constraint->shared_inputs()))
    throw std::invalid_argument(context + ": shared inputs differ");
  data.term_data = constraint->CreateData();
  binding.constraint = std::move(constraint);
  SetConstraintBounds(id, fresh.lower, fresh.upper);
}

void Problem::ReplaceCost(CostId id, std::shared_ptr<const CostTerm> cost) {
  Impl& d = *impl_;
  d.CheckCostId(id, "Problem::ReplaceCost");
  if (!cost) throw std::invalid_argument("Problem::ReplaceCost: null cost term");
  CostBinding& binding = d.costs[id.index];
  BindingData& data = d.cost_data[id.index];
  const std::string context =
      "cost " + Quote(binding.cost->name()) + " replaced by " + Quote(cost->name());
  const BindingData fresh = d.DeclareCost(context, *cost, binding.blocks);
  if (fresh.has_hessian != data.has_hessian ||
      (fresh.has_hessian && !SameHessianPatterns(fresh.hessian_patterns, data.hessian_patterns)))
    throw std::invalid_argument(context + ": Hessian structure differs");
  if (!SameInputs(cost->shared_inputs(), binding.cost->shared_inputs()))
    throw std::invalid_argument(context + ": shared inputs differ");
  data.term_data = cost->CreateData();
  binding.cost = std::move(cost);
}

void Problem::Finalize() {
  Impl& d = *impl_;
  const int n = d.num_variables, m = d.num_constraints;

  // Stacked bounds, initial point and quaternion offsets.
  d.x_lower.resize(n);
  d.x_upper.resize(n);
  d.x_initial.resize(n);
  d.x_scale.resize(n);
  d.quaternion_offsets.clear();
  for (size_t b = 0; b < d.blocks.size(); ++b) {
    const VariableBlock& block = d.blocks[b];
    const int offset = d.block_offsets[b];
    d.x_lower.segment(offset, block.size()) = block.lower;
    d.x_upper.segment(offset, block.size()) = block.upper;
    d.x_initial.segment(offset, block.size()) = block.initial;
    if (block.scale.size() == block.size()) {
      d.x_scale.segment(offset, block.size()) = block.scale;
    } else {
      d.x_scale.segment(offset, block.size()).setOnes();
    }
    std::vector<int> sorted = block.unit_quaternions;
    std::sort(sorted.begin(), sorted.end());
    for (int q : sorted) d.quaternion_offsets.push_back(offset + q);
  }
  d.g_lower.resize(m);
  d.g_upper.resize(m);
  d.g_scratch = Eigen::VectorXd::Zero(m);

  // Jacobian triplets and per-binding value offsets.
  d.jacobian_rows.clear();
  d.jacobian_cols.clear();
  d.exact_hessian = true;
  // Hessian entries of every term, before merging: (global row, global col).
  std::vector<std::pair<int, int>> hessian_entries;
  auto add_hessian = [&](BindingData& data) {
    data.hessian_offsets.clear();
    data.hessian_sizes.clear();
    data.hessian_start = static_cast<int>(hessian_entries.size());
    if (!data.has_hessian) {
      d.exact_hessian = false;
      return;
    }
    int local = 0;
    for (const HessianBlockPattern& hp : data.hessian_patterns) {
      data.hessian_offsets.push_back(local);
      data.hessian_sizes.push_back(hp.pattern.nnz());
      local += hp.pattern.nnz();
      for (int k = 0; k < hp.pattern.nnz(); ++k) {
        int row = data.x_offsets[hp.block_a] + hp.pattern.rows[k];
        int col = data.x_offsets[hp.block_b] + hp.pattern.cols[k];
        if (row < col) std::swap(row, col);
        hessian_entries.emplace_back(row, col);
      }
    }
  };
  for (size_t c = 0; c < d.constraints.size(); ++c) {
    BindingData& data = d.constraint_data[c];
    const int first_row = d.constraints[c].first_row;
    d.g_lower.segment(first_row, data.num_rows) = data.lower;
    d.g_upper.segment(first_row, data.num_rows) = data.upper;
    data.first_start = static_cast<int>(d.jacobian_rows.size());
    data.first_offsets.clear();
    data.first_sizes.clear();
    int local = 0;
    for (size_t b = 0; b < data.jacobian_patterns.size(); ++b) {
      const SparsityPattern& pattern = data.jacobian_patterns[b];
      data.first_offsets.push_back(local);
      data.first_sizes.push_back(pattern.nnz());
      local += pattern.nnz();
      for (int k = 0; k < pattern.nnz(); ++k) {
        d.jacobian_rows.push_back(first_row + pattern.rows[k]);
        d.jacobian_cols.push_back(data.x_offsets[b] + pattern.cols[k]);
      }
    }
    add_hessian(data);
  }
  int gradient_size = 0;
  for (BindingData& data : d.cost_data) {
    data.first_start = gradient_size;
    data.first_offsets.clear();
    data.first_sizes.clear();
    int local = 0;
    for (int size : data.x_sizes) {
      data.first_offsets.push_back(local);
      data.first_sizes.push_back(size);
      local += size;
    }
    gradient_size += local;
    add_hessian(data);
  }
  d.gradient_term_values = Eigen::VectorXd::Zero(gradient_size);

  // Unique lower-triangular Hessian structure (sorted by column, then row) and scatter map.
  std::vector<std::pair<int, int>> unique;  // (col, row) for column-major sorting.
  unique.reserve(hessian_entries.size());
  for (const auto& e : hessian_entries) unique.emplace_back(e.second, e.first);
  std::sort(unique.begin(), unique.end());
  unique.erase(std::unique(unique.begin(), unique.end()), unique.end());
  d.hessian_rows.resize(unique.size());
  d.hessian_cols.resize(unique.size());
  for (size_t u = 0; u < unique.size(); ++u) {
    d.hessian_rows[u] = unique[u].second;
    d.hessian_cols[u] = unique[u].first;
  }
  d.hessian_scatter.resize(hessian_entries.size());
  for (size_t k = 0; k < hessian_entries.size(); ++k) {
    const std::pair<int, int> key(hessian_entries[k].second, hessian_entries[k].first);
    d.hessian_scatter[k] =
        static_cast<int>(std::lower_bound(unique.begin(), unique.end(), key) - unique.begin());
  }
  d.hessian_term_values = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(hessian_entries.size()));

  for (SharedState& state : d.shared_state) state.level = -1;
  d.last_constraint_point = Eigen::VectorXd::Zero(n);
  d.has_constraint_point = false;
  d.finalized = true;
}

bool Problem::finalized() const { return impl_->finalized; }
int Problem::num_variables() const { return impl_->num_variables; }
int Problem::num_constraints() const { return impl_->num_constraints; }
const Eigen::VectorXd& Problem::x_lower() const { return impl_->x_lower; }
const Eigen::VectorXd& Problem::x_upper() const { return impl_->x_upper; }
const Eigen::VectorXd& Problem::x_initial() const { return impl_->x_initial; }
const Eigen::VectorXd& Problem::x_scale() const { return impl_->x_scale; }
const Eigen::VectorXd& Problem::g_lower() const { return impl_->g_lower; }
const Eigen::VectorXd& Problem::g_upper() const { return impl_->g_upper; }
const std::vector<int>& Problem::unit_quaternion_offsets() const {
  return impl_->quaternion_offsets;
}

std::string Problem::variable_name(int index) const {
  const Impl& d = *impl_;
  if (index < 0 || index >= d.num_variables)
    throw std::invalid_argument("Problem::variable_name: index " + std::to_string(index) +
                                " outside [0, " + std::to_string(d.num_variables) + ")");
  const auto it = std::upper_bound(d.block_offsets.begin(), d.block_offsets.end(), index);
  // Skip empty blocks sharing the offset: upper_bound gives the last block starting <= index.
  const int b = static_cast<int>(it - d.block_offsets.begin()) - 1;
  return d.blocks[b].name + "[" + std::to_string(index - d.block_offsets[b]) + "]";
}

std::string Problem::constraint_row_name(int row) const {
  const Impl& d = *impl_;
  if (row < 0 || row >= d.num_constraints)
    throw std::invalid_argument("Problem::constraint_row_name: row " + std::to_string(row) +
                                " outside [0, " + std::to_string(d.num_constraints) + ")");
  // Last binding with first_row <= row and at least one row.
  int lo = 0, hi = static_cast<int>(d.constraints.size()) - 1;
  while (lo < hi) {
    const int mid = (lo + hi + 1) / 2;
    if (d.constraints[mid].first_row <= row)
      lo = mid;
    else
      hi = mid - 1;
  }
  while (d.constraint_data[lo].num_rows == 0 ||
         row >= d.constraints[lo].first_row + d.constraint_data[lo].num_rows)
    --lo;
  const std::string name =
      d.constraints[lo].constraint->row_name(row - d.constraints[lo].first_row);
  if (!d.constraint_data[lo].evaluator_reused || d.constraints[lo].blocks.empty()) return name;
  return name + " @" + d.blocks[d.constraints[lo].blocks[0]].name;
}

const std::vector<Problem::ConstraintBinding>& Problem::constraints() const {
  return impl_->constraints;
}
const std::vector<Problem::CostBinding>& Problem::costs() const { return impl_->costs; }

double Problem::EvaluateCost(const Eigen::Ref<const Eigen::VectorXd>& x,
                             Eigen::VectorXd* gradient) {
  Impl& d = *impl_;
  d.CheckReady("EvaluateCost", x.size());
  const DerivativeLevel level = gradient ? DerivativeLevel::kFirst : DerivativeLevel::kValues;
  d.UpdateAllShared(x.data(), level);
  double cost = 0.0;
  if (gradient) {
    if (gradient->size() != d.num_variables) gradient->resize(d.num_variables);
    gradient->setZero();
    d.gradient_term_values.setZero();
  }
  for (size_t c = 0; c < d.costs.size(); ++c) {
    const BindingData& data = d.cost_data[c];
    const TermContext values = MakeContext(x.data(), data, level);
    if (!gradient) {
      cost += d.costs[c].cost->Evaluate(values, nullptr);
      continue;
    }
    const BlockOutputs outputs(d.gradient_term_values.data() + data.first_start,
                               data.first_offsets.data(), data.first_sizes.data(),
                               static_cast<int>(data.first_offsets.size()));
    cost += d.costs[c].cost->Evaluate(values, &outputs);
    for (size_t b = 0; b < data.x_offsets.size(); ++b)
      gradient->segment(data.x_offsets[b], data.x_sizes[b]) +=
          d.gradient_term_values.segment(data.first_start + data.first_offsets[b], data.x_sizes[b]);
  }
  return cost;
}

void Problem::EvaluateConstraints(const Eigen::Ref<const Eigen::VectorXd>& x,
                                  Eigen::Ref<Eigen::VectorXd> g) {
  Impl& d = *impl_;
  d.CheckReady("EvaluateConstraints", x.size());
  if (g.size() != d.num_constraints)
    throw std::invalid_argument("Problem::EvaluateConstraints: g has size " +
                                std::to_string(g.size()) + ", expected " +
                                std::to_string(d.num_constraints));
  d.UpdateAllShared(x.data(), DerivativeLevel::kValues);
  if (x.data() != d.last_constraint_point.data()) d.last_constraint_point = x;
  d.has_constraint_point = true;
  for (size_t c = 0; c < d.constraints.size(); ++c) {
    const BindingData& data = d.constraint_data[c];
    d.constraints[c].constraint->Evaluate(MakeContext(x.data(), data, DerivativeLevel::kValues),
                                          g.segment(d.constraints[c].first_row, data.num_rows),
                                          nullptr);
  }
}

const std::vector<int>& Problem::jacobian_rows() const { return impl_->jacobian_rows; }
const std::vector<int>& Problem::jacobian_cols() const { return impl_->jacobian_cols; }

const Eigen::VectorXd* Problem::last_constraint_point() const {
  return impl_->has_constraint_point ? &impl_->last_constraint_point : nullptr;
}

void Problem::EvaluateJacobian(const Eigen::Ref<const Eigen::VectorXd>& x,
                               Eigen::Ref<Eigen::VectorXd> values) {
  Impl& d = *impl_;
  d.CheckReady("EvaluateJacobian", x.size());
  if (values.size() != static_cast<Eigen::Index>(d.jacobian_rows.size()))
    throw std::invalid_argument("Problem::EvaluateJacobian: values has size " +
                                std::to_string(values.size()) + ", expected " +
                                std::to_string(d.jacobian_rows.size()));
  d.UpdateAllShared(x.data(), DerivativeLevel::kFirst);
  values.setZero();
  for (size_t c = 0; c < d.constraints.size(); ++c) {
    const BindingData& data = d.constraint_data[c];
    const BlockOutputs outputs(values.data() + data.first_start, data.first_offsets.data(),
                               data.first_sizes.data(),
                               static_cast<int>(data.first_offsets.size()));
    d.constraints[c].constraint->Evaluate(
        MakeContext(x.data(), data, DerivativeLevel::kFirst),
        d.g_scratch.segment(d.constraints[c].first_row, data.num_rows), &outputs);
  }
}

const std::vector<Problem::SharedBinding>& Problem::shared_computations() const {
  return impl_->shared;
}

const std::vector<ConstraintId>& Problem::constraints_of_block(BlockId id) const {
  impl_->CheckBlockId(id, "Problem::constraints_of_block");
  return impl_->constraints_of_block[id];
}

const std::vector<CostId>& Problem::costs_of_block(BlockId id) const {
  impl_->CheckBlockId(id, "Problem::costs_of_block");
  return impl_->costs_of_block[id];
}

long long Problem::num_shared_updates() const { return impl_->shared_updates; }

int Problem::constraint_jacobian_start(ConstraintId id) const {
  impl_->CheckConstraintId(id, "Problem::constraint_jacobian_start");
  return impl_->constraint_data[id.index].first_start;
}

int Problem::constraint_jacobian_nnz(ConstraintId id) const {
  impl_->CheckConstraintId(id, "Problem::constraint_jacobian_nnz");
  int nnz = 0;
  for (int size : impl_->constraint_data[id.index].first_sizes) nnz += size;
  return nnz;
}

void Problem::EvaluateConstraintTerm(ConstraintId id, const Eigen::Ref<const Eigen::VectorXd>& x,
                                     Eigen::Ref<Eigen::VectorXd> g, Eigen::VectorXd* jacobian) {
  Impl& d = *impl_;
  d.CheckReady("EvaluateConstraintTerm", x.size());
  d.CheckConstraintId(id, "Problem::EvaluateConstraintTerm");
  const BindingData& data = d.constraint_data[id.index];
  if (g.size() != data.num_rows)
    throw std::invalid_argument("Problem::EvaluateConstraintTerm: g has size " +
                                std::to_string(g.size()) + ", the constraint has " +
                                std::to_string(data.num_rows) + " rows");
  const DerivativeLevel level = jacobian ? DerivativeLevel::kFirst : DerivativeLevel::kValues;
  d.UpdateSharedOf(data, x.data(), level);
  const ConstraintBlock& constraint = *d.constraints[id.index].constraint;
  if (!jacobian) {
    constraint.Evaluate(MakeContext(x.data(), data, level), g, nullptr);
    return;
  }
  const int nnz = constraint_jacobian_nnz(id);
  if (jacobian->size() != nnz) jacobian->resize(nnz);
  jacobian->setZero();
  const BlockOutputs outputs(jacobian->data(), data.first_offsets.data(), data.first_sizes.data(),
                             static_cast<int>(data.first_offsets.size()));
  constraint.Evaluate(MakeContext(x.data(), data, level), g, &outputs);
}

double Problem::EvaluateCostTerm(CostId id, const Eigen::Ref<const Eigen::VectorXd>& x,
                                 Eigen::VectorXd* gradient) {
  Impl& d = *impl_;
  d.CheckReady("EvaluateCostTerm", x.size());
  d.CheckCostId(id, "Problem::EvaluateCostTerm");
  const BindingData& data = d.cost_data[id.index];
  const DerivativeLevel level = gradient ? DerivativeLevel::kFirst : DerivativeLevel::kValues;
  d.UpdateSharedOf(data, x.data(), level);
  const CostTerm& cost = *d.costs[id.index].cost;
  if (!gradient) return cost.Evaluate(MakeContext(x.data(), data, level), nullptr);
  if (gradient->size() != d.num_variables)
    throw std::invalid_argument("Problem::EvaluateCostTerm: gradient has size " +
                                std::to_string(gradient->size()) + ", expected " +
                                std::to_string(d.num_variables));
  const BlockOutputs outputs(d.gradient_term_values.data() + data.first_start,
                             data.first_offsets.data(), data.first_sizes.data(),
                             static_cast<int>(data.first_offsets.size()));
  for (size_t b = 0; b < data.x_offsets.size(); ++b) outputs[static_cast<int>(b)].setZero();
  const double value = cost.Evaluate(MakeContext(x.data(), data, level), &outputs);
  for (size_t b = 0; b < data.x_offsets.size(); ++b)
    gradient->segment(data.x_offsets[b], data.x_sizes[b]) += outputs[static_cast<int>(b)];
  return value;
}

bool Problem::has_exact_hessian() const { return impl_->exact_hessian; }
const std::vector<int>& Problem::hessian_rows() const { return impl_->hessian_rows; }
const std::vector<int>& Problem::hessian_cols() const { return impl_->hessian_cols; }

void Problem::EvaluateHessian(const Eigen::Ref<const Eigen::VectorXd>& x, double sigma,
                              const Eigen::Ref<const Eigen::VectorXd>& lambda,
                              Eigen::Ref<Eigen::VectorXd> values) {
  Impl& d = *impl_;
  d.CheckReady("EvaluateHessian", x.size());
  if (lambda.size() != d.num_constraints)
    throw std::invalid_argument("Problem::EvaluateHessian: lambda has size " +
                                std::to_string(lambda.size()) + ", expected " +
                                std::to_string(d.num_constraints));
  if (values.size() != static_cast<Eigen::Index>(d.hessian_rows.size()))
    throw std::invalid_argument("Problem::EvaluateHessian: values has size " +
                                std::to_string(values.size()) + ", expected " +
                                std::to_string(d.hessian_rows.size()));
  d.UpdateAllShared(x.data(), DerivativeLevel::kSecond);
  d.hessian_term_values.setZero();
  for (size_t c = 0; c < d.constraints.size(); ++c) {
    const BindingData& data = d.constraint_data[c];
    if (!data.has_hessian) continue;
    const BlockOutputs outputs(d.hessian_term_values.data() + data.hessian_start,
                               data.hessian_offsets.data(), data.hessian_sizes.data(),
                               static_cast<int>(data.hessian_offsets.size()));
    d.constraints[c].constraint->EvaluateHessian(
        MakeContext(x.data(), data, DerivativeLevel::kSecond),
        lambda.segment(d.constraints[c].first_row, data.num_rows), outputs);
  }
  for (size_t c = 0; c < d.costs.size(); ++c) {
    const BindingData& data = d.cost_data[c];
    if (!data.has_hessian) continue;
    const BlockOutputs outputs(d.hessian_term_values.data() + data.hessian_start,
                               data.hessian_offsets.data(), data.hessian_sizes.data(),
                               static_cast<int>(data.hessian_offsets.size()));
    d.costs[c].cost->EvaluateHessian(MakeContext(x.data(), data, DerivativeLevel::kSecond), sigma,
                                     outputs);
  }
  values.setZero();
  for (size_t k = 0; k < d.hessian_scatter.size(); ++k)
    values[d.hessian_scatter[k]] += d.hessian_term_values[static_cast<Eigen::Index>(k)];
}

double Problem::MaxViolation(const Eigen::Ref<const Eigen::VectorXd>& x) {
  Impl& d = *impl_;
  d.CheckReady("MaxViolation", x.size());
  EvaluateConstraints(x, d.g_scratch);
  double worst = 0.0;
  auto accumulate = [&worst](double value, double lower, double upper) {
    if (std::isnan(value)) {
      worst = std::numeric_limits<double>::infinity();
      return;
    }
    worst = std::max(worst, std::max(lower - value, value - upper));
  };
  for (int r = 0; r < d.num_constraints; ++r)
    accumulate(d.g_scratch[r], d.g_lower[r], d.g_upper[r]);
  for (int i = 0; i < d.num_variables; ++i) accumulate(x[i], d.x_lower[i], d.x_upper[i]);
  return worst;
}

}  // namespace wbp

namespace wbp {

std::string Problem::DescribeNonFinite(const Eigen::Ref<const Eigen::VectorXd>& x) {
  Impl& d = *impl_;
  d.CheckReady("DescribeNonFinite", x.size());
  for (int i = 0; i < d.num_variables; ++i)
    if (!std::isfinite(x[i]))
      return "variable " + Quote(variable_name(i)) + " is " + std::to_string(x[i]);
  d.UpdateAllShared(x.data(), DerivativeLevel::kSecond);
  auto describe = [](double value) { return std::isnan(value) ? "nan" : "infinite"; };
  for (size_t c = 0; c < d.costs.size(); ++c) {
    const BindingData& data = d.cost_data[c];
    const std::string term = "cost " + Quote(d.costs[c].cost->name());
    Eigen::VectorXd gradient = Eigen::VectorXd::Zero(d.gradient_term_values.size());
    const BlockOutputs outputs(gradient.data() + data.first_start, data.first_offsets.data(),
                               data.first_sizes.data(),
                               static_cast<int>(data.first_offsets.size()));
    const TermContext values = MakeContext(x.data(), data, DerivativeLevel::kSecond);
    const double value = d.costs[c].cost->Evaluate(values, &outputs);
    if (!std::isfinite(value)) return term + ": value is " + describe(value);
    for (size_t b = 0; b < data.x_offsets.size(); ++b)
      for (int i = 0; i < data.x_sizes[b]; ++i) {
        const double entry = outputs[static_cast<int>(b)][i];
        if (!std::isfinite(entry))
          return term + ": gradient entry for " + Quote(variable_name(data.x_offsets[b] + i)) +
                 " is " + describe(entry);
      }
    if (data.has_hessian) {
      Eigen::VectorXd hessian = Eigen::VectorXd::Zero(d.hessian_term_values.size());
      const BlockOutputs hessian_outputs(hessian.data() + data.hessian_start,
                                         data.hessian_offsets.data(), data.hessian_sizes.data(),
                                         static_cast<int>(data.hessian_offsets.size()));
      d.costs[c].cost->EvaluateHessian(values, 1.0, hessian_outputs);
      for (int k = 0; k < hessian.size(); ++k)
        if (!std::isfinite(hessian[k])) return term + ": Hessian is " + describe(hessian[k]);
    }
  }
  Eigen::VectorXd jacobian = Eigen::VectorXd::Zero(static_cast<int>(d.jacobian_rows.size()));
  for (size_t c = 0; c < d.constraints.size(); ++c) {
    const BindingData& data = d.constraint_data[c];
    const ConstraintBlock& constraint = *d.constraints[c].constraint;
    const std::string term = "constraint " + Quote(constraint.name());
    const int first_row = d.constraints[c].first_row;
    Eigen::VectorXd g = Eigen::VectorXd::Zero(data.num_rows);
    const BlockOutputs outputs(jacobian.data() + data.first_start, data.first_offsets.data(),
                               data.first_sizes.data(),
                               static_cast<int>(data.first_offsets.size()));
    const TermContext values = MakeContext(x.data(), data, DerivativeLevel::kSecond);
    constraint.Evaluate(values, g, &outputs);
    for (int r = 0; r < data.num_rows; ++r)
      if (!std::isfinite(g[r]))
        return term + " row " + Quote(constraint.row_name(r)) + ": value is " + describe(g[r]);
    const int end = data.first_start + static_cast<int>(std::accumulate(data.first_sizes.begin(),
                                                                        data.first_sizes.end(), 0));
    for (int k = data.first_start; k < end; ++k)
      if (!std::isfinite(jacobian[k]))
        return term + " row " + Quote(constraint.row_name(d.jacobian_rows[k] - first_row)) +
               ": Jacobian entry for " + Quote(variable_name(d.jacobian_cols[k])) + " is " +
               describe(jacobian[k]);
    if (data.has_hessian) {
      Eigen::VectorXd hessian = Eigen::VectorXd::Zero(d.hessian_term_values.size());
      const BlockOutputs hessian_outputs(hessian.data() + data.hessian_start,
                                         data.hessian_offsets.data(), data.hessian_sizes.data(),
                                         static_cast<int>(data.hessian_offsets.size()));
      constraint.EvaluateHessian(values, Eigen::VectorXd::Ones(data.num_rows), hessian_outputs);
      for (int k = 0; k < hessian.size(); ++k)
        if (!std::isfinite(hessian[k]))
          return term + ": Hessian (all multipliers 1) is " + describe(hessian[k]);
    }
  }
  return "";
}

}  // namespace wbp
