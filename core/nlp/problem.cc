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
};

BlockValues MakeValues(const double* x, const BindingData& data) {
  return BlockValues(x, data.x_offsets.data(), data.x_sizes.data(),
                     static_cast<int>(data.x_offsets.size()));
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
  std::vector<std::shared_ptr<SharedComputation>> shared;
  std::vector<BindingData> shared_data;
  int num_constraints = 0;

  // Built by Finalize.
  bool finalized = false;
  Eigen::VectorXd x_lower, x_upper, x_initial, g_lower, g_upper;
  std::vector<int> quaternion_offsets;
  std::vector<int> jacobian_rows, jacobian_cols;
  std::vector<int> hessian_rows, hessian_cols;
  std::vector<int> hessian_scatter;  // Term Hessian entry k -> unique triplet index.
  Eigen::VectorXd hessian_term_values;
  Eigen::VectorXd gradient_term_values;
  Eigen::VectorXd g_scratch;
  bool exact_hessian = true;

  // Shared-computation cache: the last x the shared computations were updated at.
  Eigen::VectorXd last_x;
  bool has_last_x = false;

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

  /// Updates the shared computations if x differs from the last x they saw.
  void UpdateShared(const double* x) {
    if (shared.empty()) return;
    bool same = has_last_x;
    if (same) {
      for (int i = 0; i < num_variables; ++i)
        if (!(last_x[i] == x[i])) {
          same = false;
          break;
        }
    }
    if (same) return;
    for (int i = 0; i < num_variables; ++i) last_x[i] = x[i];
    has_last_x = true;
    for (size_t s = 0; s < shared.size(); ++s) shared[s]->Update(MakeValues(x, shared_data[s]));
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

void Problem::AddConstraint(std::shared_ptr<const ConstraintBlock> constraint,
                            std::vector<BlockId> blocks) {
  Impl& d = *impl_;
  if (!constraint) throw std::invalid_argument("Problem::AddConstraint: null constraint");
  const std::string context = "constraint " + Quote(constraint->name());
  BindingData data;
  d.BindBlocks(context, constraint->block_sizes(), blocks, &data);
  data.num_rows = constraint->num_rows();
  if (data.num_rows < 0) throw std::invalid_argument(context + ": num_rows() is negative");
  data.lower = constraint->lower_bounds();
  data.upper = constraint->upper_bounds();
  if (data.lower.size() != data.num_rows || data.upper.size() != data.num_rows)
    throw std::invalid_argument(context + ": lower_bounds() has size " +
                                std::to_string(data.lower.size()) + " and upper_bounds() " +
                                std::to_string(data.upper.size()) + ", num_rows() is " +
                                std::to_string(data.num_rows));
  for (int r = 0; r < data.num_rows; ++r) {
    if (std::isnan(data.lower[r]) || std::isnan(data.upper[r]))
      throw std::invalid_argument(context + " row " + Quote(constraint->row_name(r)) +
                                  ": bound is NaN");
    if (data.lower[r] > data.upper[r])
      throw std::invalid_argument(context + " row " + Quote(constraint->row_name(r)) +
                                  ": lower bound " + std::to_string(data.lower[r]) +
                                  " > upper bound " + std::to_string(data.upper[r]));
  }
  data.jacobian_patterns = constraint->jacobian_structure();
  if (data.jacobian_patterns.size() != blocks.size())
    throw std::invalid_argument(context + ": jacobian_structure() returned " +
                                std::to_string(data.jacobian_patterns.size()) + " patterns for " +
                                std::to_string(blocks.size()) +
                                " bound blocks (one per block expected)");
  for (size_t b = 0; b < blocks.size(); ++b)
    Impl::CheckPattern(context + " Jacobian pattern for block " + Quote(d.blocks[blocks[b]].name),
                       data.jacobian_patterns[b], data.num_rows, data.x_sizes[b], false);
  data.has_hessian = constraint->has_hessian();
  if (data.has_hessian) {
    data.hessian_patterns = constraint->hessian_structure();
    Impl::CheckHessianPatterns(context, data.hessian_patterns, data.x_sizes);
  }
  ConstraintBinding binding;
  binding.constraint = std::move(constraint);
  binding.blocks = std::move(blocks);
  binding.first_row = d.num_constraints;
  d.num_constraints += data.num_rows;
  d.constraints.push_back(std::move(binding));
  d.constraint_data.push_back(std::move(data));
  d.finalized = false;
}

void Problem::AddCost(std::shared_ptr<const CostTerm> cost, std::vector<BlockId> blocks) {
  Impl& d = *impl_;
  if (!cost) throw std::invalid_argument("Problem::AddCost: null cost term");
  const std::string context = "cost " + Quote(cost->name());
  BindingData data;
  d.BindBlocks(context, cost->block_sizes(), blocks, &data);
  data.has_hessian = cost->has_hessian();
  if (data.has_hessian) {
    data.hessian_patterns = cost->hessian_structure();
    Impl::CheckHessianPatterns(context, data.hessian_patterns, data.x_sizes);
  }
  CostBinding binding;
  binding.cost = std::move(cost);
  binding.blocks = std::move(blocks);
  d.costs.push_back(std::move(binding));
  d.cost_data.push_back(std::move(data));
  d.finalized = false;
}

void Problem::AddSharedComputation(std::shared_ptr<SharedComputation> computation,
                                   std::vector<BlockId> blocks) {
  Impl& d = *impl_;
  if (!computation)
    throw std::invalid_argument("Problem::AddSharedComputation: null shared computation");
  BindingData data;
  d.BindBlocks("shared computation " + std::to_string(d.shared.size()), computation->block_sizes(),
               blocks, &data);
  d.shared.push_back(std::move(computation));
  d.shared_data.push_back(std::move(data));
  d.finalized = false;
}

void Problem::Finalize() {
  Impl& d = *impl_;
  const int n = d.num_variables, m = d.num_constraints;

  // Stacked bounds, initial point and quaternion offsets.
  d.x_lower.resize(n);
  d.x_upper.resize(n);
  d.x_initial.resize(n);
  d.quaternion_offsets.clear();
  for (size_t b = 0; b < d.blocks.size(); ++b) {
    const VariableBlock& block = d.blocks[b];
    const int offset = d.block_offsets[b];
    d.x_lower.segment(offset, block.size()) = block.lower;
    d.x_upper.segment(offset, block.size()) = block.upper;
    d.x_initial.segment(offset, block.size()) = block.initial;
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

  d.last_x = Eigen::VectorXd::Zero(n);
  d.has_last_x = false;
  d.finalized = true;
}

bool Problem::finalized() const { return impl_->finalized; }
int Problem::num_variables() const { return impl_->num_variables; }
int Problem::num_constraints() const { return impl_->num_constraints; }
const Eigen::VectorXd& Problem::x_lower() const { return impl_->x_lower; }
const Eigen::VectorXd& Problem::x_upper() const { return impl_->x_upper; }
const Eigen::VectorXd& Problem::x_initial() const { return impl_->x_initial; }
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
  return d.constraints[lo].constraint->row_name(row - d.constraints[lo].first_row);
}

const std::vector<Problem::ConstraintBinding>& Problem::constraints() const {
  return impl_->constraints;
}
const std::vector<Problem::CostBinding>& Problem::costs() const { return impl_->costs; }

double Problem::EvaluateCost(const Eigen::Ref<const Eigen::VectorXd>& x,
                             Eigen::VectorXd* gradient) {
  Impl& d = *impl_;
  d.CheckReady("EvaluateCost", x.size());
  d.UpdateShared(x.data());
  double cost = 0.0;
  if (gradient) {
    if (gradient->size() != d.num_variables) gradient->resize(d.num_variables);
    gradient->setZero();
    d.gradient_term_values.setZero();
  }
  for (size_t c = 0; c < d.costs.size(); ++c) {
    const BindingData& data = d.cost_data[c];
    const BlockValues values = MakeValues(x.data(), data);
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
  d.UpdateShared(x.data());
  for (size_t c = 0; c < d.constraints.size(); ++c) {
    const BindingData& data = d.constraint_data[c];
    d.constraints[c].constraint->Evaluate(
        MakeValues(x.data(), data), g.segment(d.constraints[c].first_row, data.num_rows), nullptr);
  }
}

const std::vector<int>& Problem::jacobian_rows() const { return impl_->jacobian_rows; }
const std::vector<int>& Problem::jacobian_cols() const { return impl_->jacobian_cols; }

void Problem::EvaluateJacobian(const Eigen::Ref<const Eigen::VectorXd>& x,
                               Eigen::Ref<Eigen::VectorXd> values) {
  Impl& d = *impl_;
  d.CheckReady("EvaluateJacobian", x.size());
  if (values.size() != static_cast<Eigen::Index>(d.jacobian_rows.size()))
    throw std::invalid_argument("Problem::EvaluateJacobian: values has size " +
                                std::to_string(values.size()) + ", expected " +
                                std::to_string(d.jacobian_rows.size()));
  d.UpdateShared(x.data());
  values.setZero();
  for (size_t c = 0; c < d.constraints.size(); ++c) {
    const BindingData& data = d.constraint_data[c];
    const BlockOutputs outputs(values.data() + data.first_start, data.first_offsets.data(),
                               data.first_sizes.data(),
                               static_cast<int>(data.first_offsets.size()));
    d.constraints[c].constraint->Evaluate(
        MakeValues(x.data(), data), d.g_scratch.segment(d.constraints[c].first_row, data.num_rows),
        &outputs);
  }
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
  d.UpdateShared(x.data());
  d.hessian_term_values.setZero();
  for (size_t c = 0; c < d.constraints.size(); ++c) {
    const BindingData& data = d.constraint_data[c];
    if (!data.has_hessian) continue;
    const BlockOutputs outputs(d.hessian_term_values.data() + data.hessian_start,
                               data.hessian_offsets.data(), data.hessian_sizes.data(),
                               static_cast<int>(data.hessian_offsets.size()));
    d.constraints[c].constraint->EvaluateHessian(
        MakeValues(x.data(), data), lambda.segment(d.constraints[c].first_row, data.num_rows),
        outputs);
  }
  for (size_t c = 0; c < d.costs.size(); ++c) {
    const BindingData& data = d.cost_data[c];
    if (!data.has_hessian) continue;
    const BlockOutputs outputs(d.hessian_term_values.data() + data.hessian_start,
                               data.hessian_offsets.data(), data.hessian_sizes.data(),
                               static_cast<int>(data.hessian_offsets.size()));
    d.costs[c].cost->EvaluateHessian(MakeValues(x.data(), data), sigma, outputs);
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
  d.UpdateShared(x.data());
  auto describe = [](double value) { return std::isnan(value) ? "nan" : "infinite"; };
  for (size_t c = 0; c < d.costs.size(); ++c) {
    const BindingData& data = d.cost_data[c];
    const std::string term = "cost " + Quote(d.costs[c].cost->name());
    Eigen::VectorXd gradient = Eigen::VectorXd::Zero(d.gradient_term_values.size());
    const BlockOutputs outputs(gradient.data() + data.first_start, data.first_offsets.data(),
                               data.first_sizes.data(),
                               static_cast<int>(data.first_offsets.size()));
    const BlockValues values = MakeValues(x.data(), data);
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
    const BlockValues values = MakeValues(x.data(), data);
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
