// Every backend built here (slsqp, ipopt, ceres, ceres+slsqp, ceres+ipopt) through the same
// exceptional paths. Each must end with the status docs/solvers.md documents for the path, a
// message that starts with the backend's name and names the cause, the best point kept (x of
// the problem's size, finite), and never ok().
#include <gtest/gtest.h>

#include <cctype>
#include <chrono>
#include <memory>
#include <ostream>
#include <stdexcept>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "solvers/solver.h"
#include "tests/solvers/solver_test_problems.h"

namespace wbp {
namespace {

using solvers_testing::MakeSlowConvergenceProblem;

/// One exceptional path: how to set it up and what every backend must report.
struct Path {
  std::string name;
  SolveStatus status;
  /// Substrings the message must contain (each one; "a|b": a or b).
  std::vector<std::string> causes;
};

std::vector<Path> Paths() {
  return {
      {"callback_throws", SolveStatus::kCancelled, {"iteration callback threw", "boom"}},
      {"callback_cancels", SolveStatus::kCancelled, {"iteration callback asked to stop"}},
      {"nan_at_start", SolveStatus::kNumericalError, {"non-finite", "log_x"}},
      {"nan_mid_solve", SolveStatus::kNumericalError, {"non-finite", "far_bound"}},
      {"evaluation_throws", SolveStatus::kNumericalError, {"threw", "far_bound gave up"}},
      {"iteration_limit", SolveStatus::kIterationLimit, {"max_iterations (2)"}},
      {"time_limit", SolveStatus::kTimeLimit, {"max_seconds (0.05 s)"}},
      {"infeasible", SolveStatus::kInfeasible, {"disc|far_half_plane"}},
  };
}

SolveResult RunPath(const std::string& path, const std::string& backend) {
  CommonSolverOptions options;
  Problem problem = MakeSlowConvergenceProblem();
  if (path == "callback_throws") {
    options.callback = [](const IterationInfo& info) -> bool {
      if (info.iteration >= 2) throw std::runtime_error("boom");
      return true;
    };
  } else if (path == "callback_cancels") {
    options.callback = [](const IterationInfo& info) { return info.iteration < 2; };
  } else if (path == "nan_at_start") {
    problem = solvers_testing::MakeNanProblem();
  } else if (path == "nan_mid_solve" || path == "evaluation_throws") {
    // Iterations 1 and 2 evaluate; from then on "far_bound" is NaN, or throws, for good.
    auto faults = std::make_shared<solvers_testing::FaultSwitch>();
    problem = MakeSlowConvergenceProblem(faults);
    const solvers_testing::FaultSwitch::Mode mode = path == "nan_mid_solve"
                                                        ? solvers_testing::FaultSwitch::kNan
                                                        : solvers_testing::FaultSwitch::kThrow;
    options.callback = [faults, mode](const IterationInfo& info) {
      if (info.iteration >= 2) faults->mode = mode;
      return true;
    };
  } else if (path == "iteration_limit") {
    options.max_iterations = 2;
  } else if (path == "time_limit") {
    // Every iteration takes at least 30 ms; the budget is 50 ms.
    options.max_seconds = 0.05;
    options.callback = [](const IterationInfo&) {
      std::this_thread::sleep_for(std::chrono::milliseconds(30));
      return true;
    };
  } else if (path == "infeasible") {
    problem = solvers_testing::MakeInfeasibleProblem();
    options.max_iterations = 500;
  }
  SolveResult result = MakeSolver(backend, options)->Solve(problem);
  if (result.x.size() != problem.num_variables())
    ADD_FAILURE() << "x has size " << result.x.size() << ", expected " << problem.num_variables();
  return result;
}

void PrintTo(const Path& path, std::ostream* out) { *out << path.name; }

class ConformanceTest : public ::testing::TestWithParam<std::tuple<std::string, Path>> {};

TEST_P(ConformanceTest, EndsAsDocumented) {
  const std::string& backend = std::get<0>(GetParam());
  const Path& path = std::get<1>(GetParam());
  const SolveResult result = RunPath(path.name, backend);
  SCOPED_TRACE(backend + " on " + path.name + ": " + ToString(result.status) + ": " +
               result.message);
  EXPECT_FALSE(result.ok());
  EXPECT_EQ(result.status, path.status);
  EXPECT_EQ(result.solver, backend);
  EXPECT_EQ(result.message.rfind(backend + ": ", 0), 0u) << "message does not start with name";
  for (const std::string& cause : path.causes) {
    bool found = false;
    for (size_t begin = 0, end = 0; end != std::string::npos; begin = end + 1) {
      end = cause.find('|', begin);
      found = found || result.message.find(cause.substr(begin, end - begin)) != std::string::npos;
    }
    EXPECT_TRUE(found) << "missing \"" << cause << "\"";
  }
  EXPECT_TRUE(result.x.allFinite()) << result.x.transpose();
  if (path.name == "nan_mid_solve" || path.name == "evaluation_throws") {
    EXPECT_GE(result.iterations, 1) << "the failure came before the first iteration";
  }
  EXPECT_GE(result.wall_seconds, 0.0);
}

std::vector<std::tuple<std::string, Path>> AllCases() {
  std::vector<std::tuple<std::string, Path>> cases;
  for (const std::string& backend : AvailableSolvers())
    for (const Path& path : Paths()) cases.emplace_back(backend, path);
  return cases;
}

std::string CaseName(const ::testing::TestParamInfo<std::tuple<std::string, Path>>& info) {
  std::string name = std::get<0>(info.param) + "_" + std::get<1>(info.param).name;
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(ConformanceTest);
INSTANTIATE_TEST_SUITE_P(AllBackends, ConformanceTest, ::testing::ValuesIn(AllCases()), CaseName);

// The problem the paths above start from is solvable: the paths fail because of what they
// change, not because of the problem.
TEST(ConformanceTest, TheSlowProblemIsSolvedWithoutInterference) {
  for (const std::string& backend : AvailableSolvers()) {
    Problem problem = MakeSlowConvergenceProblem();
    const SolveResult result = MakeSolver(backend)->Solve(problem);
    EXPECT_EQ(result.status, SolveStatus::kSolved) << backend << ": " << result.message;
    EXPECT_GT(result.iterations, 2) << backend << " needs too few iterations for the paths";
  }
}

}  // namespace
}  // namespace wbp
