#include "core/nlp/derivative_checker.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>
#include <stdexcept>

namespace wbp {
namespace {

/// A perturbation direction: a raw column of x, or a rotation about a local axis of a unit
/// quaternion starting at `offset`.
struct Direction {
  int column = -1;  // Raw column, or -1 for a quaternion direction.
  int offset = -1;  // Quaternion offset in x.
  int axis = 0;     // 0, 1, 2 for rotations about local x, y, z.
  int block = -1;   // The variable block the direction moves.
};

/// Hamilton product of (w, x, y, z) quaternions.
Eigen::Vector4d Multiply(const Eigen::Vector4d& a, const Eigen::Vector4d& b) {
  const Eigen::Vector3d va = a.tail<3>(), vb = b.tail<3>();
  Eigen::Vector4d result;
  result[0] = a[0] * b[0] - va.dot(vb);
  result.tail<3>() = a[0] * vb + b[0] * va + va.cross(vb);
  return result;
}

/// Writes into `moved` (a copy of x) x moved by `amount` along `direction`, touching only the
/// entries the direction moves; Restore undoes it.
void Perturb(const Eigen::VectorXd& x, const Direction& direction, double amount,
             Eigen::VectorXd& moved) {
  if (direction.column >= 0) {
    moved[direction.column] = x[direction.column] + amount;
    return;
  }
  Eigen::Vector4d rotation = Eigen::Vector4d::Zero();
  rotation[0] = std::cos(amount / 2);
  rotation[1 + direction.axis] = std::sin(amount / 2);
  moved.segment<4>(direction.offset) = Multiply(x.segment<4>(direction.offset), rotation);
}
void Restore(const Eigen::VectorXd& x, const Direction& direction, Eigen::VectorXd& moved) {
  if (direction.column >= 0)
    moved[direction.column] = x[direction.column];
  else
    moved.segment<4>(direction.offset) = x.segment<4>(direction.offset);
}

/// dq/dtheta = q * (0, e_axis) / 2 for a quaternion direction.
Eigen::Vector4d Tangent(const Eigen::VectorXd& x, const Direction& direction) {
  Eigen::Vector4d axis = Eigen::Vector4d::Zero();
  axis[1 + direction.axis] = 0.5;
  return Multiply(x.segment<4>(direction.offset), axis);
}

/// A compared entry before names are attached (names are built only for reported entries).
struct Candidate {
  DerivativeEntry::Kind kind;
  int row;        // Constraint row, variable index (Hessian) or -1 (cost).
  int direction;  // Index into the direction list.
  double analytic, numeric, absolute_error, relative_error, normalized_error;
};

class Checker {
 public:
  Checker(Problem& problem, const Eigen::VectorXd& x, const DerivativeCheckOptions& options)
      : problem_(problem), x_(x), options_(options) {}

  DerivativeCheckResult Run();

 private:
  void Compare(DerivativeEntry::Kind kind, int row, int direction, double analytic, double numeric,
               bool declared);
  void Trim(size_t keep);
  std::string DirectionName(int direction) const;
  /// Adds to `out` the gradient of sigma f + lambda' g of the terms that read block `block`.
  void LagrangianGradientOfBlock(const Eigen::VectorXd& x, int block, Eigen::VectorXd& out);

  Problem& problem_;
  const Eigen::VectorXd x_;
  const DerivativeCheckOptions& options_;
  std::vector<Direction> directions_;
  std::vector<Candidate> candidates_;
  DerivativeCheckResult result_;
  double sigma_ = 1.0;
  Eigen::VectorXd lambda_;
  // Buffers of the per-block evaluations (sized once).
  Eigen::VectorXd term_g_, term_jacobian_, cost_gradient_;
};

void Checker::Compare(DerivativeEntry::Kind kind, int row, int direction, double analytic,
                      double numeric, bool declared) {
  const double absolute_error = std::abs(analytic - numeric);
  const double scale = std::max(std::abs(analytic), std::abs(numeric));
  double normalized =
      absolute_error / (options_.absolute_tolerance + options_.relative_tolerance * scale);
  if (!std::isfinite(analytic) || !std::isfinite(numeric)) {
    kind = DerivativeEntry::Kind::kNotFinite;
    normalized = std::numeric_limits<double>::infinity();
  }
  // Undeclared entries that are (numerically) zero are structure probes that passed.
  if (!declared && normalized <= 1.0) return;
  ++result_.num_checked;
  const double relative = scale > 0.0 ? absolute_error / scale : 0.0;
  if (normalized > 1.0) {
    ++result_.num_failed;
    result_.passed = false;
  }
  if (std::isfinite(absolute_error))
    result_.worst_absolute_error = std::max(result_.worst_absolute_error, absolute_error);
  else
    result_.worst_absolute_error = std::numeric_limits<double>::infinity();
  // Relative errors of entries at round-off level mean nothing; count them from atol up.
  if (scale >= options_.absolute_tolerance || normalized > 1.0)
    result_.worst_relative_error = std::max(result_.worst_relative_error, relative);
  candidates_.push_back(
      {kind, row, direction, analytic, numeric, absolute_error, relative, normalized});
  const size_t keep = static_cast<size_t>(std::max(options_.max_reported, 0));
  if (candidates_.size() > 8 * keep + 64) Trim(keep);
}

void Checker::Trim(size_t keep) {
  auto worse = [](const Candidate& a, const Candidate& b) {
    return a.normalized_error > b.normalized_error;
  };
  if (candidates_.size() > keep) {
    std::nth_element(candidates_.begin(), candidates_.begin() + static_cast<long>(keep),
                     candidates_.end(), worse);
    candidates_.resize(keep);
  }
  std::sort(candidates_.begin(), candidates_.end(), worse);
}

std::string Checker::DirectionName(int direction) const {
  const Direction& d = directions_[direction];
  if (d.column >= 0) return problem_.variable_name(d.column);
  static const char* const kAxes[] = {"rot_x", "rot_y", "rot_z"};
  // Names the quaternion by its first component (w), e.g. "quaternion pose[3] rot_x".
  return "quaternion " + problem_.variable_name(d.offset) + " " + kAxes[d.axis];
}

void Checker::LagrangianGradientOfBlock(const Eigen::VectorXd& x, int block, Eigen::VectorXd& out) {
  const std::vector<int>& jrows = problem_.jacobian_rows();
  const std::vector<int>& jcols = problem_.jacobian_cols();
  for (const ConstraintId id : problem_.constraints_of_block(block)) {
    const Problem::ConstraintBinding& binding = problem_.constraints()[id.index];
    const int rows = binding.constraint->num_rows();
    problem_.EvaluateConstraintTerm(id, x, term_g_.head(rows), &term_jacobian_);
    const int start = problem_.constraint_jacobian_start(id);
    for (int k = 0; k < term_jacobian_.size(); ++k)
      out[jcols[start + k]] += term_jacobian_[k] * lambda_[jrows[start + k]];
  }
  if (sigma_ == 0.0) return;
  for (const CostId id : problem_.costs_of_block(block)) {
    cost_gradient_.setZero();
    problem_.EvaluateCostTerm(id, x, &cost_gradient_);
    out += sigma_ * cost_gradient_;
  }
}

DerivativeCheckResult Checker::Run() {
  const int n = problem_.num_variables(), m = problem_.num_constraints();
  const double h = options_.step;

  // Directions: every raw column outside quaternions, three rotations per quaternion.
  std::vector<int> quaternion_of_column(n, -1), block_of_column(n, -1);
  for (int b = 0; b < problem_.num_blocks(); ++b)
    for (int i = 0; i < problem_.block(b).size(); ++i)
      block_of_column[problem_.block_offset(b) + i] = b;
  for (int offset : problem_.unit_quaternion_offsets())
    for (int i = 0; i < 4; ++i) quaternion_of_column[offset + i] = offset;
  for (int j = 0; j < n; ++j)
    if (quaternion_of_column[j] < 0) directions_.push_back({j, -1, 0, block_of_column[j]});
  for (int offset : problem_.unit_quaternion_offsets())
    for (int axis = 0; axis < 3; ++axis)
      directions_.push_back({-1, offset, axis, block_of_column[offset]});
  int max_rows = 0, max_nnz = 0;
  for (int c = 0; c < static_cast<int>(problem_.constraints().size()); ++c) {
    max_rows = std::max(max_rows, problem_.constraints()[c].constraint->num_rows());
    max_nnz = std::max(max_nnz, problem_.constraint_jacobian_nnz(ConstraintId{c}));
  }
  term_g_.resize(max_rows);
  term_jacobian_.resize(max_nnz);
  cost_gradient_.resize(n);
  // Which blocks each block shares a term with (the entries a perturbation can change).
  std::vector<std::vector<int>> neighbours(problem_.num_blocks());
  for (int b = 0; b < problem_.num_blocks(); ++b) {
    std::vector<char> seen(problem_.num_blocks(), 0);
    seen[b] = 1;
    for (const ConstraintId id : problem_.constraints_of_block(b))
      for (BlockId other : problem_.constraints()[id.index].blocks) seen[other] = 1;
    for (const CostId id : problem_.costs_of_block(b))
      for (BlockId other : problem_.costs()[id.index].blocks) seen[other] = 1;
    for (int other = 0; other < problem_.num_blocks(); ++other)
      if (seen[other]) neighbours[b].push_back(other);
  }

  // Analytic derivatives at x, indexed by column.
  const std::vector<int>& jrows = problem_.jacobian_rows();
  const std::vector<int>& jcols = problem_.jacobian_cols();
  Eigen::VectorXd jacobian(jrows.size());
  problem_.EvaluateJacobian(x_, jacobian);
  std::vector<std::vector<int>> jacobian_by_column(n);
  for (size_t k = 0; k < jrows.size(); ++k) jacobian_by_column[jcols[k]].push_back(int(k));
  Eigen::VectorXd gradient;
  problem_.EvaluateCost(x_, &gradient);

  // Hessian of the Lagrangian, symmetric, by column: (row, triplet index).
  // The Hessian is checked for the terms that provide one: rows of constraints without a
  // Hessian get multiplier 0, and the costs weight 0 unless every cost provides one, so the
  // Lagrangian differentiated numerically is exactly the one the structure covers.
  std::vector<std::string> without_hessian;
  bool any_hessian = false;
  bool costs_have_hessian = true;
  for (const Problem::CostBinding& binding : problem_.costs()) {
    if (binding.cost->has_hessian()) {
      any_hessian = true;
    } else {
      costs_have_hessian = false;
      without_hessian.push_back("cost '" + binding.cost->name() + "'");
    }
  }
  std::vector<char> row_has_hessian(m, 1);
  for (const Problem::ConstraintBinding& binding : problem_.constraints()) {
    if (binding.constraint->has_hessian()) {
      any_hessian = any_hessian || binding.constraint->num_rows() > 0;
      continue;
    }
    without_hessian.push_back("constraint '" + binding.constraint->name() + "'");
    for (int r = 0; r < binding.constraint->num_rows(); ++r)
      row_has_hessian[binding.first_row + r] = 0;
  }
  result_.hessian_checked = options_.check_hessian && any_hessian;
  if (options_.check_hessian && !without_hessian.empty()) {
    std::string names;
    for (size_t i = 0; i < without_hessian.size() && i < 5; ++i)
      names += (i ? ", " : "") + without_hessian[i];
    if (without_hessian.size() > 5) names += ", ...";
    result_.notes.push_back(std::string(any_hessian ? "Hessian checked only for the terms "
                                                      "that provide one; without: "
                                                    : "Hessian not checked: no term provides "
                                                      "one; without: ") +
                            names);
  }
  std::vector<std::vector<std::pair<int, int>>> hessian_by_column(n);
  Eigen::VectorXd hessian;
  if (result_.hessian_checked) {
    std::mt19937 random(options_.random_seed);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    sigma_ = std::isnan(options_.sigma) ? 1.0 + 0.5 * unit(random) : options_.sigma;
    if (!costs_have_hessian) sigma_ = 0.0;
    if (options_.lambda.size() == 0) {
      lambda_.resize(m);
      for (int i = 0; i < m; ++i) lambda_[i] = unit(random);
    } else {
      lambda_ = options_.lambda;
    }
    for (int i = 0; i < m; ++i)
      if (!row_has_hessian[i]) lambda_[i] = 0.0;
    const std::vector<int>& hrows = problem_.hessian_rows();
    const std::vector<int>& hcols = problem_.hessian_cols();
    hessian.resize(hrows.size());
    problem_.EvaluateHessian(x_, sigma_, lambda_, hessian);
    for (size_t k = 0; k < hrows.size(); ++k) {
      hessian_by_column[hcols[k]].push_back({hrows[k], int(k)});
      if (hrows[k] != hcols[k]) hessian_by_column[hrows[k]].push_back({hcols[k], int(k)});
    }
  }

  Eigen::VectorXd analytic = Eigen::VectorXd::Zero(m), analytic_h = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd numeric_h(n), minus_h(n);
  Eigen::VectorXd g_plus(std::max(max_rows, 1)), g_minus(std::max(max_rows, 1));
  std::vector<char> declared(m, 0), declared_h(n, 0);
  Eigen::VectorXd x_plus = x_, x_minus = x_;
  for (int dir = 0; dir < static_cast<int>(directions_.size()); ++dir) {
    const Direction& d = directions_[dir];
    // Columns this direction moves and their weights (1 for raw, dq/dtheta for quaternions).
    std::pair<int, double> weights[4];
    int num_weights = 0;
    if (d.column >= 0) {
      weights[num_weights++] = {d.column, 1.0};
    } else {
      const Eigen::Vector4d tangent = Tangent(x_, d);
      for (int i = 0; i < 4; ++i) weights[num_weights++] = {d.offset + i, tangent[i]};
    }
    Perturb(x_, d, h, x_plus);
    Perturb(x_, d, -h, x_minus);

    // Jacobian times the direction, for the constraints that read the moved block (the others
    // cannot depend on it).
    for (int w = 0; w < num_weights; ++w)
      for (int k : jacobian_by_column[weights[w].first]) {
        analytic[jrows[k]] += jacobian[k] * weights[w].second;
        declared[jrows[k]] = 1;
      }
    for (const ConstraintId id : problem_.constraints_of_block(d.block)) {
      const Problem::ConstraintBinding& binding = problem_.constraints()[id.index];
      const int rows = binding.constraint->num_rows();
      problem_.EvaluateConstraintTerm(id, x_plus, g_plus.head(rows), nullptr);
      problem_.EvaluateConstraintTerm(id, x_minus, g_minus.head(rows), nullptr);
      for (int r = 0; r < rows; ++r) {
        const int row = binding.first_row + r;
        Compare(declared[row] ? DerivativeEntry::Kind::kJacobian
                              : DerivativeEntry::Kind::kMissingJacobianStructure,
                row, dir, analytic[row], (g_plus[r] - g_minus[r]) / (2 * h), declared[row] != 0);
        analytic[row] = 0.0;
        declared[row] = 0;
      }
    }

    // Cost gradient along the direction.
    if (!problem_.costs().empty()) {
      double directional = 0.0;
      for (int w = 0; w < num_weights; ++w)
        directional += gradient[weights[w].first] * weights[w].second;
      double numeric = 0.0;
      for (const CostId id : problem_.costs_of_block(d.block))
        numeric += (problem_.EvaluateCostTerm(id, x_plus, nullptr) -
                    problem_.EvaluateCostTerm(id, x_minus, nullptr)) /
                   (2 * h);
      Compare(DerivativeEntry::Kind::kGradient, -1, dir, directional, numeric, true);
    }

    // Hessian of the Lagrangian times the direction vs differences of its gradient, over the
    // blocks that share a term with the moved one.
    if (result_.hessian_checked) {
      numeric_h.setZero();
      minus_h.setZero();
      LagrangianGradientOfBlock(x_plus, d.block, numeric_h);
      LagrangianGradientOfBlock(x_minus, d.block, minus_h);
      for (int w = 0; w < num_weights; ++w)
        for (const auto& [row, k] : hessian_by_column[weights[w].first]) {
          analytic_h[row] += hessian[k] * weights[w].second;
          declared_h[row] = 1;
        }
      for (int b : neighbours[d.block]) {
        const int offset = problem_.block_offset(b);
        for (int i = offset; i < offset + problem_.block(b).size(); ++i) {
          Compare(declared_h[i] ? DerivativeEntry::Kind::kHessian
                                : DerivativeEntry::Kind::kMissingHessianStructure,
                  i, dir, analytic_h[i], (numeric_h[i] - minus_h[i]) / (2 * h), declared_h[i] != 0);
          analytic_h[i] = 0.0;
          declared_h[i] = 0;
        }
      }
    }
    Restore(x_, d, x_plus);
    Restore(x_, d, x_minus);
  }

  Trim(static_cast<size_t>(std::max(options_.max_reported, 0)));
  for (const Candidate& c : candidates_) {
    DerivativeEntry entry;
    entry.kind = c.kind;
    switch (c.kind) {
      case DerivativeEntry::Kind::kGradient:
        entry.row = "cost";
        break;
      case DerivativeEntry::Kind::kHessian:
      case DerivativeEntry::Kind::kMissingHessianStructure:
        entry.row = "d(grad L)/d" + problem_.variable_name(c.row);
        break;
      default:
        entry.row = c.row >= 0 ? problem_.constraint_row_name(c.row) : "cost";
    }
    entry.column = DirectionName(c.direction);
    entry.analytic = c.analytic;
    entry.numeric = c.numeric;
    entry.absolute_error = c.absolute_error;
    entry.relative_error = c.relative_error;
    entry.normalized_error = c.normalized_error;
    result_.worst.push_back(std::move(entry));
  }
  return result_;
}

/// Builds a one-term problem over copies of `blocks` (their initial values are the point).
Problem SingleTermProblem(const std::vector<VariableBlock>& blocks, std::vector<BlockId>* ids) {
  Problem problem;
  for (const VariableBlock& block : blocks) {
    VariableBlock unbounded = VariableBlock::Free(block.name, block.size(), block.initial);
    unbounded.unit_quaternions = block.unit_quaternions;
    ids->push_back(problem.AddVariableBlock(std::move(unbounded)));
  }
  return problem;
}

}  // namespace

bool DerivativeCheckOptions::Validate(std::string* error) const {
  auto fail = [&](const std::string& message) {
    if (error) *error = "DerivativeCheckOptions: " + message;
    return false;
  };
  if (!(step > 0.0) || !std::isfinite(step) || step > 1e-1)
    return fail("step must be in (0, 0.1], got " + std::to_string(step));
  if (!(absolute_tolerance >= 0.0) || !std::isfinite(absolute_tolerance))
    return fail("absolute_tolerance must be finite and >= 0");
  if (!(relative_tolerance >= 0.0) || !std::isfinite(relative_tolerance))
    return fail("relative_tolerance must be finite and >= 0");
  if (absolute_tolerance == 0.0 && relative_tolerance == 0.0)
    return fail("absolute_tolerance and relative_tolerance cannot both be 0");
  if (!std::isnan(sigma) && !std::isfinite(sigma)) return fail("sigma must be finite or NaN");
  if (!lambda.allFinite()) return fail("lambda must be finite");
  if (max_reported < 0) return fail("max_reported must be >= 0");
  return true;
}

const char* ToString(DerivativeEntry::Kind kind) {
  switch (kind) {
    case DerivativeEntry::Kind::kJacobian:
      return "jacobian";
    case DerivativeEntry::Kind::kMissingJacobianStructure:
      return "missing jacobian structure";
    case DerivativeEntry::Kind::kGradient:
      return "gradient";
    case DerivativeEntry::Kind::kHessian:
      return "hessian";
    case DerivativeEntry::Kind::kMissingHessianStructure:
      return "missing hessian structure";
    case DerivativeEntry::Kind::kNotFinite:
      return "not finite";
  }
  return "unknown";
}

std::string DerivativeCheckResult::Report() const {
  std::ostringstream out;
  out << "Derivative check " << (passed ? "passed" : "FAILED") << ": " << num_failed << " of "
      << num_checked << " entries outside tolerance; worst absolute error " << worst_absolute_error
      << ", worst relative error " << worst_relative_error
      << (hessian_checked ? " (Jacobian, gradient, Hessian)" : " (Jacobian, gradient)") << "\n";
  for (const std::string& note : notes) out << "  note: " << note << "\n";
  char line[160];
  for (const DerivativeEntry& e : worst) {
    std::snprintf(line, sizeof(line), "analytic %+.9e numeric %+.9e abs err %.3e rel err %.3e%s",
                  e.analytic, e.numeric, e.absolute_error, e.relative_error,
                  e.normalized_error > 1.0 ? "  FAIL" : "");
    out << "  " << ToString(e.kind) << " " << e.row << " / " << e.column << ": " << line << "\n";
  }
  return out.str();
}

DerivativeCheckResult CheckProblemDerivatives(Problem& problem,
                                              const Eigen::Ref<const Eigen::VectorXd>& x,
                                              const DerivativeCheckOptions& options) {
  std::string error;
  if (!options.Validate(&error)) throw std::invalid_argument(error);
  if (!problem.finalized()) problem.Finalize();
  if (x.size() != problem.num_variables())
    throw std::invalid_argument("CheckProblemDerivatives: x has size " + std::to_string(x.size()) +
                                ", the problem has " + std::to_string(problem.num_variables()) +
                                " variables");
  if (options.lambda.size() != 0 && options.lambda.size() != problem.num_constraints())
    throw std::invalid_argument("CheckProblemDerivatives: lambda has size " +
                                std::to_string(options.lambda.size()) + ", the problem has " +
                                std::to_string(problem.num_constraints()) + " constraint rows");
  Checker checker(problem, x, options);
  return checker.Run();
}

namespace {

/// Binds the shared computations of a single-term check to the blocks at their positions.
std::vector<SharedId> AddSharedForCheck(Problem& problem, const std::vector<BlockId>& ids,
                                        const std::vector<SharedForCheck>& shared) {
  std::vector<SharedId> shared_ids;
  for (const SharedForCheck& entry : shared) {
    std::vector<BlockId> blocks;
    for (int position : entry.positions) {
      if (position < 0 || position >= static_cast<int>(ids.size()))
        throw std::invalid_argument("derivative check: shared computation position " +
                                    std::to_string(position) + " outside the " +
                                    std::to_string(ids.size()) + " blocks");
      blocks.push_back(ids[position]);
    }
    shared_ids.push_back(problem.AddSharedComputation(entry.computation, blocks));
  }
  return shared_ids;
}

}  // namespace

DerivativeCheckResult CheckConstraintDerivatives(const ConstraintBlock& constraint,
                                                 const std::vector<VariableBlock>& blocks_at_point,
                                                 const DerivativeCheckOptions& options) {
  return CheckConstraintDerivatives(constraint, blocks_at_point, {}, options);
}

DerivativeCheckResult CheckConstraintDerivatives(const ConstraintBlock& constraint,
                                                 const std::vector<VariableBlock>& blocks_at_point,
                                                 const std::vector<SharedForCheck>& shared,
                                                 const DerivativeCheckOptions& options) {
  std::vector<BlockId> ids;
  Problem problem = SingleTermProblem(blocks_at_point, &ids);
  const std::vector<SharedId> shared_ids = AddSharedForCheck(problem, ids, shared);
  // Non-owning pointer: the problem lives only inside this call.
  problem.AddConstraint(
      std::shared_ptr<const ConstraintBlock>(std::shared_ptr<void>(), &constraint), ids,
      shared_ids);
  problem.Finalize();
  const Eigen::VectorXd x = problem.x_initial();
  return CheckProblemDerivatives(problem, x, options);
}

DerivativeCheckResult CheckCostDerivatives(const CostTerm& cost,
                                           const std::vector<VariableBlock>& blocks_at_point,
                                           const DerivativeCheckOptions& options) {
  return CheckCostDerivatives(cost, blocks_at_point, {}, options);
}

DerivativeCheckResult CheckCostDerivatives(const CostTerm& cost,
                                           const std::vector<VariableBlock>& blocks_at_point,
                                           const std::vector<SharedForCheck>& shared,
                                           const DerivativeCheckOptions& options) {
  std::vector<BlockId> ids;
  Problem problem = SingleTermProblem(blocks_at_point, &ids);
  const std::vector<SharedId> shared_ids = AddSharedForCheck(problem, ids, shared);
  problem.AddCost(std::shared_ptr<const CostTerm>(std::shared_ptr<void>(), &cost), ids, shared_ids);
  problem.Finalize();
  const Eigen::VectorXd x = problem.x_initial();
  return CheckProblemDerivatives(problem, x, options);
}

}  // namespace wbp
