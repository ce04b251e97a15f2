// MakeSolver / AvailableSolvers (solvers/solver_factory.cc).
#include <gtest/gtest.h>

#include <algorithm>

#include "solvers/solver.h"
#include "tests/solvers/solver_test_problems.h"

namespace wbp {
namespace {

TEST(SolverFactoryTest, UnknownNameThrowsListingKnownNames) {
  try {
    MakeSolver("snopt");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("\"snopt\""), std::string::npos) << message;
    for (const char* known : {"slsqp", "ipopt", "ceres", "ceres+slsqp", "ceres+ipopt"})
      EXPECT_NE(message.find(known), std::string::npos) << message;
  }
}

TEST(SolverFactoryTest, EveryKnownNameMakesASolverOfThatName) {
  for (const char* name : {"slsqp", "ipopt", "ceres", "ceres+slsqp", "ceres+ipopt"}) {
    std::unique_ptr<Solver> solver = MakeSolver(name);
    ASSERT_NE(solver, nullptr);
    EXPECT_EQ(solver->name(), name);
  }
}

TEST(SolverFactoryTest, AvailableSolversSolveAndOthersReportNotBuilt) {
  const std::vector<std::string> available = AvailableSolvers();
  for (const char* name : {"slsqp", "ipopt", "ceres", "ceres+slsqp", "ceres+ipopt"}) {
    Problem problem = solvers_testing::MakeHs71Problem();
    const SolveResult result = MakeSolver(name)->Solve(problem);
    const bool built = std::find(available.begin(), available.end(), name) != available.end();
    if (built) {
      EXPECT_EQ(result.status, SolveStatus::kSolved) << name << ": " << result.message;
    } else {
      EXPECT_EQ(result.status, SolveStatus::kNotBuilt) << name << ": " << result.message;
      EXPECT_NE(result.message.find("WBP_WITH_"), std::string::npos) << result.message;
    }
  }
}

TEST(SolverFactoryTest, CommonOptionsReachTheBackend) {
  CommonSolverOptions common;
  common.max_iterations = 2;
  for (const std::string& name : AvailableSolvers()) {
    if (name == "ceres") continue;  // HS71's seed is feasibility-trivial for Ceres.
    Problem problem = solvers_testing::MakeConstrainedRosenbrockProblem(20);
    const SolveResult result = MakeSolver(name, common)->Solve(problem);
    EXPECT_EQ(result.status, SolveStatus::kIterationLimit) << name << ": " << result.message;
  }
}

}  // namespace
}  // namespace wbp
