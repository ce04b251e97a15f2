// Checks the shared test problems themselves: exact derivatives (against central differences at
// the start, the optimum and random points) and published optima that are feasible and have
// the published cost.
#include "tests/nlp/test_problems.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <random>

#include "core/nlp/derivative_checker.h"

namespace wbp::testing {
namespace {

/// A random point near `center` (each entry +-0.3 * max(1, |center_i|)); quaternions
/// are re-normalized. The NaN problem keeps x > 0 (its domain).
Eigen::VectorXd RandomPointNear(TestProblem& test, const Eigen::VectorXd& center, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> uniform(-0.3, 0.3);
  Eigen::VectorXd x = center;
  for (int i = 0; i < x.size(); ++i) x[i] += uniform(random) * std::max(1.0, std::abs(x[i]));
  for (int offset : test.problem.unit_quaternion_offsets()) x.segment<4>(offset).normalize();
  if (test.name == "nan_evaluation") x = x.cwiseAbs();
  return x;
}

class TestProblemDerivatives : public ::testing::TestWithParam<std::string> {};

TEST_P(TestProblemDerivatives, MatchCentralDifferences) {
  TestProblem test = MakeTestProblem(GetParam());
  test.problem.Finalize();
  EXPECT_TRUE(test.problem.has_exact_hessian());
  std::vector<Eigen::VectorXd> points{test.problem.x_initial()};
  if (test.x_star.size() > 0) points.push_back(test.x_star);
  for (unsigned seed = 1; seed <= 3; ++seed)
    points.push_back(RandomPointNear(test, test.problem.x_initial(), seed));
  for (const Eigen::VectorXd& x : points) {
    const DerivativeCheckResult result = CheckProblemDerivatives(test.problem, x);
    EXPECT_TRUE(result.passed) << test.name << " at " << x.transpose() << "\n" << result.Report();
    EXPECT_TRUE(result.hessian_checked);
  }
}

INSTANTIATE_TEST_SUITE_P(AllProblems, TestProblemDerivatives,
                         ::testing::ValuesIn(TestProblemNames()));

TEST(TestProblems, PublishedOptimaAreFeasibleWithPublishedCost) {
  for (const std::string& name : TestProblemNames()) {
    TestProblem test = MakeTestProblem(name);
    if (test.expected != ExpectedOutcome::kOptimum) continue;
    test.problem.Finalize();
    ASSERT_EQ(test.x_star.size(), test.problem.num_variables()) << name;
    // The published x* has 8-9 digits: constraints hold to ~1e-7.
    EXPECT_LT(test.problem.MaxViolation(test.x_star), 2e-7) << name;
    const double cost = test.problem.EvaluateCost(test.x_star, nullptr);
    EXPECT_NEAR(cost, test.f_star, 1e-7 * std::max(1.0, std::abs(test.f_star))) << name;
    EXPECT_EQ(DistanceToOptimum(test, test.x_star), 0.0);
  }
}

TEST(TestProblems, QuaternionOptimumMatchesDavenportEigenvector) {
  TestProblem test = MakeQuaternionAlignment();
  test.problem.Finalize();
  EXPECT_NEAR(test.x_star.norm(), 1.0, 1e-12);
  // f(q) = c - 2 q'Kq with K = -H/4: the optimum is the eigenvector of K's largest eigenvalue.
  Eigen::VectorXd hessian(test.problem.hessian_rows().size());
  test.problem.EvaluateHessian(test.x_star, 1.0, Eigen::VectorXd(), hessian);
  Eigen::Matrix4d k = Eigen::Matrix4d::Zero();
  for (int e = 0; e < hessian.size(); ++e) {
    k(test.problem.hessian_rows()[e], test.problem.hessian_cols()[e]) = -hessian[e] / 4.0;
    k(test.problem.hessian_cols()[e], test.problem.hessian_rows()[e]) = -hessian[e] / 4.0;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eigen(k);
  const Eigen::Vector4d q = eigen.eigenvectors().col(3);
  EXPECT_LT(DistanceToOptimum(test, q), 1e-9);
  // No random unit quaternion does better.
  std::mt19937 random(3);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::Vector4d other(normal(random), normal(random), normal(random), normal(random));
    other.normalize();
    EXPECT_GE(test.problem.EvaluateCost(other, nullptr), test.f_star - 1e-12);
  }
  // Sign: q and -q are the same rotation.
  EXPECT_EQ(DistanceToOptimum(test, -test.x_star), 0.0);
}

TEST(TestProblems, PendulumIsBanded) {
  const int knots = 11;
  TestProblem test = MakePendulumSwingUp(knots, 2.0);
  test.problem.Finalize();
  EXPECT_EQ(test.problem.num_variables(), 3 * knots);
  EXPECT_EQ(test.problem.num_constraints(), 2 * (knots - 1));
  EXPECT_EQ(test.problem.jacobian_rows().size(), 10u * (knots - 1));
  for (size_t k = 0; k < test.problem.jacobian_rows().size(); ++k) {
    const int interval = test.problem.jacobian_rows()[k] / 2;
    const int knot = test.problem.jacobian_cols()[k] / 3;
    EXPECT_TRUE(knot == interval || knot == interval + 1);
  }
  EXPECT_EQ(test.problem.constraint_row_name(3), "dynamics_1[omega]");
  EXPECT_EQ(test.problem.x_lower()[3 * (knots - 1)], std::acos(-1.0));  // theta_N fixed at pi
  EXPECT_THROW(MakePendulumSwingUp(1, 1.0), std::invalid_argument);
  EXPECT_THROW(MakeTestProblem("hs999"), std::invalid_argument);
}

}  // namespace
}  // namespace wbp::testing
