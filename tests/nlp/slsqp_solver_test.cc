#include "solvers/nlopt/slsqp_solver.h"

#include <gtest/gtest.h>

#include <thread>

#include "tests/nlp/test_problems.h"

namespace wbp {
namespace {

using testing::ExpectedOutcome;
using testing::TestProblem;

TEST(SlsqpOptions, Validate) {
  SlsqpOptions options;
  std::string error;
  EXPECT_TRUE(options.Validate(&error)) << error;
  options.xtol_relative = -1.0;
  EXPECT_FALSE(options.Validate(&error));
  EXPECT_NE(error.find("xtol_relative"), std::string::npos);
  options = SlsqpOptions();
  options.polish_steps = -1;
  EXPECT_FALSE(options.Validate(&error));
  EXPECT_NE(error.find("polish_steps"), std::string::npos);
  options = SlsqpOptions();
  options.max_iterations = 0;
  EXPECT_FALSE(options.Validate(&error));
  EXPECT_NE(error.find("max_iterations"), std::string::npos);
  // Invalid options are reported, not thrown.
  TestProblem test = testing::MakeHs071();
  const SolveResult result = SlsqpSolver(options).Solve(test.problem);
  EXPECT_EQ(result.status, SolveStatus::kInvalidProblem);
  EXPECT_NE(result.message.find("max_iterations"), std::string::npos);
}

class SlsqpOnTestProblem : public ::testing::TestWithParam<std::string> {};

TEST_P(SlsqpOnTestProblem, ReachesPublishedOptimum) {
  TestProblem test = testing::MakeTestProblem(GetParam());
  ASSERT_EQ(test.expected, ExpectedOutcome::kOptimum);
  SlsqpOptions options;
  options.optimality_tolerance = 1e-12;
  const SolveResult result = SlsqpSolver(options).Solve(test.problem);
  ASSERT_EQ(result.status, SolveStatus::kSolved) << test.name << ": " << result.message;
  EXPECT_LE(testing::DistanceToOptimum(test, result.x), test.x_tolerance)
      << test.name << ": x = " << result.x.transpose() << ", x* = " << test.x_star.transpose();
  const double cost =
      test.problem.EvaluateCost(testing::NormalizeQuaternions(test, result.x), nullptr);
  EXPECT_NEAR(cost, test.f_star, test.f_tolerance * std::max(1.0, std::abs(test.f_star)))
      << test.name;
  EXPECT_LE(result.max_violation, options.feasibility_tolerance);
  EXPECT_EQ(result.solver, "slsqp");
  EXPECT_GT(result.iterations, 0);
  EXPECT_GE(result.function_evaluations, result.iterations);
}

INSTANTIATE_TEST_SUITE_P(PublishedOptima, SlsqpOnTestProblem,
                         ::testing::Values("hs071", "hs006", "hs007", "hs021", "hs035",
                                           "disk_rosenbrock", "quaternion_alignment"));

TEST(SlsqpSolver, QuaternionStaysUnit) {
  TestProblem test = testing::MakeQuaternionAlignment();
  const SolveResult result = SlsqpSolver().Solve(test.problem);
  ASSERT_EQ(result.status, SolveStatus::kSolved) << result.message;
  EXPECT_NEAR(result.x.squaredNorm(), 1.0, 1e-6);
}

TEST(SlsqpSolver, ReportsInfeasibleWithRowNames) {
  TestProblem test = testing::MakeInfeasible();
  const SolveResult result = SlsqpSolver().Solve(test.problem);
  EXPECT_EQ(result.status, SolveStatus::kInfeasible) << result.message;
  EXPECT_GT(result.max_violation, 0.1);
  EXPECT_TRUE(result.message.find("disk[0]") != std::string::npos ||
              result.message.find("half_plane[0]") != std::string::npos)
      << result.message;
}

// A coarse cost tolerance makes NLopt's SLSQP stop (FTOL_REACHED) before the point is feasible:
// without polish that is reported infeasible, with it the point is moved onto the constraints.
TEST(SlsqpSolver, PolishesAnInfeasibleStop) {
  SlsqpOptions options;
  options.optimality_tolerance = 0.5;
  options.polish_steps = 0;
  TestProblem unpolished = testing::MakeHs071();
  const SolveResult stalled = SlsqpSolver(options).Solve(unpolished.problem);
  ASSERT_EQ(stalled.status, SolveStatus::kInfeasible) << stalled.message;
  EXPECT_NE(stalled.message.find("FTOL_REACHED"), std::string::npos) << stalled.message;
  options.polish_steps = 5;
  TestProblem polished = testing::MakeHs071();
  const SolveResult result = SlsqpSolver(options).Solve(polished.problem);
  ASSERT_EQ(result.status, SolveStatus::kSolved) << result.message;
  EXPECT_LE(polished.problem.MaxViolation(result.x), options.feasibility_tolerance);
  EXPECT_NE(result.message.find("feasibility polish"), std::string::npos) << result.message;
  // The polish is a small correction: the cost stays near the stalled one.
  EXPECT_NEAR(result.cost, stalled.cost, 0.1 * std::abs(stalled.cost) + stalled.max_violation);
}

TEST(SlsqpSolver, ReportsIterationLimit) {
  TestProblem test = testing::MakeHs071();
  SlsqpOptions options;
  options.max_iterations = 3;
  const SolveResult result = SlsqpSolver(options).Solve(test.problem);
  EXPECT_EQ(result.status, SolveStatus::kIterationLimit) << result.message;
  EXPECT_EQ(result.iterations, 3);
  EXPECT_EQ(result.x.size(), 4);
  EXPECT_NE(result.message.find("max_iterations (3"), std::string::npos) << result.message;
}

TEST(SlsqpSolver, ReportsEvaluationLimit) {
  // The disk Rosenbrock needs line-search trials: 5 evaluations are fewer than its iterations.
  TestProblem test = testing::MakeDiskRosenbrock();
  SlsqpOptions options;
  options.max_evaluations = 5;
  const SolveResult result = SlsqpSolver(options).Solve(test.problem);
  EXPECT_EQ(result.status, SolveStatus::kIterationLimit) << result.message;
  EXPECT_EQ(result.function_evaluations, 5);
  EXPECT_LE(result.iterations, 5);
  EXPECT_NE(result.message.find("max_evaluations (5"), std::string::npos) << result.message;
}

TEST(SlsqpSolver, CountsMajorIterationsNotLineSearchTrials) {
  TestProblem test = testing::MakeDiskRosenbrock();
  int callbacks = 0;
  SlsqpOptions options;
  options.callback = [&callbacks](const IterationInfo& info) {
    EXPECT_EQ(info.iteration, ++callbacks);
    return true;
  };
  const SolveResult result = SlsqpSolver(options).Solve(test.problem);
  ASSERT_EQ(result.status, SolveStatus::kSolved) << result.message;
  EXPECT_EQ(callbacks, result.iterations);
  // SLSQP backtracks on this problem: some evaluations are line-search trials.
  EXPECT_GT(result.function_evaluations, result.iterations);
}

TEST(SlsqpSolver, ReportsTimeLimit) {
  TestProblem test = testing::MakePendulumSwingUp(21, 2.0);
  SlsqpOptions options;
  options.max_seconds = 1e-9;  // Exceeded by the time NLopt first checks it.
  const SolveResult result = SlsqpSolver(options).Solve(test.problem);
  EXPECT_EQ(result.status, SolveStatus::kTimeLimit) << result.message;
}

TEST(SlsqpSolver, ReportsNaNWithTermName) {
  TestProblem test = testing::MakeNanEvaluation();
  const SolveResult result = SlsqpSolver().Solve(test.problem);
  EXPECT_EQ(result.status, SolveStatus::kNumericalError) << result.message;
  EXPECT_NE(result.message.find("constraint 'sqrt_domain'"), std::string::npos) << result.message;
  ASSERT_EQ(result.x.size(), 1);
  EXPECT_TRUE(std::isfinite(result.x[0]));
}

TEST(SlsqpSolver, CallbackSeesProgressAndCancels) {
  TestProblem test = testing::MakeHs071();
  SlsqpOptions options;
  std::vector<IterationInfo> seen;
  options.callback = [&seen](const IterationInfo& info) {
    seen.push_back(info);
    return info.iteration < 4;
  };
  const SolveResult result = SlsqpSolver(options).Solve(test.problem);
  EXPECT_EQ(result.status, SolveStatus::kCancelled) << result.message;
  ASSERT_EQ(seen.size(), 4u);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(seen[i].iteration, i + 1);
  // The first evaluation is at the start (1, 5, 5, 1): cost 1*1*(1+5+5)+5 = 16, sphere 52 != 40.
  EXPECT_DOUBLE_EQ(seen[0].cost, 16.0);
  EXPECT_DOUBLE_EQ(seen[0].max_violation, 12.0);
  EXPECT_NE(result.message.find("iteration 4"), std::string::npos) << result.message;
}

TEST(SlsqpSolver, RejectsWrongStartSize) {
  TestProblem test = testing::MakeHs071();
  const SolveResult result = SlsqpSolver().Solve(test.problem, Eigen::VectorXd::Zero(3));
  EXPECT_EQ(result.status, SolveStatus::kInvalidProblem);
  EXPECT_NE(result.message.find("initial point has size 3, expected 4"), std::string::npos)
      << result.message;
}

TEST(SlsqpSolver, SolvesPendulumSwingUp) {
  TestProblem test = testing::MakePendulumSwingUp(21, 2.0);
  SlsqpOptions options;
  const SolveResult result = SlsqpSolver(options).Solve(test.problem);
  ASSERT_EQ(result.status, SolveStatus::kSolved) << result.message;
  EXPECT_LE(result.max_violation, options.feasibility_tolerance);
  EXPECT_GT(result.cost, 0.0);
  EXPECT_NEAR(result.x[3 * 20], std::acos(-1.0), 1e-9);  // theta at the last knot
}

TEST(SlsqpSolver, TwoSolvesInTwoThreads) {
  // Reference results, sequentially.
  TestProblem hs071 = testing::MakeHs071();
  TestProblem pendulum = testing::MakePendulumSwingUp(21, 2.0);
  SlsqpOptions options;
  options.max_iterations = 2000;
  const SolveResult hs071_reference = SlsqpSolver(options).Solve(hs071.problem);
  const SolveResult pendulum_reference = SlsqpSolver(options).Solve(pendulum.problem);

  // The same solves at once, each thread with its own Problem and solver.
  TestProblem hs071_copy = testing::MakeHs071();
  TestProblem pendulum_copy = testing::MakePendulumSwingUp(21, 2.0);
  SolveResult hs071_result, pendulum_result;
  std::thread first([&] {
    for (int repeat = 0; repeat < 3; ++repeat)
      hs071_result = SlsqpSolver(options).Solve(hs071_copy.problem);
  });
  std::thread second([&] { pendulum_result = SlsqpSolver(options).Solve(pendulum_copy.problem); });
  first.join();
  second.join();
  EXPECT_EQ(hs071_result.status, SolveStatus::kSolved) << hs071_result.message;
  EXPECT_EQ(pendulum_result.status, SolveStatus::kSolved) << pendulum_result.message;
  // SLSQP is deterministic: concurrent solves give bit-identical results.
  EXPECT_EQ(hs071_result.x, hs071_reference.x);
  EXPECT_EQ(pendulum_result.x, pendulum_reference.x);
  EXPECT_EQ(pendulum_result.iterations, pendulum_reference.iterations);
}

}  // namespace
}  // namespace wbp

namespace wbp {
namespace {

/// The example of docs/nlp.md, kept compiling and working here.
class PointAt : public ConstraintBlock {
 public:
  explicit PointAt(Eigen::Vector3d target) : ConstraintBlock("point_at"), target_(target) {}
  int num_rows() const override { return 3; }
  std::vector<int> block_sizes() const override { return {3}; }
  Eigen::VectorXd lower_bounds() const override { return Eigen::Vector3d::Zero(); }
  Eigen::VectorXd upper_bounds() const override { return Eigen::Vector3d::Zero(); }
  std::vector<SparsityPattern> jacobian_structure() const override {
    SparsityPattern identity;
    for (int i = 0; i < 3; ++i) identity.Add(i, i);
    return {identity};
  }
  void Evaluate(const TermContext& x, Eigen::Ref<Eigen::VectorXd> g,
                const BlockOutputs* jacobian) const override {
    g = x[0] - target_;
    if (jacobian) (*jacobian)[0].setOnes();  // the three diagonal entries
  }
  bool has_hessian() const override { return true; }  // linear: empty Hessian structure

 private:
  Eigen::Vector3d target_;
};

TEST(SlsqpSolver, DocsExample) {
  Problem problem;
  const BlockId p = problem.AddVariableBlock(VariableBlock::Free("p_WF", 3));
  problem.AddConstraint(std::make_shared<PointAt>(Eigen::Vector3d(0.1, 0.2, 0.3)), {p});
  problem.Finalize();
  auto solver = MakeSolver("slsqp");
  const SolveResult result = solver->Solve(problem);
  ASSERT_EQ(result.status, SolveStatus::kSolved) << result.message;
  EXPECT_LT((result.x - Eigen::Vector3d(0.1, 0.2, 0.3)).norm(), 1e-9);
}

}  // namespace
}  // namespace wbp
