// Evaluating the problem of every registered constraint type (kinematics update, values and
// Jacobian) makes no heap allocation once the problem is finalized: counted process-wide by
// tests/nlp/allocation_counter.h (and Eigen's own check under WBP_CHECK_NO_MALLOC).

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "constraints/constraint_registry.h"
#include "constraints/spec_error.h"
#include "constraints/trajectory/trajectory_knots.h"
#include "core/kinematics/configuration.h"
#include "tests/constraints/constraint_test_support.h"
#include "tests/nlp/allocation_counter.h"

namespace wbp {
namespace {

using testing::AddPostures;
using testing::Humanoid;
using testing::TestContext;

// Types whose evaluation calls FCL's distance queries: FCL 0.7 allocates its GJK/EPA support
// shapes on the heap on every query (e.g. `new ccd_box_t`), which wbp cannot prevent. wbp's own
// part of these types preallocates everything: what the test asserts for them is that repeated
// evaluations at one point allocate the same number of times (nothing of ours grows or
// accumulates), not what FCL does inside.
const std::set<std::string> kTypesCallingFcl = {"collision_avoidance",
                                                "collision_avoidance_between_knots"};

TEST(ConstraintNoMalloc, EvaluationOfEveryTypeDoesNotAllocate) {
#if !defined(WBP_HAVE_ALLOCATION_COUNTER)
  GTEST_SKIP() << WBP_NO_ALLOCATION_COUNTER_REASON;
#else
  auto model = Humanoid();
  if (!model) GTEST_SKIP() << "models/humanoid/humanoid.urdf is missing";
  ConstraintRegistry registry;
  RegisterBuiltinConstraints(registry);
  for (const std::string& type : registry.type_names()) {
    SCOPED_TRACE("constraint type '" + type + "'");
    for (int n : {1, 3}) {
      Problem problem;
      testing::TestPostures postures = AddPostures(
          problem, model, std::vector<Eigen::VectorXd>(n, model->NeutralConfiguration()));
      try {
        registry.Build(YAML::Load(registry.Get(type).example_yaml), TestContext(model), postures,
                       problem);
      } catch (const SpecError&) {
        continue;  // needs more postures (the 3-posture build covers it) or trajectory blocks
      }
      problem.Finalize();
      Eigen::VectorXd x = problem.x_initial();
      for (int k = 0; k < n; ++k) {
        x.segment(problem.block_offset(postures.q_blocks[k]), model->nq) =
            RandomConfiguration(*model, 11 + k);
      }
      Eigen::VectorXd g(problem.num_constraints());
      Eigen::VectorXd values(problem.jacobian_rows().size());
      Eigen::VectorXd gradient(problem.num_variables());
      // Hessians of the types that provide one (multipliers 1, cost weight 0).
      bool hessians = true;
      for (const auto& binding : problem.constraints()) {
        hessians = hessians && binding.constraint->has_hessian();
      }
      const Eigen::VectorXd lambda = Eigen::VectorXd::Ones(problem.num_constraints());
      Eigen::VectorXd hessian(problem.hessian_rows().size());
      problem.EvaluateConstraints(problem.x_initial(), g);  // warm up at another point
      problem.EvaluateJacobian(problem.x_initial(), values);
      if (hessians) problem.EvaluateHessian(problem.x_initial(), 0.0, lambda, hessian);
      int allocations = 0, allocations_again = 0;
      {
        wbp::testing::AllocationFence fence;
        problem.EvaluateConstraints(x, g);
        problem.EvaluateJacobian(x, values);
        if (hessians) problem.EvaluateHessian(x, 0.0, lambda, hessian);
        allocations = fence.Stop();
      }
      {
        wbp::testing::AllocationFence fence;
        problem.EvaluateConstraints(x, g);
        problem.EvaluateJacobian(x, values);
        if (hessians) problem.EvaluateHessian(x, 0.0, lambda, hessian);
        allocations_again = fence.Stop();
      }
      if (hessians) {
        EXPECT_TRUE(hessian.allFinite());
      }
      if (kTypesCallingFcl.count(type)) {
        EXPECT_EQ(allocations, allocations_again) << n << " postures";
      } else {
        EXPECT_EQ(allocations, 0) << n << " postures";
        EXPECT_EQ(allocations_again, 0) << n << " postures";
      }
      EXPECT_TRUE(g.allFinite());
      EXPECT_TRUE(values.allFinite());
    }
  }
#endif
}

// The same on the trajectory test set (AddTrajectoryTestKnots), for every type: trajectory
// types read the knots' dynamic blocks, posture types their q blocks.
TEST(ConstraintNoMalloc, EvaluationOnTrajectoryKnotsDoesNotAllocate) {
#if !defined(WBP_HAVE_ALLOCATION_COUNTER)
  GTEST_SKIP() << WBP_NO_ALLOCATION_COUNTER_REASON;
#else
  auto model = Humanoid();
  if (!model) GTEST_SKIP() << "models/humanoid/humanoid.urdf is missing";
  ConstraintRegistry registry;
  RegisterBuiltinConstraints(registry);
  for (const std::string& type : registry.type_names()) {
    SCOPED_TRACE("constraint type '" + type + "'");
    Problem problem;
    const TrajectoryBlocks blocks = testing::AddTrajectoryTestKnots(problem, model);
    registry.Build(YAML::Load(registry.Get(type).example_yaml), TestContext(model), blocks.knots,
                   problem);
    problem.Finalize();
    const Eigen::VectorXd x = testing::RandomTrajectoryPoint(problem, *model, blocks, 31);
    const Eigen::VectorXd x_warm = testing::RandomTrajectoryPoint(problem, *model, blocks, 32);
    Eigen::VectorXd g(problem.num_constraints());
    Eigen::VectorXd values(problem.jacobian_rows().size());
    const bool hessians = problem.has_exact_hessian();
    const Eigen::VectorXd lambda = Eigen::VectorXd::Ones(problem.num_constraints());
    Eigen::VectorXd hessian(problem.hessian_rows().size());
    problem.EvaluateConstraints(x_warm, g);  // warm up at another point
    problem.EvaluateJacobian(x_warm, values);
    if (hessians) problem.EvaluateHessian(x_warm, 0.0, lambda, hessian);
    int allocations = 0;
    {
      wbp::testing::AllocationFence fence;
      problem.EvaluateConstraints(x, g);
      problem.EvaluateJacobian(x, values);
      if (hessians) problem.EvaluateHessian(x, 0.0, lambda, hessian);
      allocations = fence.Stop();
    }
    if (kTypesCallingFcl.count(type) == 0) {
      EXPECT_EQ(allocations, 0);
    }
    EXPECT_TRUE(g.allFinite());
    EXPECT_TRUE(values.allFinite());
    if (hessians) {
      EXPECT_TRUE(hessian.allFinite());
    }
  }
#endif
}

}  // namespace
}  // namespace wbp
