// solvers/blas_threads.h: where the process' BLAS is OpenBLAS (WBP_OPENBLAS=1 scripts/setup.sh
// installs its pthread build), an IPOPT solve runs it with CommonSolverOptions::blas_threads
// threads (1 by default), a user's OPENBLAS_NUM_THREADS is left alone, and blas_threads = 0 changes
// nothing. Where it is not, LimitBlasThreads says so and the test skips its OpenBLAS part.
#include "solvers/blas_threads.h"

#include <dlfcn.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "solvers/ipopt/ipopt_solver.h"
#include "tests/solvers/solver_test_problems.h"

namespace wbp {
namespace {

using GetThreads = int (*)();
using SetThreads = void (*)(int);

GetThreads OpenBlasGetThreads() {
  return reinterpret_cast<GetThreads>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
}

class BlasThreads : public testing::Test {
 protected:
  void SetUp() override {
    for (const char* v : {"OPENBLAS_NUM_THREADS", "GOTO_NUM_THREADS", "OMP_NUM_THREADS"}) {
      unsetenv(v);
    }
    get_ = OpenBlasGetThreads();
    if (!get_) {
      EXPECT_EQ(LimitBlasThreads(1), "not openblas");
      GTEST_SKIP() << "the process' BLAS (libblas.so.3) is not OpenBLAS; install "
                      "libopenblas0-pthread (WBP_OPENBLAS=1 scripts/setup.sh does)";
    }
  }
  GetThreads get_ = nullptr;
};

TEST_F(BlasThreads, SetsOpenBlasThreadsUnlessTheEnvironmentChoseThem) {
  EXPECT_EQ(LimitBlasThreads(2), "openblas: 2 threads");
  EXPECT_EQ(get_(), 2);
  EXPECT_EQ(LimitBlasThreads(1), "openblas: 1 thread");
  EXPECT_EQ(get_(), 1);
  setenv("OPENBLAS_NUM_THREADS", "3", 1);
  EXPECT_EQ(LimitBlasThreads(2), "openblas: left at OPENBLAS_NUM_THREADS");
  EXPECT_EQ(get_(), 1);
  unsetenv("OPENBLAS_NUM_THREADS");
}

TEST_F(BlasThreads, AnIpoptSolveRunsTheBlasWithItsOption) {
  const auto set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
  ASSERT_NE(set, nullptr);
  LimitBlasThreads(2);
  ASSERT_EQ(get_(), 2);
  {
    Problem problem = solvers_testing::MakeHs71Problem(true);
    const SolveResult result = IpoptSolver().Solve(problem);
    ASSERT_EQ(result.status, SolveStatus::kSolved) << result.message;
    EXPECT_EQ(get_(), 1);  // the default, blas_threads = 1
  }
  {
    LimitBlasThreads(2);
    IpoptOptions options;
    options.blas_threads = 0;
    Problem problem = solvers_testing::MakeHs71Problem(true);
    const SolveResult result = IpoptSolver(options).Solve(problem);
    ASSERT_EQ(result.status, SolveStatus::kSolved) << result.message;
    EXPECT_EQ(get_(), 2);  // left alone
  }
  IpoptOptions negative;
  negative.blas_threads = -1;
  std::string error;
  EXPECT_FALSE(negative.Validate(&error));
  EXPECT_NE(error.find("blas_threads"), std::string::npos) << error;
  LimitBlasThreads(1);
}

}  // namespace
}  // namespace wbp
