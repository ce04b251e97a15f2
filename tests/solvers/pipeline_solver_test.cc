#include "solvers/pipeline_solver.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "tests/nlp/test_problems.h"
#include "tests/solvers/solver_test_problems.h"

namespace wbp {
namespace {

bool Built(const std::string& name) {
  const std::vector<std::string> available = AvailableSolvers();
  return std::find(available.begin(), available.end(), name) != available.end();
}

TEST(PipelineSolverTest, NullStageThrows) {
  EXPECT_THROW(PipelineSolver(nullptr, MakeSolver("ipopt")), std::invalid_argument);
}

TEST(PipelineSolverTest, CeresThenIpoptReportsBothStages) {
  if (!Built("ceres+ipopt")) GTEST_SKIP() << "ceres or ipopt not built";
  PipelineSolver solver(MakeSolver("ceres"), MakeSolver("ipopt"));
  EXPECT_EQ(solver.name(), "ceres+ipopt");
  Problem problem = solvers_testing::MakeHs71Problem();
  const SolveResult result = solver.Solve(problem);
  ASSERT_EQ(result.status, SolveStatus::kSolved) << result.message;
  EXPECT_NEAR(result.cost, solvers_testing::kHs71Optimum, 1e-6);
  ASSERT_EQ(solver.stage_results().size(), 2u);
  const SolveResult& ceres = solver.stage_results()[0];
  const SolveResult& ipopt = solver.stage_results()[1];
  EXPECT_EQ(ceres.status, SolveStatus::kSolved);
  EXPECT_EQ(result.iterations, ceres.iterations + ipopt.iterations);
  EXPECT_DOUBLE_EQ(result.wall_seconds, ceres.wall_seconds + ipopt.wall_seconds);
  EXPECT_NE(result.message.find("stage 1: ceres"), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("stage 2: ipopt"), std::string::npos) << result.message;
}

TEST(PipelineSolverTest, CancelledFirstStageSkipsTheSecond) {
  if (!Built("ceres+ipopt")) GTEST_SKIP() << "ceres or ipopt not built";
  CommonSolverOptions common;
  common.callback = [](const IterationInfo&) { return false; };
  PipelineSolver solver(MakeSolver("ceres", common), MakeSolver("ipopt", common));
  Problem problem = solvers_testing::MakeHs71Problem();
  const SolveResult result = solver.Solve(problem);
  EXPECT_EQ(result.status, SolveStatus::kCancelled) << result.message;
  EXPECT_EQ(solver.stage_results().size(), 1u);
}

// A poor but natural initial guess for the pendulum swing-up: the angle interpolated in
// degrees (0 .. 180) instead of radians, zero velocity and torque. SLSQP from it converges to
// an infeasible point (its line search on the merit function stalls far from the dynamics
// manifold); Ceres' Levenberg-Marquardt brings the point close to feasible, and SLSQP from
// there solves. Found by trying seeds on this problem (see docs/solvers.md), not tuned.
Eigen::VectorXd DegreesInsteadOfRadiansSeed(Problem& problem, int num_knots) {
  problem.Finalize();
  Eigen::VectorXd x0 = problem.x_initial();
  for (int k = 0; k < num_knots; ++k) {
    const int offset = problem.block_offset(problem.GetBlockId("knot_" + std::to_string(k)));
    x0[offset + 0] = 180.0 * k / (num_knots - 1);
    x0[offset + 1] = 0.0;
    x0[offset + 2] = 0.0;
  }
  return x0;
}

TEST(PipelineSolverTest, CeresPointRescuesSlsqpFromAPoorSeed) {
  if (!Built("ceres+slsqp")) GTEST_SKIP() << "ceres or slsqp not built";
  const int num_knots = 21;
  testing::TestProblem alone = testing::MakePendulumSwingUp(num_knots, 2.0);
  const Eigen::VectorXd x0 = DegreesInsteadOfRadiansSeed(alone.problem, num_knots);
  const SolveResult slsqp = MakeSolver("slsqp")->Solve(alone.problem, x0);
  EXPECT_EQ(slsqp.status, SolveStatus::kInfeasible) << slsqp.message;
  EXPECT_GT(slsqp.max_violation, 1.0);

  testing::TestProblem piped = testing::MakePendulumSwingUp(num_knots, 2.0);
  PipelineSolver pipeline(MakeSolver("ceres"), MakeSolver("slsqp"));
  const SolveResult result = pipeline.Solve(piped.problem, x0);
  ASSERT_EQ(result.status, SolveStatus::kSolved) << result.message;
  EXPECT_LE(piped.problem.MaxViolation(result.x), 1e-6);
  ASSERT_EQ(pipeline.stage_results().size(), 2u);
  // The Ceres point is far closer to feasible than the seed (max violation ~1e-4 vs ~1e2).
  EXPECT_LT(pipeline.stage_results()[0].max_violation, 1e-2);
  EXPECT_GT(piped.problem.MaxViolation(x0), 10.0);
}

TEST(PipelineSolverTest, CeresPointAlsoRescuesIpoptFromThePoorSeed) {
  if (!Built("ceres+ipopt")) GTEST_SKIP() << "ceres or ipopt not built";
  const int num_knots = 21;
  testing::TestProblem alone = testing::MakePendulumSwingUp(num_knots, 2.0);
  const Eigen::VectorXd x0 = DegreesInsteadOfRadiansSeed(alone.problem, num_knots);
  const SolveResult ipopt = MakeSolver("ipopt")->Solve(alone.problem, x0);
  EXPECT_EQ(ipopt.status, SolveStatus::kInfeasible) << ipopt.message;

  testing::TestProblem piped = testing::MakePendulumSwingUp(num_knots, 2.0);
  const SolveResult result = MakeSolver("ceres+ipopt")->Solve(piped.problem, x0);
  ASSERT_EQ(result.status, SolveStatus::kSolved) << result.message;
  EXPECT_LE(piped.problem.MaxViolation(result.x), 1e-6);
}

}  // namespace
}  // namespace wbp
