#include "core/nlp/derivative_checker.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "tests/nlp/hand_problem.h"

namespace wbp {
namespace {

/// True if some reported failing entry has this kind, row and column.
bool HasFailedEntry(const DerivativeCheckResult& result, DerivativeEntry::Kind kind,
                    const std::string& row, const std::string& column) {
  for (const DerivativeEntry& entry : result.worst)
    if (entry.kind == kind && entry.row == row && entry.column == column &&
        entry.normalized_error > 1.0)
      return true;
  return false;
}

Eigen::VectorXd RandomPoint(int n, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Eigen::VectorXd x(n);
  for (int i = 0; i < n; ++i) x[i] = uniform(random);
  return x;
}

TEST(DerivativeCheckOptions, Validate) {
  DerivativeCheckOptions options;
  std::string error;
  EXPECT_TRUE(options.Validate(&error)) << error;
  options.step = 0.0;
  EXPECT_FALSE(options.Validate(&error));
  EXPECT_NE(error.find("step"), std::string::npos);
  options = DerivativeCheckOptions();
  options.absolute_tolerance = -1.0;
  EXPECT_FALSE(options.Validate(&error));
  EXPECT_NE(error.find("absolute_tolerance"), std::string::npos);
  options = DerivativeCheckOptions();
  options.absolute_tolerance = options.relative_tolerance = 0.0;
  EXPECT_FALSE(options.Validate(&error));
  Problem problem = testing::MakeHandProblem();
  EXPECT_THROW(CheckProblemDerivatives(problem, Eigen::VectorXd::Zero(5), options),
               std::invalid_argument);
}

TEST(DerivativeChecker, CorrectHandProblemPasses) {
  Problem problem = testing::MakeHandProblem();
  for (unsigned seed : {1u, 2u, 3u}) {
    const DerivativeCheckResult result =
        CheckProblemDerivatives(problem, RandomPoint(5, seed), DerivativeCheckOptions());
    EXPECT_TRUE(result.passed) << result.Report();
    EXPECT_TRUE(result.hessian_checked);
    // 6 Jacobian entries + 5 gradient directions + Hessian rows with a declared entry.
    EXPECT_GE(result.num_checked, 6 + 5 + 6);
    EXPECT_EQ(result.num_failed, 0);
    EXPECT_LT(result.worst_absolute_error, 1e-7);
  }
}

/// c1 with a wrong d(c1[1])/d(a1) (3 a1 instead of 2 a1).
class WrongJacobian : public testing::HandConstraint1 {
 public:
  void Evaluate(const TermContext& x, Eigen::Ref<Eigen::VectorXd> g,
                const BlockOutputs* jacobian) const override {
    HandConstraint1::Evaluate(x, g, jacobian);
    if (jacobian) (*jacobian)[0][1] = 3.0 * x[0][1];
  }
};

TEST(DerivativeChecker, NamesWrongJacobianEntry) {
  const std::vector<VariableBlock> blocks{
      VariableBlock::Free("a", 2, Eigen::Vector2d(0.4, -0.8)),
      VariableBlock::Free("b", 3, Eigen::Vector3d(0.3, 0.9, -0.5))};
  EXPECT_TRUE(CheckConstraintDerivatives(testing::HandConstraint1(), blocks).passed);
  const DerivativeCheckResult result = CheckConstraintDerivatives(WrongJacobian(), blocks);
  EXPECT_FALSE(result.passed);
  EXPECT_TRUE(HasFailedEntry(result, DerivativeEntry::Kind::kJacobian, "c1[1]", "a[1]"))
      << result.Report();
  EXPECT_NE(result.Report().find("c1[1] / a[1]"), std::string::npos) << result.Report();
  EXPECT_NE(result.Report().find("FAILED"), std::string::npos);
  for (const DerivativeEntry& entry : result.worst)
    if (entry.kind == DerivativeEntry::Kind::kJacobian && entry.row == "c1[1]" &&
        entry.column == "a[1]") {
      EXPECT_NEAR(entry.absolute_error, 0.8, 1e-6);  // |3 a1 - 2 a1| = 0.8
    }
  // The Hessian check differentiates J' lambda, so the wrong entry shows there as well.
  EXPECT_GE(result.worst_absolute_error, 0.8 - 1e-6);
}

/// c1 without the declared entry d(c1[0])/d(b1), though c1[0] = a0 b1 depends on b1.
class MissingStructure : public testing::HandConstraint1 {
 public:
  std::vector<SparsityPattern> jacobian_structure() const override {
    SparsityPattern da, db;
    da.Add(0, 0);
    da.Add(1, 1);
    db.Add(1, 2);
    return {da, db};
  }
  void Evaluate(const TermContext& x, Eigen::Ref<Eigen::VectorXd> g,
                const BlockOutputs* jacobian) const override {
    const auto a = x[0];
    const auto b = x[1];
    g[0] = a[0] * b[1];
    g[1] = a[1] * a[1] + b[2];
    if (!jacobian) return;
    (*jacobian)[0][0] = b[1];
    (*jacobian)[0][1] = 2.0 * a[1];
    (*jacobian)[1][0] = 1.0;
  }
  bool has_hessian() const override { return false; }
};

TEST(DerivativeChecker, FindsMissingStructureEntry) {
  const std::vector<VariableBlock> blocks{
      VariableBlock::Free("a", 2, Eigen::Vector2d(0.4, -0.8)),
      VariableBlock::Free("b", 3, Eigen::Vector3d(0.3, 0.9, -0.5))};
  const DerivativeCheckResult result = CheckConstraintDerivatives(MissingStructure(), blocks);
  EXPECT_FALSE(result.passed);
  EXPECT_TRUE(
      HasFailedEntry(result, DerivativeEntry::Kind::kMissingJacobianStructure, "c1[0]", "b[1]"))
      << result.Report();
  EXPECT_FALSE(result.hessian_checked);
  ASSERT_FALSE(result.notes.empty());
}

/// c1 with a wrong Hessian entry d2(c1[0])/(da0 db1) (2 lambda0 instead of lambda0).
class WrongHessian : public testing::HandConstraint1 {
 public:
  void EvaluateHessian(const TermContext& x, const Eigen::Ref<const Eigen::VectorXd>& lambda,
                       const BlockOutputs& hessian) const override {
    HandConstraint1::EvaluateHessian(x, lambda, hessian);
    hessian[1][0] = 2.0 * lambda[0];
  }
};

TEST(DerivativeChecker, NamesWrongHessianEntry) {
  const std::vector<VariableBlock> blocks{
      VariableBlock::Free("a", 2, Eigen::Vector2d(0.4, -0.8)),
      VariableBlock::Free("b", 3, Eigen::Vector3d(0.3, 0.9, -0.5))};
  DerivativeCheckOptions options;
  options.lambda = Eigen::Vector2d(0.7, -0.4);
  const DerivativeCheckResult result = CheckConstraintDerivatives(WrongHessian(), blocks, options);
  EXPECT_FALSE(result.passed);
  // H(a0, b1) is wrong: row a0 of d(grad L)/d b1 and row b1 of d(grad L)/d a0.
  EXPECT_TRUE(HasFailedEntry(result, DerivativeEntry::Kind::kHessian, "d(grad L)/da[0]", "b[1]"))
      << result.Report();
  EXPECT_TRUE(HasFailedEntry(result, DerivativeEntry::Kind::kHessian, "d(grad L)/db[1]", "a[0]"))
      << result.Report();
  // The first derivatives are right: no Jacobian failure.
  for (const DerivativeEntry& entry : result.worst)
    if (entry.normalized_error > 1.0) {
      EXPECT_EQ(entry.kind, DerivativeEntry::Kind::kHessian);
    }
}

/// sin(s0) over a block of size 1, without a Hessian.
class SineRow : public ConstraintBlock {
 public:
  SineRow() : ConstraintBlock("sine_row") {}
  int num_rows() const override { return 1; }
  std::vector<int> block_sizes() const override { return {1}; }
  Eigen::VectorXd lower_bounds() const override { return Eigen::VectorXd::Zero(1); }
  Eigen::VectorXd upper_bounds() const override { return Eigen::VectorXd::Zero(1); }
  std::vector<SparsityPattern> jacobian_structure() const override {
    return {SparsityPattern::Dense(1, 1)};
  }
  void Evaluate(const TermContext& x, Eigen::Ref<Eigen::VectorXd> g,
                const BlockOutputs* jacobian) const override {
    g[0] = std::sin(x[0][0]);
    if (jacobian) (*jacobian)[0][0] = std::cos(x[0][0]);
  }
};

TEST(DerivativeChecker, ChecksHessiansOfTheTermsThatProvideThem) {
  for (bool wrong : {false, true}) {
    Problem problem;
    const BlockId a = problem.AddVariableBlock(VariableBlock::Free("a", 2));
    const BlockId b = problem.AddVariableBlock(VariableBlock::Free("b", 3));
    const BlockId s = problem.AddVariableBlock(VariableBlock::Free("s", 1));
    if (wrong)
      problem.AddConstraint(std::make_shared<WrongHessian>(), {a, b});
    else
      problem.AddConstraint(std::make_shared<testing::HandConstraint1>(), {a, b});
    problem.AddConstraint(std::make_shared<SineRow>(), {s});
    problem.Finalize();
    ASSERT_FALSE(problem.has_exact_hessian());
    const DerivativeCheckResult result = CheckProblemDerivatives(problem, RandomPoint(6, 4));
    EXPECT_TRUE(result.hessian_checked);
    EXPECT_EQ(result.passed, !wrong) << result.Report();
    ASSERT_EQ(result.notes.size(), 1u);
    EXPECT_NE(result.notes[0].find("constraint 'sine_row'"), std::string::npos) << result.notes[0];
  }
}

/// g = R(q) v with q a unit quaternion, written so that it is only meaningful ON the sphere:
/// it normalizes q first, while its Jacobian is that of the homogeneous formula R(q) (whose
/// radial derivative differs). A raw +-h check on q would fail; the manifold check passes.
class RotatedVector : public ConstraintBlock {
 public:
  explicit RotatedVector(bool wrong = false) : ConstraintBlock("rotated_v"), wrong_(wrong) {}
  int num_rows() const override { return 3; }
  std::vector<int> block_sizes() const override { return {4}; }
  Eigen::VectorXd lower_bounds() const override { return Eigen::Vector3d::Zero(); }
  Eigen::VectorXd upper_bounds() const override { return Eigen::Vector3d::Zero(); }
  std::vector<SparsityPattern> jacobian_structure() const override {
    return {SparsityPattern::Dense(3, 4)};
  }
  void Evaluate(const TermContext& x, Eigen::Ref<Eigen::VectorXd> g,
                const BlockOutputs* jacobian) const override {
    const Eigen::Vector4d q = x[0];
    const Eigen::Quaterniond unit = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
    g = unit * v_;
    if (!jacobian) return;
    // d(R v)/dq of R(q)v = (w^2 - u.u) v + 2 (u.v) u + 2 w u x v, u = (x, y, z).
    const double w = q[0];
    const Eigen::Vector3d u = q.tail<3>();
    auto j = jacobian->Dense(0, 3, 4);
    j.col(0) = 2.0 * w * v_ + 2.0 * u.cross(v_);
    Eigen::Matrix3d skew_v;
    skew_v << 0, -v_.z(), v_.y(), v_.z(), 0, -v_.x(), -v_.y(), v_.x(), 0;
    j.rightCols<3>() = -2.0 * v_ * u.transpose() + 2.0 * u.dot(v_) * Eigen::Matrix3d::Identity() +
                       2.0 * u * v_.transpose() - 2.0 * w * skew_v;
    if (wrong_) j(2, 1) += 0.5;
  }

 private:
  bool wrong_;
  Eigen::Vector3d v_{0.3, -1.2, 0.8};
};

TEST(DerivativeChecker, QuaternionPerturbedOnManifold) {
  const Eigen::Quaterniond q(Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.2, -0.5, 0.8).normalized()));
  VariableBlock block = VariableBlock::Free("q", 4, Eigen::Vector4d(q.w(), q.x(), q.y(), q.z()));
  block.unit_quaternions = {0};
  const DerivativeCheckResult result = CheckConstraintDerivatives(RotatedVector(), {block});
  EXPECT_TRUE(result.passed) << result.Report();
  EXPECT_EQ(result.num_checked, 9);  // 3 rows x 3 tangent directions.

  // Without the quaternion marking, raw +-h differences see the normalization and disagree.
  VariableBlock raw = block;
  raw.unit_quaternions.clear();
  EXPECT_FALSE(CheckConstraintDerivatives(RotatedVector(), {raw}).passed);

  // A wrong entry is caught and named by row and tangent direction.
  const DerivativeCheckResult wrong = CheckConstraintDerivatives(RotatedVector(true), {block});
  EXPECT_FALSE(wrong.passed);
  bool named = false;
  for (const DerivativeEntry& entry : wrong.worst)
    named |= entry.normalized_error > 1.0 && entry.row == "rotated_v[2]" &&
             entry.column.find("quaternion q[0] rot_") == 0;
  EXPECT_TRUE(named) << wrong.Report();
}

/// f = |R(q) a - b|^2 through the homogeneous formula, with its raw gradient (cost check on
/// the manifold).
class AlignmentCost : public CostTerm {
 public:
  AlignmentCost() : CostTerm("alignment") {}
  std::vector<int> block_sizes() const override { return {4}; }
  double Evaluate(const TermContext& x, const BlockOutputs* gradient) const override {
    const Eigen::Vector4d q = x[0];
    const double w = q[0];
    const Eigen::Vector3d u = q.tail<3>();
    const Eigen::Vector3d r = (w * w - u.dot(u)) * a_ + 2.0 * u.dot(a_) * u + 2.0 * w * u.cross(a_);
    if (gradient) {
      Eigen::Matrix<double, 3, 4> j;
      j.col(0) = 2.0 * w * a_ + 2.0 * u.cross(a_);
      Eigen::Matrix3d skew_a;
      skew_a << 0, -a_.z(), a_.y(), a_.z(), 0, -a_.x(), -a_.y(), a_.x(), 0;
      j.rightCols<3>() = -2.0 * a_ * u.transpose() + 2.0 * u.dot(a_) * Eigen::Matrix3d::Identity() +
                         2.0 * u * a_.transpose() - 2.0 * w * skew_a;
      (*gradient)[0] = 2.0 * j.transpose() * (r - b_);
    }
    return (r - b_).squaredNorm();
  }

 private:
  Eigen::Vector3d a_{1.0, 0.5, -0.3}, b_{-0.2, 0.9, 0.7};
};

TEST(DerivativeChecker, CostGradientOnManifold) {
  const Eigen::Quaterniond q(Eigen::AngleAxisd(-0.7, Eigen::Vector3d(1.0, 1.0, 0.3).normalized()));
  VariableBlock block = VariableBlock::Free("q", 4, Eigen::Vector4d(q.w(), q.x(), q.y(), q.z()));
  block.unit_quaternions = {0};
  const DerivativeCheckResult result = CheckCostDerivatives(AlignmentCost(), {block});
  EXPECT_TRUE(result.passed) << result.Report();
  EXPECT_EQ(result.num_checked, 3);
}

}  // namespace
}  // namespace wbp
