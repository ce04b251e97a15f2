#include "solvers/pipeline_solver.h"

#include <gtest/gtest.h>

#include <algorithm>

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

}  // namespace
}  // namespace wbp
