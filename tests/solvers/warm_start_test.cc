// Warm starts (solvers/solver.h's WarmStart): IPOPT re-solves a slightly changed problem from
// the previous primal-dual solution in fewer iterations than from the cold start; SLSQP and
// Ceres take the primal start; wrong sizes are reported, not crashed on.
#include <gtest/gtest.h>

#include <string>

#include "solvers/solver.h"
#include "tests/nlp/test_problems.h"
#include "tests/solvers/solver_test_problems.h"

namespace wbp {
namespace {

bool Has(const std::string& backend) {
  for (const std::string& name : AvailableSolvers())
    if (name == backend) return true;
  return false;
}

// The pendulum swing-up over 2 s, then re-planned over 2.04 s (the same knots, a goal moved in
// time): from the first solution's x and multipliers, IPOPT needs fewer iterations than from
// the problem's own initial guess, and both reach the same optimum.
TEST(WarmStartTest, IpoptResolvesAPerturbedPendulumInFewerIterations) {
  if (!Has("ipopt")) GTEST_SKIP() << "ipopt is not built";
  auto solver = MakeSolver("ipopt");
  testing::TestProblem first = testing::MakePendulumSwingUp(41, 2.0);
  const SolveResult previous = solver->Solve(first.problem);
  ASSERT_EQ(previous.status, SolveStatus::kSolved) << previous.message;
  ASSERT_EQ(previous.multiplier_source, MultiplierSource::kSolver);

  testing::TestProblem cold_problem = testing::MakePendulumSwingUp(41, 2.04);
  const SolveResult cold = solver->Solve(cold_problem.problem);
  testing::TestProblem warm_problem = testing::MakePendulumSwingUp(41, 2.04);
  const SolveResult warm = solver->Solve(warm_problem.problem, WarmStart::FromResult(previous));
  ASSERT_EQ(cold.status, SolveStatus::kSolved) << cold.message;
  ASSERT_EQ(warm.status, SolveStatus::kSolved) << warm.message;
  EXPECT_NE(warm.message.find("warm start"), std::string::npos) << warm.message;
  EXPECT_LT(warm.iterations, cold.iterations);
  EXPECT_NEAR(warm.cost, cold.cost, 1e-6 * std::max(1.0, std::abs(cold.cost)));
}

// Only x given: IPOPT starts cold from it (no dual warm start), as SLSQP and Ceres always do.
// From the solution itself every backend ends solved at once or nearly so.
TEST(WarmStartTest, EveryBackendTakesAPrimalStart) {
  for (const std::string& backend : AvailableSolvers()) {
    Problem problem = solvers_testing::MakeHs71Problem();
    const SolveResult cold = MakeSolver(backend)->Solve(problem);
    ASSERT_EQ(cold.status, SolveStatus::kSolved) << backend << ": " << cold.message;
    WarmStart start;
    start.x = cold.x;
    const SolveResult warm = MakeSolver(backend)->Solve(problem, start);
    EXPECT_EQ(warm.status, SolveStatus::kSolved) << backend << ": " << warm.message;
    EXPECT_LE(warm.iterations, cold.iterations) << backend;
    EXPECT_LE((warm.x - cold.x).lpNorm<Eigen::Infinity>(), 1e-4) << backend;
    EXPECT_EQ(warm.message.find("primal-dual warm start"), std::string::npos) << warm.message;
  }
}

TEST(WarmStartTest, IpoptFromItsOwnSolutionTakesFewIterations) {
  if (!Has("ipopt")) GTEST_SKIP() << "ipopt is not built";
  Problem problem = solvers_testing::MakeHs71Problem();
  const SolveResult cold = MakeSolver("ipopt")->Solve(problem);
  ASSERT_EQ(cold.status, SolveStatus::kSolved) << cold.message;
  const SolveResult warm = MakeSolver("ipopt")->Solve(problem, WarmStart::FromResult(cold));
  ASSERT_EQ(warm.status, SolveStatus::kSolved) << warm.message;
  EXPECT_LT(warm.iterations, cold.iterations);
  EXPECT_NEAR(warm.cost, solvers_testing::kHs71Optimum, 1e-6);
  ASSERT_EQ(warm.constraint_multipliers.size(), 2);
  EXPECT_NEAR(warm.constraint_multipliers[0], cold.constraint_multipliers[0], 1e-6);
}

// The quaternion rows' multipliers come back and go in too (Wahba's problem over a unit
// quaternion); the pipeline hands the multipliers to its IPOPT stage.
TEST(WarmStartTest, QuaternionMultipliersAndThePipeline) {
  for (const std::string backend : {"ipopt", "ceres+ipopt"}) {
    if (!Has(backend)) continue;
    testing::TestProblem test = testing::MakeTestProblem("quaternion_alignment");
    const SolveResult cold = MakeSolver(backend)->Solve(test.problem);
    ASSERT_EQ(cold.status, SolveStatus::kSolved) << cold.message;
    ASSERT_EQ(cold.quaternion_multipliers.size(), 1);
    const SolveResult warm = MakeSolver(backend)->Solve(test.problem, WarmStart::FromResult(cold));
    ASSERT_EQ(warm.status, SolveStatus::kSolved) << warm.message;
    EXPECT_NE(warm.message.find("primal-dual warm start"), std::string::npos) << warm.message;
    EXPECT_LE(warm.iterations, cold.iterations) << backend;
    EXPECT_NEAR(warm.quaternion_multipliers[0], cold.quaternion_multipliers[0], 1e-6) << backend;
  }
}

TEST(WarmStartTest, WrongSizesAreInvalid) {
  for (const std::string& backend : AvailableSolvers()) {
    Problem problem = solvers_testing::MakeHs71Problem();
    WarmStart start;
    start.constraint_multipliers = Eigen::VectorXd::Zero(5);
    const SolveResult result = MakeSolver(backend)->Solve(problem, start);
    EXPECT_EQ(result.status, SolveStatus::kInvalidProblem) << backend;
    EXPECT_NE(result.message.find("constraint_multipliers has size 5, expected 2"),
              std::string::npos)
        << result.message;
    start = WarmStart();
    start.upper_bound_multipliers = Eigen::VectorXd::Zero(1);
    EXPECT_EQ(MakeSolver(backend)->Solve(problem, start).status, SolveStatus::kInvalidProblem);
  }
}

}  // namespace
}  // namespace wbp
