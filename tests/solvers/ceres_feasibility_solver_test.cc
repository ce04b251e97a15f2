#include "solvers/ceres/ceres_feasibility_solver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "tests/solvers/solver_test_problems.h"

namespace wbp {
namespace {

// Ceres only looks for feasibility: these tests assert feasibility, never optimality.

TEST(CeresFeasibilitySolverTest, FindsAFeasiblePointOfHs71) {
  Problem problem = solvers_testing::MakeHs71Problem();
  CeresFeasibilityOptions options;
  const SolveResult result = CeresFeasibilitySolver(options).Solve(problem);
  ASSERT_EQ(result.status, SolveStatus::kSolved) << result.message;
  EXPECT_LE(result.max_violation, options.feasibility_tolerance);
  EXPECT_LE(problem.MaxViolation(result.x), options.feasibility_tolerance);
  EXPECT_NEAR(result.x.squaredNorm(), 40.0, 1e-6);
  EXPECT_GE(result.x.prod(), 25.0 - 1e-6);
  EXPECT_TRUE((result.x.array() >= 1.0).all() && (result.x.array() <= 5.0).all());
  EXPECT_GT(result.iterations, 0);
  EXPECT_EQ(result.solver, "ceres");
}

TEST(CeresFeasibilitySolverTest, WithoutPullAlsoFeasible) {
  Problem problem = solvers_testing::MakeHs71Problem();
  CeresFeasibilityOptions options;
  options.pull_weight = 0.0;
  options.linear_solver = "dense_qr";
  const SolveResult result = CeresFeasibilitySolver(options).Solve(problem);
  ASSERT_EQ(result.status, SolveStatus::kSolved) << result.message;
  EXPECT_LE(problem.MaxViolation(result.x), options.feasibility_tolerance);
}

TEST(CeresFeasibilitySolverTest, PullKeepsTheAnswerNearTheSeed) {
  // Only sum(x) = n - 1 constrains x: the nearest feasible point to the seed -1.2 * ones
  // moves every coordinate by the same amount.
  const int n = 6;
  Problem problem = solvers_testing::MakeConstrainedRosenbrockProblem(n);
  CeresFeasibilityOptions options;
  options.pull_weight = 1e-2;
  const SolveResult result = CeresFeasibilitySolver(options).Solve(problem);
  ASSERT_EQ(result.status, SolveStatus::kSolved) << result.message;
  EXPECT_NEAR(result.x.sum(), n - 1.0, 1e-6);
  const double expected = -1.2 + (n - 1.0 + 1.2 * n) / n;
  for (int i = 0; i < n; ++i) EXPECT_NEAR(result.x[i], expected, 1e-6) << i;
}

TEST(CeresFeasibilitySolverTest, WithoutPullTheStepsAreMinimumNorm) {
  // Identity-damped Levenberg steps are minimum-norm corrections: on the linear constraint
  // sum(x) = n - 1 the answer is the projection of the seed even without the pull.
  const int n = 6;
  Problem problem = solvers_testing::MakeConstrainedRosenbrockProblem(n);
  CeresFeasibilityOptions options;
  options.pull_weight = 0.0;
  const SolveResult result = CeresFeasibilitySolver(options).Solve(problem);
  ASSERT_EQ(result.status, SolveStatus::kSolved) << result.message;
  const double expected = -1.2 + (n - 1.0 + 1.2 * n) / n;
  for (int i = 0; i < n; ++i) EXPECT_NEAR(result.x[i], expected, 1e-6) << i;
}

TEST(CeresFeasibilitySolverTest, UnitQuaternionOnManifold) {
  Problem problem = solvers_testing::MakeQuaternionProblem();
  const SolveResult result = CeresFeasibilitySolver().Solve(problem);
  ASSERT_EQ(result.status, SolveStatus::kSolved) << result.message;
  EXPECT_NEAR(result.x.head<4>().norm(), 1.0, 1e-12);
  EXPECT_GE(result.x[1], 0.5 - 1e-6);
}

TEST(CeresFeasibilitySolverTest, BoundsOnlyProblemIsFeasibleAtTheSeed) {
  Problem problem = solvers_testing::MakeBoundedQuadraticProblem();
  const SolveResult result = CeresFeasibilitySolver().Solve(problem);
  ASSERT_EQ(result.status, SolveStatus::kSolved) << result.message;
  EXPECT_EQ(result.iterations, 0);
  EXPECT_EQ(result.x, Eigen::Vector2d(1.0, 1.0));
}

TEST(CeresFeasibilitySolverTest, SeedOutsideTheBoundsIsClamped) {
  Problem problem = solvers_testing::MakeBoundedQuadraticProblem();
  const SolveResult result = CeresFeasibilitySolver().Solve(problem, Eigen::Vector2d(-1.0, 5.0));
  ASSERT_EQ(result.status, SolveStatus::kSolved) << result.message;
  EXPECT_EQ(result.x, Eigen::Vector2d(0.0, 2.0));
}

TEST(CeresFeasibilitySolverTest, InfeasibleProblemIsReportedInfeasible) {
  Problem problem = solvers_testing::MakeInfeasibleProblem();
  const SolveResult result = CeresFeasibilitySolver().Solve(problem);
  EXPECT_EQ(result.status, SolveStatus::kInfeasible) << result.message;
  EXPECT_GT(result.max_violation, 0.1);
  EXPECT_TRUE(result.message.find("disc") != std::string::npos ||
              result.message.find("far_half_plane") != std::string::npos)
      << result.message;
}

TEST(CeresFeasibilitySolverTest, IterationLimit) {
  Problem problem = solvers_testing::MakeHs71Problem();
  CeresFeasibilityOptions options;
  options.max_iterations = 1;
  const SolveResult result = CeresFeasibilitySolver(options).Solve(problem);
  EXPECT_EQ(result.status, SolveStatus::kIterationLimit) << result.message;
  EXPECT_EQ(result.iterations, 1);
}

TEST(CeresFeasibilitySolverTest, TimeLimit) {
  Problem problem = solvers_testing::MakeHs71Problem();
  CeresFeasibilityOptions options;
  options.max_seconds = 1e-9;
  const SolveResult result = CeresFeasibilitySolver(options).Solve(problem);
  EXPECT_EQ(result.status, SolveStatus::kTimeLimit) << result.message;
}

TEST(CeresFeasibilitySolverTest, NanIsNumericalError) {
  Problem problem = solvers_testing::MakeNanProblem();
  const SolveResult result = CeresFeasibilitySolver().Solve(problem);
  EXPECT_EQ(result.status, SolveStatus::kNumericalError) << result.message;
  EXPECT_NE(result.message.find("log_x"), std::string::npos) << result.message;
}

TEST(CeresFeasibilitySolverTest, CallbackCancels) {
  Problem problem = solvers_testing::MakeHs71Problem();
  CeresFeasibilityOptions options;
  int calls = 0;
  options.callback = [&calls](const IterationInfo&) {
    ++calls;
    return false;
  };
  const SolveResult result = CeresFeasibilitySolver(options).Solve(problem);
  EXPECT_EQ(result.status, SolveStatus::kCancelled) << result.message;
  EXPECT_EQ(calls, 1);
}

TEST(CeresFeasibilitySolverTest, OptionsValidate) {
  std::string error;
  CeresFeasibilityOptions options;
  EXPECT_TRUE(options.Validate(&error)) << error;
  options.linear_solver = "cholmod";
  EXPECT_FALSE(options.Validate(&error));
  EXPECT_NE(error.find("linear_solver"), std::string::npos);
  options = CeresFeasibilityOptions();
  options.pull_weight = -1.0;
  EXPECT_FALSE(options.Validate(&error));
  Problem problem = solvers_testing::MakeHs71Problem();
  EXPECT_EQ(CeresFeasibilitySolver(options).Solve(problem).status, SolveStatus::kInvalidProblem);
}

TEST(CeresFeasibilitySolverTest, TwoSolvesInTwoThreads) {
  // Repeated solves in both threads so that they really overlap; each thread checks its own
  // answers.
  constexpr int kSolvesPerThread = 20;
  int solved[2] = {0, 0};
  std::thread threads[2];
  for (int t = 0; t < 2; ++t)
    threads[t] = std::thread([t, &solved] {
      for (int i = 0; i < kSolvesPerThread; ++i) {
        Problem problem =
            t == 0 ? solvers_testing::MakeHs71Problem() : solvers_testing::MakeQuaternionProblem();
        const SolveResult result = CeresFeasibilitySolver().Solve(problem);
        if (result.status == SolveStatus::kSolved &&
            problem.MaxViolation(result.x) <= CommonSolverOptions().feasibility_tolerance)
          ++solved[t];
      }
    });
  for (std::thread& thread : threads) thread.join();
  EXPECT_EQ(solved[0], kSolvesPerThread);
  EXPECT_EQ(solved[1], kSolvesPerThread);
}

}  // namespace
}  // namespace wbp
