// The running cost of a trajectory knot (planning/trajectory_cost.h): value, exact gradient and
// Hessian against finite differences at a random point.

#include <gtest/gtest.h>

#include <random>

#include "core/nlp/derivative_checker.h"
#include "planning/trajectory_cost.h"

namespace wbp {
namespace {

TEST(KnotRunningCost, ValueGradientAndHessian) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto random = [&](int n) {
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i) v[i] = u(rng);
    return v;
  };
  std::vector<WeightedBlock> blocks = {{random(5), random(5).cwiseAbs()},
                                       {random(3), random(3).cwiseAbs()}};
  const KnotRunningCost cost("running", blocks);
  std::vector<VariableBlock> point = {
      VariableBlock::Free("h", 1, Eigen::VectorXd::Constant(1, 0.03)),
      VariableBlock::Free("a", 5, random(5)), VariableBlock::Free("b", 3, random(3))};
  double expected = 0.0;
  for (int b = 0; b < 2; ++b) {
    expected +=
        (blocks[b].weights.array() * (point[b + 1].initial - blocks[b].target).array().square())
            .sum();
  }
  Eigen::VectorXd x(9);
  x << point[0].initial, point[1].initial, point[2].initial;
  const int offsets[] = {0, 1, 6};
  const int sizes[] = {1, 5, 3};
  EXPECT_NEAR(cost.Evaluate(TermContext(BlockValues(x.data(), offsets, sizes, 3)), nullptr),
              0.03 * expected, 1e-15);
  const DerivativeCheckResult check = CheckCostDerivatives(cost, point);
  EXPECT_TRUE(check.passed) << check.Report();
  EXPECT_TRUE(check.hessian_checked);
  EXPECT_THROW(KnotRunningCost("bad", {{random(2), -Eigen::VectorXd::Ones(2)}}),
               std::invalid_argument);
}

}  // namespace
}  // namespace wbp
