#include "solvers/pipeline_solver.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <thread>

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

// A start near a solution skips the feasibility stage: only the optimizer runs, from that
// start with its multipliers, and the message says why stage 1 did not run.
TEST(PipelineSolverTest, NearSolutionStartSkipsTheFeasibilityStage) {
  if (!Built("ceres+ipopt")) GTEST_SKIP() << "ceres or ipopt not built";
  Problem problem = solvers_testing::MakeHs71Problem();
  const SolveResult answer = MakeSolver("ipopt")->Solve(problem);
  ASSERT_EQ(answer.status, SolveStatus::kSolved) << answer.message;
  PipelineSolver solver(MakeSolver("ceres"), MakeSolver("ipopt"));
  WarmStart start = WarmStart::FromResult(answer);
  start.near_solution = true;
  const SolveResult result = solver.Solve(problem, start);
  ASSERT_EQ(result.status, SolveStatus::kSolved) << result.message;
  EXPECT_NEAR(result.cost, solvers_testing::kHs71Optimum, 1e-6);
  ASSERT_EQ(solver.stage_results().size(), 1u);
  EXPECT_EQ(solver.stage_results()[0].solver, "ipopt");
  EXPECT_EQ(result.solver, "ceres+ipopt");
  EXPECT_EQ(result.iterations, solver.stage_results()[0].iterations);
  EXPECT_NE(result.message.find("stage 1 (ceres) skipped: the start is near a solution"),
            std::string::npos)
      << result.message;
  EXPECT_NE(result.message.find("primal-dual warm start"), std::string::npos) << result.message;
  // Without the flag both stages run from the same start.
  start.near_solution = false;
  ASSERT_EQ(solver.Solve(problem, start).status, SolveStatus::kSolved);
  EXPECT_EQ(solver.stage_results().size(), 2u);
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

  // The factory's pipeline, whose Ceres stage stops when a step gains less than 1 % of its
  // cost: far from feasible, LM gains more than that, so the stage still does its work.
  testing::TestProblem piped = testing::MakePendulumSwingUp(num_knots, 2.0);
  const std::unique_ptr<Solver> solver = MakeSolver("ceres+slsqp");
  auto* pipeline = dynamic_cast<PipelineSolver*>(solver.get());
  ASSERT_NE(pipeline, nullptr);
  const SolveResult result = pipeline->Solve(piped.problem, x0);
  ASSERT_EQ(result.status, SolveStatus::kSolved) << result.message;
  EXPECT_LE(piped.problem.MaxViolation(result.x), 1e-6);
  ASSERT_EQ(pipeline->stage_results().size(), 2u);
  // The Ceres point is far closer to feasible than the seed (max violation ~1e-4 vs ~1e2).
  EXPECT_LT(pipeline->stage_results()[0].max_violation, 1e-2);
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

// max_seconds holds for the pipeline as a whole. Each iteration sleeps 50 ms in the callback;
// the Ceres stage of the slow problem uses part of the 0.3 s budget and IPOPT, which alone
// would run until its own 0.3 s were spent, gets only what is left.
TEST(PipelineSolverTest, MaxSecondsLimitsBothStagesTogether) {
  if (!Built("ceres+ipopt")) GTEST_SKIP() << "ceres or ipopt not built";
  CommonSolverOptions options;
  options.max_seconds = 0.3;
  options.callback = [](const IterationInfo&) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    return true;
  };
  Problem alone = solvers_testing::MakeSlowConvergenceProblem();
  const SolveResult ipopt_alone = MakeSolver("ipopt", options)->Solve(alone);
  ASSERT_EQ(ipopt_alone.status, SolveStatus::kTimeLimit) << ipopt_alone.message;

  Problem problem = solvers_testing::MakeSlowConvergenceProblem();
  auto pipeline = MakeSolver("ceres+ipopt", options);
  const SolveResult result = pipeline->Solve(problem);
  EXPECT_EQ(result.status, SolveStatus::kTimeLimit) << result.message;
  EXPECT_NE(result.message.find("max_seconds"), std::string::npos) << result.message;
  const auto& stages = static_cast<PipelineSolver&>(*pipeline).stage_results();
  double total = 0.0;
  for (const SolveResult& stage : stages) total += stage.wall_seconds;
  // One sleeping iteration past the deadline at most, with room for a loaded machine; without
  // the shared deadline this is about ceres' time + 0.3 s.
  EXPECT_LT(total, options.max_seconds + 0.15) << result.message;
  EXPECT_EQ(result.x.size(), problem.num_variables());
}

// A caller's deadline that has passed: the pipeline stops in its first stage and does not run
// the second; so does a second solve (a restart) given the same, spent, limits.
TEST(PipelineSolverTest, ASpentDeadlineStopsEveryStageAndRestart) {
  if (!Built("ceres+ipopt")) GTEST_SKIP() << "ceres or ipopt not built";
  Problem problem = solvers_testing::MakeHs71Problem();
  auto pipeline = MakeSolver("ceres+ipopt");
  const SolveLimits spent = SolveLimits::WithinSeconds(0.0);
  for (int attempt = 0; attempt < 2; ++attempt) {
    const SolveResult result = pipeline->Solve(problem, WarmStart(), spent);
    EXPECT_EQ(result.status, SolveStatus::kTimeLimit) << result.message;
    EXPECT_NE(result.message.find("deadline"), std::string::npos) << result.message;
    EXPECT_EQ(static_cast<PipelineSolver&>(*pipeline).stage_results().size(), 1u);
    EXPECT_EQ(result.x.size(), problem.num_variables());
  }
  for (const std::string& backend : AvailableSolvers()) {
    const SolveResult result = MakeSolver(backend)->Solve(problem, WarmStart(), spent);
    EXPECT_EQ(result.status, SolveStatus::kTimeLimit) << backend << ": " << result.message;
    EXPECT_EQ(result.iterations, 0) << backend;
  }
}

}  // namespace
}  // namespace wbp
