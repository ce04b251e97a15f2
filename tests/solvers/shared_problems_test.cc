// Every shared test problem (tests/nlp/test_problems.h) against every backend built here.
// Ceres only looks for a feasible point, so on problems with an optimum it is held to
// feasibility, not optimality.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <tuple>

#include "solvers/solver.h"
#include "tests/nlp/test_problems.h"

namespace wbp {
namespace {

using testing::ExpectedOutcome;
using testing::TestProblem;

class SharedProblemTest : public ::testing::TestWithParam<std::tuple<std::string, std::string>> {};

TEST_P(SharedProblemTest, ReachesTheKnownOutcome) {
  const auto& [problem_name, solver_name] = GetParam();
  TestProblem test = testing::MakeTestProblem(problem_name);
  CommonSolverOptions options;
  const SolveResult result = MakeSolver(solver_name, options)->Solve(test.problem);
  SCOPED_TRACE(solver_name + " on " + problem_name + ": " + ToString(result.status) + ": " +
               result.message);
  const bool feasibility_only = solver_name == "ceres";

  switch (test.expected) {
    case ExpectedOutcome::kOptimum:
    case ExpectedOutcome::kFeasibleOnly:
      ASSERT_EQ(result.status, SolveStatus::kSolved);
      ASSERT_EQ(result.x.size(), test.problem.num_variables());
      EXPECT_LE(result.max_violation, options.feasibility_tolerance);
      EXPECT_LE(test.problem.MaxViolation(result.x), options.feasibility_tolerance);
      for (int offset : test.problem.unit_quaternion_offsets())
        EXPECT_NEAR(result.x.segment<4>(offset).norm(), 1.0, 1e-6);
      if (test.expected == ExpectedOutcome::kOptimum && !feasibility_only) {
        EXPECT_LE(testing::DistanceToOptimum(test, result.x), test.x_tolerance);
        // The published optimum is the cost of a rotation: compare the cost at the found
        // quaternions normalised (solvers without manifolds meet |q| = 1 only to tolerance).
        const double cost =
            test.problem.EvaluateCost(testing::NormalizeQuaternions(test, result.x), nullptr);
        EXPECT_NEAR(cost, test.f_star, test.f_tolerance * std::max(1.0, std::abs(test.f_star)));
      }
      break;
    case ExpectedOutcome::kInfeasible:
      EXPECT_EQ(result.status, SolveStatus::kInfeasible);
      EXPECT_GT(result.max_violation, options.feasibility_tolerance);
      break;
    case ExpectedOutcome::kNumericalError:
      if (feasibility_only) {
        // The published start is already feasible; Ceres has nothing to do and must say so.
        EXPECT_EQ(result.status, SolveStatus::kSolved);
        EXPECT_LE(result.max_violation, options.feasibility_tolerance);
      } else if (solver_name.find("ipopt") != std::string::npos) {
        // IPOPT treats a trial point whose evaluation is NaN as a rejected step and backtracks
        // (its documented behaviour), so it recovers here and stops at the edge of the domain,
        // x0 = 0, the true minimum of (x0 + 1)^2 where sqrt(x0) is defined. A NaN at the
        // initial point does give kNumericalError (ipopt_solver_test, NanIsNumericalError).
        EXPECT_EQ(result.status, SolveStatus::kSolved);
        ASSERT_EQ(result.x.size(), 1);
        EXPECT_GE(result.x[0], 0.0);
        EXPECT_NEAR(result.cost, 1.0, 1e-6);
      } else {
        EXPECT_EQ(result.status, SolveStatus::kNumericalError);
      }
      break;
  }
}

std::vector<std::tuple<std::string, std::string>> AllPairs() {
  std::vector<std::tuple<std::string, std::string>> pairs;
  for (const std::string& problem : testing::TestProblemNames())
    for (const std::string& solver : AvailableSolvers()) pairs.emplace_back(problem, solver);
  return pairs;
}

std::string PairName(const ::testing::TestParamInfo<std::tuple<std::string, std::string>>& info) {
  std::string name = std::get<0>(info.param) + "_" + std::get<1>(info.param);
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

// A build with every backend off has no pairs; that is not an error of this test.
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(SharedProblemTest);
INSTANTIATE_TEST_SUITE_P(AllBackends, SharedProblemTest, ::testing::ValuesIn(AllPairs()), PairName);

}  // namespace
}  // namespace wbp
