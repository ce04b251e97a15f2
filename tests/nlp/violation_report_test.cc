#include "core/nlp/violation_report.h"

#include <gtest/gtest.h>

#include "tests/nlp/hand_problem.h"

namespace wbp {
namespace {

TEST(ViolationReport, NamesViolatedRowsAndBounds) {
  Problem problem = testing::MakeHandProblem();
  Eigen::VectorXd x(5);
  // g = [a0 b1, a1^2 + b2, b0 a1] = [0.33, 3.99, 0.4 * -0.7 = -0.28]; bounds [0,1], <= 2, == 0.5.
  x << 0.3, -0.7, 0.4, 1.1, 3.5;  // b[2] = 3.5 > upper 3.
  const ViolationReport report = MakeViolationReport(problem, x, 1e-6);
  EXPECT_FALSE(report.feasible());
  EXPECT_NEAR(report.max_violation, 1.99, 1e-12);
  EXPECT_NEAR(report.max_constraint_violation, 1.99, 1e-12);
  EXPECT_NEAR(report.max_bound_violation, 0.5, 1e-12);
  ASSERT_EQ(report.blocks.size(), 2u);
  EXPECT_EQ(report.blocks[0].name, "c1");
  EXPECT_NEAR(report.blocks[0].max_violation, 1.99, 1e-12);
  ASSERT_EQ(report.blocks[0].worst_rows.size(), 1u);
  EXPECT_EQ(report.blocks[0].worst_rows[0].name, "c1[1]");
  EXPECT_EQ(report.blocks[1].worst_rows[0].name, "c2_product");
  EXPECT_NEAR(report.blocks[1].worst_rows[0].violation, 0.78, 1e-12);
  ASSERT_EQ(report.worst_rows.size(), 2u);
  EXPECT_EQ(report.worst_rows[0].name, "c1[1]");
  EXPECT_EQ(report.worst_rows[1].name, "c2_product");
  ASSERT_EQ(report.variables_at_bounds.size(), 1u);
  EXPECT_EQ(report.variables_at_bounds[0].name, "b[2]");
  EXPECT_NEAR(report.variables_at_bounds[0].violation, 0.5, 1e-12);

  const std::string summary = report.Summary();
  EXPECT_NE(summary.find("c1[1] = 3.99 > upper 2 (by 1.99)"), std::string::npos) << summary;
  EXPECT_NE(summary.find("c2_product = -0.28 < lower 0.5 (by 0.78)"), std::string::npos) << summary;
  EXPECT_NE(summary.find("b[2] = 3.5 > upper 3 (by 0.5)"), std::string::npos) << summary;
  EXPECT_LT(summary.find("c1[1]"), summary.find("c2_product"));  // Worst first.
  const std::string text = report.ToText();
  EXPECT_NE(text.find("constraint 'c1' (rows 0..1): max violation 1.99"), std::string::npos)
      << text;
  EXPECT_NE(text.find("variables at or beyond their bounds"), std::string::npos) << text;
  EXPECT_EQ(report.max_violation, problem.MaxViolation(x));
}

TEST(ViolationReport, FeasiblePointAndLimits) {
  Problem problem = testing::MakeHandProblem();
  Eigen::VectorXd x(5);
  // a0 b1 = 0.5 in [0,1], a1^2 + b2 = 0.25 <= 2, b0 a1 = 0.5; b[0] = 1 sits at its bound.
  x << 0.25, 0.5, 1.0, 2.0, 0.0;
  const ViolationReport report = MakeViolationReport(problem, x, 1e-9);
  EXPECT_TRUE(report.feasible()) << report.ToText();
  EXPECT_TRUE(report.worst_rows.empty());
  ASSERT_EQ(report.variables_at_bounds.size(), 2u);  // b[0] = 1 and b[1] = 2 at upper bounds.
  EXPECT_EQ(report.variables_at_bounds[0].violation, 0.0);
  EXPECT_NE(report.Summary().find("no constraint or bound violated"), std::string::npos);
  EXPECT_THROW(MakeViolationReport(problem, Eigen::VectorXd::Zero(3)), std::invalid_argument);
}

TEST(ViolationReport, NaNRowIsInfinitelyViolated) {
  Problem problem = testing::MakeHandProblem();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(5);
  x[0] = std::numeric_limits<double>::quiet_NaN();
  const ViolationReport report = MakeViolationReport(problem, x);
  EXPECT_EQ(report.max_violation, std::numeric_limits<double>::infinity());
  ASSERT_FALSE(report.worst_rows.empty());
  EXPECT_EQ(report.worst_rows[0].name, "c1[0]");
  EXPECT_NE(report.Summary().find("not a number"), std::string::npos) << report.Summary();
}

}  // namespace
}  // namespace wbp
