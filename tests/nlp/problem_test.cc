#include "core/nlp/problem.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "tests/nlp/hand_problem.h"

namespace wbp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Expects `statement` to throw std::invalid_argument whose message contains `fragment`.
#define EXPECT_INVALID(statement, fragment)                                  \
  do {                                                                       \
    try {                                                                    \
      statement;                                                             \
      ADD_FAILURE() << "no exception from " #statement;                      \
    } catch (const std::invalid_argument& error) {                           \
      EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos) \
          << "message: " << error.what();                                    \
    }                                                                        \
  } while (0)

/// A configurable constraint for validation tests: one row over one block of size 2.
class ConfigurableConstraint : public ConstraintBlock {
 public:
  explicit ConfigurableConstraint(std::string name) : ConstraintBlock(std::move(name)) {}
  int num_rows() const override { return 1; }
  std::vector<int> block_sizes() const override { return sizes; }
  Eigen::VectorXd lower_bounds() const override { return Eigen::VectorXd::Constant(1, lower); }
  Eigen::VectorXd upper_bounds() const override { return Eigen::VectorXd::Constant(1, upper); }
  std::vector<SparsityPattern> jacobian_structure() const override { return patterns; }
  void Evaluate(const TermContext& x, Eigen::Ref<Eigen::VectorXd> g,
                const BlockOutputs* jacobian) const override {
    g[0] = 0.0;
  }
  bool has_hessian() const override { return !hessian.empty(); }
  std::vector<HessianBlockPattern> hessian_structure() const override { return hessian; }

  std::vector<int> sizes{2};
  double lower = 0.0;
  double upper = 1.0;
  std::vector<SparsityPattern> patterns{SparsityPattern::Dense(1, 2)};
  std::vector<HessianBlockPattern> hessian;
};

TEST(ProblemValidation, VariableBlocks) {
  Problem problem;
  problem.AddVariableBlock(VariableBlock::Free("x", 2));
  EXPECT_INVALID(problem.AddVariableBlock(VariableBlock::Free("x", 3)), "'x'");
  EXPECT_INVALID(problem.AddVariableBlock(VariableBlock::Free("", 3)), "empty");
  VariableBlock bad_size = VariableBlock::Free("bad_size", 2);
  bad_size.lower.resize(3);
  EXPECT_INVALID(problem.AddVariableBlock(bad_size), "'bad_size'");
  VariableBlock crossed = VariableBlock::Free("crossed", 2);
  crossed.lower[1] = 1.0;
  crossed.upper[1] = 0.0;
  EXPECT_INVALID(problem.AddVariableBlock(crossed), "'crossed' entry 1: lower bound");
  VariableBlock nan_bound = VariableBlock::Free("nan_bound", 2);
  nan_bound.upper[0] = kNaN;
  EXPECT_INVALID(problem.AddVariableBlock(nan_bound), "'nan_bound' entry 0: bound is NaN");
  VariableBlock quaternion = VariableBlock::Free("quat", 6);
  quaternion.unit_quaternions = {3};
  EXPECT_INVALID(problem.AddVariableBlock(quaternion), "unit quaternion offset 3");
  quaternion = VariableBlock::Free("quat", 8);
  quaternion.unit_quaternions = {0, 2};
  EXPECT_INVALID(problem.AddVariableBlock(quaternion), "overlap");
  EXPECT_INVALID(problem.GetBlockId("missing"), "'missing'");
  EXPECT_INVALID(VariableBlock::Free("short", 3, Eigen::Vector2d(1, 2)),
                 "'short': initial has size 2");
  EXPECT_INVALID(VariableBlock::Bounded("mixed", Eigen::Vector2d::Zero(), Eigen::Vector3d::Ones(),
                                        Eigen::Vector2d::Zero()),
                 "'mixed'");
  VariableBlock scaled = VariableBlock::Free("scaled", 2);
  scaled.scale = Eigen::Vector3d::Ones();
  EXPECT_INVALID(problem.AddVariableBlock(scaled), "'scaled': scale (3)");
  scaled.scale = Eigen::Vector2d(1.0, 0.0);
  EXPECT_INVALID(problem.AddVariableBlock(scaled), "'scaled' entry 1: scale must be finite");
  EXPECT_INVALID(problem.SetVariableScales(0, Eigen::Vector2d(1.0, kNaN)),
                 "'x' entry 1: scale must be finite");
  EXPECT_INVALID(problem.SetVariableScales(0, Eigen::Vector3d::Ones()), "'x': scales must have");
  EXPECT_EQ(problem.GetBlockId("x"), 0);
  EXPECT_EQ(problem.num_blocks(), 1);
}

TEST(Problem, VariableScalesStackWithOnesWhereUnset) {
  Problem problem = testing::MakeHandProblem();
  problem.SetVariableScales(1, Eigen::Vector3d(10.0, 20.0, 30.0));
  problem.Finalize();
  ASSERT_EQ(problem.x_scale().size(), 5);
  EXPECT_EQ(problem.x_scale()[0], 1.0);
  EXPECT_EQ(problem.x_scale()[1], 1.0);
  EXPECT_EQ(problem.x_scale()[2], 10.0);
  EXPECT_EQ(problem.x_scale()[4], 30.0);
  // After Finalize the stacked vector follows.
  problem.SetVariableScales(0, Eigen::Vector2d(2.0, 3.0));
  EXPECT_EQ(problem.x_scale()[1], 3.0);
}

TEST(ProblemValidation, ConstraintBindings) {
  Problem problem;
  const BlockId x = problem.AddVariableBlock(VariableBlock::Free("x", 2));
  const BlockId y = problem.AddVariableBlock(VariableBlock::Free("y", 3));
  auto make = [] { return std::make_shared<ConfigurableConstraint>("cfg"); };

  EXPECT_INVALID(problem.AddConstraint(make(), {y}), "block 'y' has size 3");
  EXPECT_INVALID(problem.AddConstraint(make(), {x, y}), "expects 1 blocks");
  EXPECT_INVALID(problem.AddConstraint(make(), {7}), "block id 7");

  auto twice = make();
  twice->sizes = {2, 2};
  twice->patterns = {SparsityPattern(), SparsityPattern()};
  EXPECT_INVALID(problem.AddConstraint(twice, {x, x}), "block 'x' is bound twice");

  auto crossed = make();
  crossed->lower = 2.0;
  EXPECT_INVALID(problem.AddConstraint(crossed, {x}), "constraint 'cfg' row 'cfg[0]': lower");
  auto nan = make();
  nan->upper = kNaN;
  EXPECT_INVALID(problem.AddConstraint(nan, {x}), "row 'cfg[0]': bound is NaN");

  auto count = make();
  count->patterns = {};
  EXPECT_INVALID(problem.AddConstraint(count, {x}), "returned 0 patterns for 1 bound blocks");
  auto outside = make();
  outside->patterns[0].Add(0, 2);
  EXPECT_INVALID(problem.AddConstraint(outside, {x}), "pattern for block 'x': entry 2 (0, 2)");
  auto duplicate = make();
  duplicate->patterns[0].Add(0, 1);
  EXPECT_INVALID(problem.AddConstraint(duplicate, {x}), "(0, 1) is declared twice");

  auto upper_hessian = make();
  upper_hessian->hessian = {HessianBlockPattern{0, 0, {}}};
  upper_hessian->hessian[0].pattern.Add(0, 1);
  EXPECT_INVALID(problem.AddConstraint(upper_hessian, {x}), "row >= col");
  auto hessian_position = make();
  hessian_position->hessian = {HessianBlockPattern{0, 1, {}}};
  EXPECT_INVALID(problem.AddConstraint(hessian_position, {x}), "binding position out of range");

  auto pair_twice = make();
  pair_twice->sizes = {2, 3};
  pair_twice->patterns = {SparsityPattern(), SparsityPattern()};
  pair_twice->hessian = {HessianBlockPattern{0, 1, {}}, HessianBlockPattern{1, 0, {}}};
  EXPECT_INVALID(problem.AddConstraint(pair_twice, {x, y}), "block pair declared twice");

  EXPECT_NO_THROW(problem.AddConstraint(make(), {x}));
  EXPECT_EQ(problem.num_constraints(), 1);
}

TEST(Problem, StackedBoundsAndNames) {
  Problem problem = testing::MakeHandProblem();
  problem.Finalize();
  ASSERT_EQ(problem.num_variables(), 5);
  ASSERT_EQ(problem.num_constraints(), 3);
  EXPECT_EQ(problem.block_offset(1), 2);
  EXPECT_EQ(problem.x_lower()[0], -kInf);
  EXPECT_EQ(problem.x_lower()[3], -2.0);
  EXPECT_EQ(problem.x_upper()[4], 3.0);
  EXPECT_EQ(problem.x_initial()[4], 0.3);
  EXPECT_EQ(problem.g_lower()[0], 0.0);
  EXPECT_EQ(problem.g_lower()[1], -kInf);
  EXPECT_EQ(problem.g_upper()[1], 2.0);
  EXPECT_EQ(problem.g_lower()[2], 0.5);
  EXPECT_EQ(problem.variable_name(3), "b[1]");
  EXPECT_EQ(problem.variable_name(0), "a[0]");
  EXPECT_EQ(problem.constraint_row_name(1), "c1[1]");
  EXPECT_EQ(problem.constraint_row_name(2), "c2_product");
  EXPECT_INVALID(problem.variable_name(5), "index 5");
  EXPECT_EQ(problem.constraints()[1].first_row, 2);
}

/// Dense Jacobian from the triplets.
Eigen::MatrixXd DenseJacobian(Problem& problem, const Eigen::VectorXd& x) {
  Eigen::VectorXd values(problem.jacobian_rows().size());
  problem.EvaluateJacobian(x, values);
  Eigen::MatrixXd jacobian = Eigen::MatrixXd::Zero(problem.num_constraints(), x.size());
  for (int k = 0; k < values.size(); ++k)
    jacobian(problem.jacobian_rows()[k], problem.jacobian_cols()[k]) += values[k];
  return jacobian;
}

TEST(Problem, JacobianStructureAndValues) {
  Problem problem = testing::MakeHandProblem();
  problem.Finalize();
  const std::vector<int> rows{0, 1, 0, 1, 2, 2};
  const std::vector<int> cols{0, 1, 3, 4, 2, 1};
  EXPECT_EQ(problem.jacobian_rows(), rows);
  EXPECT_EQ(problem.jacobian_cols(), cols);

  Eigen::VectorXd x(5);
  x << 0.3, -0.7, 0.4, 1.1, -0.2;
  Eigen::VectorXd g(3);
  problem.EvaluateConstraints(x, g);
  EXPECT_DOUBLE_EQ(g[0], 0.3 * 1.1);
  EXPECT_DOUBLE_EQ(g[1], 0.49 - 0.2);
  EXPECT_DOUBLE_EQ(g[2], 0.4 * -0.7);

  // Central differences of g.
  const Eigen::MatrixXd jacobian = DenseJacobian(problem, x);
  const double h = 1e-6;
  for (int j = 0; j < 5; ++j) {
    Eigen::VectorXd xp = x, xm = x, gp(3), gm(3);
    xp[j] += h;
    xm[j] -= h;
    problem.EvaluateConstraints(xp, gp);
    problem.EvaluateConstraints(xm, gm);
    const Eigen::VectorXd column = (gp - gm) / (2 * h);
    EXPECT_LT((column - jacobian.col(j)).norm(), 1e-8) << "column " << j;
  }
}

TEST(Problem, CostGradient) {
  Problem problem = testing::MakeHandProblem();
  problem.Finalize();
  Eigen::VectorXd x(5), gradient;
  x << 0.3, -0.7, 0.4, 1.1, -0.2;
  const double cost = problem.EvaluateCost(x, &gradient);
  EXPECT_DOUBLE_EQ(cost, 0.09 - 0.21 + 0.49 + 0.16);
  ASSERT_EQ(gradient.size(), 5);
  const double h = 1e-6;
  for (int j = 0; j < 5; ++j) {
    Eigen::VectorXd xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    const double numeric =
        (problem.EvaluateCost(xp, nullptr) - problem.EvaluateCost(xm, nullptr)) / (2 * h);
    EXPECT_NEAR(gradient[j], numeric, 1e-8) << "entry " << j;
  }
}

TEST(Problem, HessianStructureMergesAndTransposes) {
  Problem problem = testing::MakeHandProblem();
  problem.Finalize();
  EXPECT_TRUE(problem.has_exact_hessian());
  // Unique lower-triangular entries, column-major order: (1,1) appears in the cost and c1 and
  // is merged; (0,3) from c1 and (1,2) from c2 are transposed.
  const std::vector<int> rows{0, 1, 3, 1, 2, 2};
  const std::vector<int> cols{0, 0, 0, 1, 1, 2};
  EXPECT_EQ(problem.hessian_rows(), rows);
  EXPECT_EQ(problem.hessian_cols(), cols);
  for (size_t k = 0; k < rows.size(); ++k) EXPECT_GE(rows[k], cols[k]);

  Eigen::VectorXd x(5), lambda(3);
  x << 0.3, -0.7, 0.4, 1.1, -0.2;
  lambda << 0.7, -1.3, 2.1;
  const double sigma = 0.6;
  Eigen::VectorXd values(rows.size());
  problem.EvaluateHessian(x, sigma, lambda, values);
  Eigen::MatrixXd hessian = Eigen::MatrixXd::Zero(5, 5);
  for (size_t k = 0; k < rows.size(); ++k) {
    hessian(rows[k], cols[k]) = values[k];
    hessian(cols[k], rows[k]) = values[k];
  }
  // Central differences of the gradient of the Lagrangian sigma f + lambda' g.
  auto lagrangian_gradient = [&](const Eigen::VectorXd& point) {
    Eigen::VectorXd gradient;
    problem.EvaluateCost(point, &gradient);
    return Eigen::VectorXd(sigma * gradient + DenseJacobian(problem, point).transpose() * lambda);
  };
  const double h = 1e-6;
  for (int j = 0; j < 5; ++j) {
    Eigen::VectorXd xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    const Eigen::VectorXd column = (lagrangian_gradient(xp) - lagrangian_gradient(xm)) / (2 * h);
    EXPECT_LT((column - hessian.col(j)).norm(), 1e-7) << "column " << j;
  }
  EXPECT_DOUBLE_EQ(values[3], sigma * 2.0 + 2.0 * lambda[1]);  // (1,1) merged
}

TEST(Problem, MaxViolation) {
  Problem problem = testing::MakeHandProblem();
  problem.Finalize();
  Eigen::VectorXd x(5);
  x << 0.3, -0.7, 0.4, 1.1, -0.2;
  // g = [0.33 in [0,1], 0.29 <= 2, -0.28 == 0.5] -> 0.78; x within bounds.
  EXPECT_NEAR(problem.MaxViolation(x), 0.78, 1e-12);
  x[4] = 3.5;  // b[2] over its upper bound 3 by 0.5; g1 = 0.49 + 3.5 = 3.99 > 2 by 1.99.
  EXPECT_NEAR(problem.MaxViolation(x), 1.99, 1e-12);
  x[0] = kNaN;
  EXPECT_EQ(problem.MaxViolation(x), kInf);
}

TEST(Problem, EvaluationPreconditions) {
  Problem problem = testing::MakeHandProblem();
  Eigen::VectorXd g(3);
  EXPECT_THROW(problem.EvaluateConstraints(Eigen::VectorXd::Zero(5), g), std::logic_error);
  problem.Finalize();
  EXPECT_INVALID(problem.EvaluateConstraints(Eigen::VectorXd::Zero(4), g), "x has size 4");
  // Adding a block after Finalize requires a new Finalize, which is allowed.
  problem.AddVariableBlock(VariableBlock::Free("c", 1));
  EXPECT_FALSE(problem.finalized());
  problem.Finalize();
  EXPECT_EQ(problem.num_variables(), 6);
}

/// Records the order of Update calls and the value it saw.
class RecordingComputation : public SharedComputation {
 public:
  RecordingComputation(int id, std::vector<int>* log, int size = 2)
      : id_(id), size_(size), log_(log) {}
  std::string kind() const override { return "recording"; }
  std::vector<int> block_sizes() const override { return {size_}; }
  void Update(const BlockValues& x, DerivativeLevel level) override {
    log_->push_back(id_);
    last_a0 = x[0][0];
    last_level = level;
  }
  double last_a0 = 0.0;
  DerivativeLevel last_level = DerivativeLevel::kValues;

 private:
  int id_;
  int size_;
  std::vector<int>* log_;
};

TEST(Problem, SharedComputationsUpdatedOnceInOrder) {
  Problem problem = testing::MakeHandProblem();
  std::vector<int> log;
  log.reserve(16);
  auto first = std::make_shared<RecordingComputation>(1, &log);
  auto second = std::make_shared<RecordingComputation>(2, &log);
  problem.AddSharedComputation(first, {0});
  problem.AddSharedComputation(second, {0});
  problem.Finalize();
  Eigen::VectorXd x = Eigen::VectorXd::Constant(5, 0.25), g(3);
  Eigen::VectorXd values(problem.jacobian_rows().size());
  problem.EvaluateConstraints(x, g);
  EXPECT_EQ(log, (std::vector<int>{1, 2}));
  EXPECT_EQ(first->last_level, DerivativeLevel::kValues);
  // Same x, a higher level: updated once more; the same x and level again: not updated.
  problem.EvaluateJacobian(x, values);
  problem.EvaluateCost(x, nullptr);
  problem.EvaluateConstraints(x, g);
  EXPECT_EQ(log, (std::vector<int>{1, 2, 1, 2}));
  EXPECT_EQ(first->last_level, DerivativeLevel::kFirst);
  EXPECT_EQ(first->last_a0, 0.25);
  x[0] = 0.5;
  problem.EvaluateCost(x, nullptr);
  EXPECT_EQ(log, (std::vector<int>{1, 2, 1, 2, 1, 2}));
  EXPECT_EQ(second->last_a0, 0.5);
  EXPECT_EQ(problem.num_shared_updates(), 6);
  EXPECT_INVALID(problem.AddSharedComputation(first, {1}), "size 3");
}

TEST(Problem, SharedComputationsUpdatedOnlyWhenTheirBlocksChange) {
  Problem problem = testing::MakeHandProblem();  // blocks a (size 2), b (size 3)
  std::vector<int> log;
  log.reserve(16);
  problem.AddSharedComputation(std::make_shared<RecordingComputation>(1, &log), {0});
  problem.AddSharedComputation(std::make_shared<RecordingComputation>(2, &log, 3), {1});
  problem.Finalize();
  Eigen::VectorXd x = Eigen::VectorXd::Constant(5, 0.25), g(3);
  problem.EvaluateConstraints(x, g);
  EXPECT_EQ(log, (std::vector<int>{1, 2}));
  x[3] = 0.75;  // only block b moves
  problem.EvaluateConstraints(x, g);
  EXPECT_EQ(log, (std::vector<int>{1, 2, 2}));
  x[1] = -0.5;  // only block a moves
  problem.EvaluateConstraints(x, g);
  EXPECT_EQ(log, (std::vector<int>{1, 2, 2, 1}));
  // A NaN never compares equal: a NaN entry is recomputed at every evaluation.
  x[0] = std::numeric_limits<double>::quiet_NaN();
  problem.EvaluateConstraints(x, g);
  problem.EvaluateConstraints(x, g);
  EXPECT_EQ(log, (std::vector<int>{1, 2, 2, 1, 1, 1}));
}

TEST(Problem, UnitQuaternionOffsets) {
  Problem problem;
  problem.AddVariableBlock(VariableBlock::Free("p", 3));
  VariableBlock pose = VariableBlock::Free("pose", 11);
  pose.unit_quaternions = {7, 0};
  problem.AddVariableBlock(pose);
  problem.Finalize();
  EXPECT_EQ(problem.unit_quaternion_offsets(), (std::vector<int>{3, 10}));
}

}  // namespace
}  // namespace wbp

namespace wbp {
namespace {

/// One row sqrt(x0) over a block of size 1 (NaN for x0 < 0), without a Hessian.
class SqrtRow : public ConstraintBlock {
 public:
  SqrtRow() : ConstraintBlock("sqrt_row") {}
  int num_rows() const override { return 1; }
  std::vector<int> block_sizes() const override { return {1}; }
  Eigen::VectorXd lower_bounds() const override { return Eigen::VectorXd::Zero(1); }
  Eigen::VectorXd upper_bounds() const override { return Eigen::VectorXd::Ones(1); }
  std::vector<SparsityPattern> jacobian_structure() const override {
    return {SparsityPattern::Dense(1, 1)};
  }
  void Evaluate(const TermContext& x, Eigen::Ref<Eigen::VectorXd> g,
                const BlockOutputs* jacobian) const override {
    g[0] = std::sqrt(x[0][0]);
    if (jacobian) (*jacobian)[0][0] = 0.5 / std::sqrt(x[0][0]);
  }
};

TEST(Problem, DescribeNonFiniteNamesTermRowAndVariable) {
  Problem problem = testing::MakeHandProblem();
  const BlockId s = problem.AddVariableBlock(VariableBlock::Free("s", 1));
  problem.AddConstraint(std::make_shared<SqrtRow>(), {s});
  problem.Finalize();
  EXPECT_FALSE(problem.has_exact_hessian());  // SqrtRow has no Hessian.
  Eigen::VectorXd x = Eigen::VectorXd::Constant(6, 0.5);
  EXPECT_EQ(problem.DescribeNonFinite(x), "");
  x[5] = -1.0;
  EXPECT_EQ(problem.DescribeNonFinite(x), "constraint 'sqrt_row' row 'sqrt_row[0]': value is nan");
  x[5] = 0.0;  // sqrt(0) = 0 is finite, its derivative is not.
  EXPECT_EQ(problem.DescribeNonFinite(x),
            "constraint 'sqrt_row' row 'sqrt_row[0]': Jacobian entry for 's[0]' is infinite");
  x[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(problem.DescribeNonFinite(x), "variable 'a[1]' is nan");
}

}  // namespace
}  // namespace wbp

namespace wbp {
namespace {

/// A shared computation holding the sum of its block (kind "block_sum").
class BlockSum : public SharedComputation {
 public:
  static constexpr const char* kKind = "block_sum";
  explicit BlockSum(int size) : size_(size) {}
  std::string kind() const override { return kKind; }
  std::vector<int> block_sizes() const override { return {size_}; }
  void Update(const BlockValues& x, DerivativeLevel) override { sum = x[0].sum(); }
  double sum = 0.0;

 private:
  int size_;
};

/// Another kind with the same block size, to test type checks.
class OtherComputation : public BlockSum {
 public:
  using BlockSum::BlockSum;
  std::string kind() const override { return "other"; }
};

/// g = [sum(a) * scale], reading the BlockSum of its block; counts its evaluations in its
/// per-binding workspace.
class SumRow : public ConstraintBlock {
 public:
  explicit SumRow(double scale, double upper = 1.0)
      : ConstraintBlock("sum_row"), scale_(scale), upper_(upper) {}
  int num_rows() const override { return 1; }
  std::vector<int> block_sizes() const override { return {2}; }
  Eigen::VectorXd lower_bounds() const override { return Eigen::VectorXd::Zero(1); }
  Eigen::VectorXd upper_bounds() const override { return Eigen::VectorXd::Constant(1, upper_); }
  std::vector<SparsityPattern> jacobian_structure() const override {
    return {SparsityPattern::Dense(1, 2)};
  }
  std::vector<SharedInput> shared_inputs() const override {
    return {SharedInput::Of<BlockSum>({0})};
  }
  struct Data : TermData {
    int evaluations = 0;
  };
  std::unique_ptr<TermData> CreateData() const override { return std::make_unique<Data>(); }
  void Evaluate(const TermContext& x, Eigen::Ref<Eigen::VectorXd> g,
                const BlockOutputs* jacobian) const override {
    ++x.data<Data>().evaluations;
    g[0] = scale_ * x.shared<BlockSum>(0).sum;
    if (jacobian) (*jacobian)[0].setConstant(scale_);
  }

 private:
  double scale_;
  double upper_;
};

TEST(ProblemBindings, SharedInputsAreBoundByKindAndBlock) {
  Problem problem;
  const BlockId a = problem.AddVariableBlock(VariableBlock::Free("a", 2, Eigen::Vector2d(1, 2)));
  const BlockId b = problem.AddVariableBlock(VariableBlock::Free("b", 2, Eigen::Vector2d(3, 4)));
  auto constraint = std::make_shared<SumRow>(2.0);
  // No BlockSum on a yet: a clear error naming the kind and the block.
  EXPECT_INVALID(problem.AddConstraint(constraint, {a}),
                 "shared input 0 ('block_sum'): no 'block_sum' is bound to ('a')");
  problem.AddSharedComputation(std::make_shared<OtherComputation>(2), {a});
  EXPECT_INVALID(problem.AddConstraint(constraint, {a}), "no 'block_sum' is bound to ('a')");
  const SharedId sum_a = problem.AddSharedComputation(std::make_shared<BlockSum>(2), {a});
  const SharedId sum_b = problem.AddSharedComputation(std::make_shared<BlockSum>(2), {b});
  // Explicit binding to the wrong block or the wrong kind is an error when built.
  EXPECT_INVALID(problem.AddConstraint(constraint, {a}, {sum_b}),
                 "is bound to ('b'), the term requires it on ('a')");
  EXPECT_INVALID(problem.AddConstraint(constraint, {a}, {SharedId{0}}), "is a 'other'");
  EXPECT_INVALID(problem.AddConstraint(constraint, {a}, {sum_a, sum_b}), "declares 1");
  // One evaluator bound twice: each binding reads its own block's computation.
  const ConstraintId on_a = problem.AddConstraint(constraint, {a});
  const ConstraintId on_b = problem.AddConstraint(constraint, {b}, {sum_b});
  EXPECT_EQ(on_a.index, 0);
  EXPECT_EQ(on_b.index, 1);
  EXPECT_EQ(problem.constraints()[1].shared[0].index, sum_b.index);
  problem.Finalize();
  Eigen::VectorXd g(2);
  problem.EvaluateConstraints(problem.x_initial(), g);
  EXPECT_DOUBLE_EQ(g[0], 6.0);
  EXPECT_DOUBLE_EQ(g[1], 14.0);
  EXPECT_EQ(problem.constraint_row_name(1), "sum_row[0] @b");
  // A second shared computation of the same kind on a: the implicit binding is ambiguous.
  problem.AddSharedComputation(std::make_shared<BlockSum>(2), {a});
  EXPECT_INVALID(problem.AddConstraint(constraint, {a}), "more than one 'block_sum'");
}

/// g = [number of evaluations of this binding so far], counted in its per-binding workspace.
class CountingRow : public ConstraintBlock {
 public:
  CountingRow() : ConstraintBlock("counting_row") {}
  int num_rows() const override { return 1; }
  std::vector<int> block_sizes() const override { return {2}; }
  Eigen::VectorXd lower_bounds() const override { return Eigen::VectorXd::Zero(1); }
  Eigen::VectorXd upper_bounds() const override { return Eigen::VectorXd::Zero(1); }
  std::vector<SparsityPattern> jacobian_structure() const override { return {SparsityPattern()}; }
  struct Data : TermData {
    int evaluations = 0;
  };
  std::unique_ptr<TermData> CreateData() const override { return std::make_unique<Data>(); }
  void Evaluate(const TermContext& x, Eigen::Ref<Eigen::VectorXd> g,
                const BlockOutputs*) const override {
    g[0] = ++x.data<Data>().evaluations;
  }
};

TEST(ProblemBindings, EachBindingHasItsOwnWorkspace) {
  Problem problem;
  const BlockId a = problem.AddVariableBlock(VariableBlock::Free("a", 2));
  const BlockId b = problem.AddVariableBlock(VariableBlock::Free("b", 2));
  auto constraint = std::make_shared<CountingRow>();
  problem.AddConstraint(constraint, {a});
  problem.AddConstraint(constraint, {b});
  problem.Finalize();
  Eigen::VectorXd g(2), x = Eigen::VectorXd::Ones(4);
  problem.EvaluateConstraintTerm(ConstraintId{1}, x, g.head(1), nullptr);
  EXPECT_EQ(g[0], 1.0);
  problem.EvaluateConstraintTerm(ConstraintId{1}, x, g.head(1), nullptr);
  EXPECT_EQ(g[0], 2.0);
  problem.EvaluateConstraints(x, g);
  EXPECT_EQ(g[0], 1.0);  // binding 0: its first evaluation
  EXPECT_EQ(g[1], 3.0);  // binding 1: its third
}

TEST(ProblemUpdates, BoundsAndEvaluatorsChangeWithoutNewFinalize) {
  Problem problem;
  const BlockId a = problem.AddVariableBlock(VariableBlock::Free("a", 2, Eigen::Vector2d(1, 2)));
  problem.AddSharedComputation(std::make_shared<BlockSum>(2), {a});
  const ConstraintId id = problem.AddConstraint(std::make_shared<SumRow>(1.0), {a});
  problem.Finalize();
  problem.SetConstraintBounds(id, Eigen::VectorXd::Constant(1, -5.0),
                              Eigen::VectorXd::Constant(1, 5.0));
  EXPECT_TRUE(problem.finalized());
  EXPECT_EQ(problem.g_lower()[0], -5.0);
  EXPECT_EQ(problem.g_upper()[0], 5.0);
  EXPECT_INVALID(problem.SetConstraintBounds(id, Eigen::VectorXd::Constant(1, 1.0),
                                             Eigen::VectorXd::Constant(1, 0.0)),
                 "lower bound");
  EXPECT_INVALID(problem.SetConstraintBounds(ConstraintId{3}, Eigen::VectorXd::Zero(1),
                                             Eigen::VectorXd::Zero(1)),
                 "constraint id 3 does not exist");
  problem.SetVariableBounds(a, Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, 1));
  EXPECT_EQ(problem.x_upper()[1], 1.0);
  problem.SetInitialValues(a, Eigen::Vector2d(0.5, 0.25));
  EXPECT_EQ(problem.x_initial()[1], 0.25);
  EXPECT_INVALID(problem.SetInitialValues(a, Eigen::Vector2d(kNaN, 0.0)), "finite");
  // A new target: the same structure, new values and bounds, no new Finalize.
  problem.ReplaceConstraint(id, std::make_shared<SumRow>(3.0, 7.0));
  EXPECT_TRUE(problem.finalized());
  EXPECT_EQ(problem.g_upper()[0], 7.0);
  Eigen::VectorXd g(1);
  problem.EvaluateConstraints(Eigen::Vector2d(1, 1), g);
  EXPECT_DOUBLE_EQ(g[0], 6.0);
  auto other = std::make_shared<ConfigurableConstraint>("other");
  other->patterns = {SparsityPattern()};
  other->patterns[0].Add(0, 1);
  EXPECT_INVALID(problem.ReplaceConstraint(id, other), "Jacobian pattern for block 'a' differs");
  other->patterns = {SparsityPattern::Dense(1, 2)};
  EXPECT_INVALID(problem.ReplaceConstraint(id, other), "shared inputs differ");
}

}  // namespace
}  // namespace wbp
