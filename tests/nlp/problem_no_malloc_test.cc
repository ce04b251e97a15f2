// Proves that Problem evaluation allocates nothing after Finalize: every allocation of the
// process (malloc interposed, see allocation_counter.h) is counted while fenced, and under
// WBP_CHECK_NO_MALLOC Eigen's own run-time check is switched on as well.
#include <gtest/gtest.h>

#include <vector>

#include "core/nlp/problem.h"
#include "tests/nlp/allocation_counter.h"
#include "tests/nlp/hand_problem.h"

namespace wbp {
namespace {

class CountingComputation : public SharedComputation {
 public:
  std::string kind() const override { return "counting"; }
  std::vector<int> block_sizes() const override { return {2}; }
  void Update(const BlockValues& x, DerivativeLevel) override { sum = x[0].sum(); }
  double sum = 0.0;
};

TEST(ProblemNoMalloc, EvaluationDoesNotAllocate) {
#if !defined(WBP_HAVE_ALLOCATION_COUNTER)
  GTEST_SKIP() << WBP_NO_ALLOCATION_COUNTER_REASON;
#else
  Problem problem = testing::MakeHandProblem();
  auto shared = std::make_shared<CountingComputation>();
  problem.AddSharedComputation(shared, {0});
  problem.Finalize();
  const int n = problem.num_variables(), m = problem.num_constraints();
  Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(n, -0.5, 0.9), g(m), gradient(n);
  Eigen::VectorXd jacobian(problem.jacobian_rows().size());
  Eigen::VectorXd hessian(problem.hessian_rows().size());
  Eigen::VectorXd lambda = Eigen::VectorXd::LinSpaced(m, 1.0, 2.0);
  double sink = 0.0;
  {
    testing::AllocationFence fence;
    for (int repeat = 0; repeat < 3; ++repeat) {
      x[0] += 0.1;  // New x: the shared computation is updated inside the fence.
      sink += problem.EvaluateCost(x, &gradient);
      sink += problem.EvaluateCost(x, nullptr);
      problem.EvaluateConstraints(x, g);
      problem.EvaluateJacobian(x, jacobian);
      problem.EvaluateHessian(x, 0.5, lambda, hessian);
      sink += problem.MaxViolation(x);
    }
    EXPECT_EQ(fence.Stop(), 0) << "heap allocations during evaluation";
  }
  EXPECT_TRUE(std::isfinite(sink));
  EXPECT_DOUBLE_EQ(shared->sum, x[0] + x[1]);
#endif
}

TEST(ProblemNoMalloc, CounterSeesAllocations) {
#if !defined(WBP_HAVE_ALLOCATION_COUNTER)
  GTEST_SKIP() << WBP_NO_ALLOCATION_COUNTER_REASON;
#else
  // The fence must be able to fail: a std::vector allocation inside it is counted.
  testing::AllocationFence fence;
  std::vector<double>* values = new std::vector<double>(100, 1.0);
  const int count = fence.Stop();
  delete values;
  EXPECT_GE(count, 2);
#endif
}

#if defined(WBP_CHECK_NO_MALLOC) && !defined(NDEBUG)
// Eigen's own check asserts, so it only bites in builds without NDEBUG; it must also see
// allocations made inside libwbp_core (the flag is shared across shared libraries).
TEST(ProblemNoMallocDeathTest, EigenCheckAbortsOnAllocationInsideTheLibrary) {
  Problem problem = testing::MakeHandProblem();
  problem.Finalize();
  const Eigen::VectorXd x = Eigen::VectorXd::Zero(problem.num_variables());
  Eigen::VectorXd wrongly_sized_gradient;  // EvaluateCost resizes it: one Eigen allocation.
  EXPECT_DEATH(
      {
        testing::AllocationFence fence;
        problem.EvaluateCost(x, &wrongly_sized_gradient);
      },
      "heap allocation is forbidden");
}
#endif

}  // namespace
}  // namespace wbp
