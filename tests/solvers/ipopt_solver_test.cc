#include "solvers/ipopt/ipopt_solver.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <thread>

#include "solvers/ipopt/mumps_guard.h"
#include "tests/solvers/concurrent_ipopt_solves.h"
#include "tests/solvers/lambda_terms.h"
#include "tests/solvers/solver_test_problems.h"

namespace wbp {
namespace {

using solvers_testing::kHs71Optimum;

TEST(IpoptSolverTest, SolvesHs71WithExactHessian) {
  Problem problem = solvers_testing::MakeHs71Problem(true);
  IpoptOptions options;
  options.hessian = "exact";
  IpoptSolver solver(options);
  const SolveResult result = solver.Solve(problem);
  ASSERT_EQ(result.status, SolveStatus::kSolved) << result.message;
  EXPECT_NEAR(result.cost, kHs71Optimum, 1e-6);
  EXPECT_NEAR(result.x[1], 4.7429994, 1e-5);
  EXPECT_NEAR(result.x[2], 3.8211503, 1e-5);
  EXPECT_NEAR(result.x[3], 1.3794082, 1e-5);
  EXPECT_LE(result.max_violation, options.feasibility_tolerance);
  EXPECT_GT(result.iterations, 0);
  EXPECT_EQ(result.solver, "ipopt");
}

TEST(IpoptSolverTest, SolvesHs71WithLimitedMemoryHessian) {
  Problem problem = solvers_testing::MakeHs71Problem(false);
  IpoptSolver solver;  // "auto": no Hessians in this problem -> limited-memory.
  const SolveResult result = solver.Solve(problem);
  ASSERT_EQ(result.status, SolveStatus::kSolved) << result.message;
  EXPECT_NEAR(result.cost, kHs71Optimum, 1e-6);
}

TEST(IpoptSolverTest, ExactHessianRequestedWithoutHessiansIsInvalid) {
  Problem problem = solvers_testing::MakeHs71Problem(false);
  IpoptOptions options;
  options.hessian = "exact";
  const SolveResult result = IpoptSolver(options).Solve(problem);
  EXPECT_EQ(result.status, SolveStatus::kInvalidProblem);
  EXPECT_NE(result.message.find("Hessian"), std::string::npos) << result.message;
}

TEST(IpoptSolverTest, ExactHessianNeedsFewerIterationsThanLimitedMemory) {
  IpoptOptions exact_options;
  exact_options.hessian = "exact";
  IpoptOptions lbfgs_options;
  lbfgs_options.hessian = "limited-memory";
  Problem exact_problem = solvers_testing::MakeConstrainedRosenbrockProblem(20);
  Problem lbfgs_problem = solvers_testing::MakeConstrainedRosenbrockProblem(20);
  const SolveResult exact = IpoptSolver(exact_options).Solve(exact_problem);
  const SolveResult lbfgs = IpoptSolver(lbfgs_options).Solve(lbfgs_problem);
  ASSERT_EQ(exact.status, SolveStatus::kSolved) << exact.message;
  ASSERT_EQ(lbfgs.status, SolveStatus::kSolved) << lbfgs.message;
  EXPECT_NEAR(exact.cost, lbfgs.cost, 1e-5);
  // A clear difference, not a close call: at least twice as many quasi-Newton iterations.
  EXPECT_LT(2 * exact.iterations, lbfgs.iterations)
      << "exact " << exact.iterations << " vs limited-memory " << lbfgs.iterations;
}

// The constrained Rosenbrock problem of solver_test_problems.h (n = 6) written in the variable
// y = unit * x: cost f(y / unit), row sum(y) / unit = n - 1, bounds and start times unit. With
// `scaled`, the block's scale is `unit` (Problem::SetVariableScales).
Problem MakeRosenbrockInUnits(double unit, bool scaled) {
  const int n = 6;
  Problem problem;
  const BlockId y = problem.AddVariableBlock(VariableBlock::Bounded(
      "y", Eigen::VectorXd::Constant(n, -2.0 * unit), Eigen::VectorXd::Constant(n, 2.0 * unit),
      Eigen::VectorXd::Constant(n, -1.2 * unit)));
  if (scaled) problem.SetVariableScales(y, Eigen::VectorXd::Constant(n, unit));
  problem.AddCost(std::make_shared<solvers_testing::LambdaCost>(
                      "rosenbrock", n,
                      [unit](const Eigen::VectorXd& yv, Eigen::VectorXd* grad) {
                        const Eigen::VectorXd v = yv / unit;
                        double f = 0.0;
                        if (grad) grad->setZero();
                        for (int i = 0; i + 1 < n; ++i) {
                          const double a = v[i + 1] - v[i] * v[i];
                          const double b = 1.0 - v[i];
                          f += 100.0 * a * a + b * b;
                          if (grad) {
                            (*grad)[i] += (-400.0 * a * v[i] - 2.0 * b) / unit;
                            (*grad)[i + 1] += 200.0 * a / unit;
                          }
                        }
                        return f;
                      },
                      [unit](const Eigen::VectorXd& yv, Eigen::MatrixXd* H) {
                        const Eigen::VectorXd v = yv / unit;
                        H->setZero();
                        for (int i = 0; i + 1 < n; ++i) {
                          (*H)(i, i) += 1200.0 * v[i] * v[i] - 400.0 * v[i + 1] + 2.0;
                          (*H)(i, i + 1) += -400.0 * v[i];
                          (*H)(i + 1, i) += -400.0 * v[i];
                          (*H)(i + 1, i + 1) += 200.0;
                        }
                        *H /= unit * unit;
                      }),
                  {y});
  Eigen::VectorXd target(1);
  target[0] = n - 1.0;
  problem.AddConstraint(
      std::make_shared<solvers_testing::LambdaConstraint>(
          "sum", n, target, target,
          [unit](const Eigen::VectorXd& yv, Eigen::VectorXd* g, Eigen::MatrixXd* J) {
            (*g)[0] = yv.sum() / unit;
            if (J) J->setConstant(1.0 / unit);
          },
          [](const Eigen::VectorXd&, const Eigen::VectorXd&, Eigen::MatrixXd* H) { H->setZero(); }),
      {y});
  return problem;
}

TEST(IpoptSolverTest, VariableScalesMakeTheSolveIndependentOfTheUnit) {
  IpoptOptions options;
  options.hessian = "exact";
  // The same problem in a unit 1e6 times larger and 1e3 times smaller than x's: with the
  // scales set, IPOPT works on y / unit = x in both and takes the same steps.
  Problem large = MakeRosenbrockInUnits(1e3, true);
  Problem small = MakeRosenbrockInUnits(1e-3, true);
  const SolveResult a = IpoptSolver(options).Solve(large);
  const SolveResult b = IpoptSolver(options).Solve(small);
  ASSERT_EQ(a.status, SolveStatus::kSolved) << a.message;
  ASSERT_EQ(b.status, SolveStatus::kSolved) << b.message;
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_NEAR(a.cost, b.cost, 1e-9);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(a.x[i] / 1e3, b.x[i] / 1e-3, 1e-7) << i;
  EXPECT_EQ(large.x_scale()[0], 1e3);
  // Without the scales IPOPT sees two different problems: not the same iterations.
  Problem large_unscaled = MakeRosenbrockInUnits(1e3, false);
  Problem small_unscaled = MakeRosenbrockInUnits(1e-3, false);
  const SolveResult c = IpoptSolver(options).Solve(large_unscaled);
  const SolveResult d = IpoptSolver(options).Solve(small_unscaled);
  EXPECT_FALSE(c.status == d.status && c.iterations == d.iterations)
      << "unscaled: " << c.iterations << " and " << d.iterations << " iterations";
  EXPECT_EQ(large_unscaled.x_scale()[0], 1.0);
}

TEST(IpoptSolverTest, UnitQuaternionStaysUnit) {
  Problem problem = solvers_testing::MakeQuaternionProblem();
  const SolveResult result = IpoptSolver().Solve(problem);
  ASSERT_EQ(result.status, SolveStatus::kSolved) << result.message;
  EXPECT_NEAR(result.x.head<4>().norm(), 1.0, 1e-6);
  EXPECT_NEAR(result.x[0], std::sqrt(0.75), 1e-5);
  EXPECT_NEAR(result.x[1], 0.5, 1e-5);
  EXPECT_NEAR(result.cost, solvers_testing::kQuaternionOptimum, 1e-6);
}

TEST(IpoptSolverTest, BoundsOnlyProblem) {
  Problem problem = solvers_testing::MakeBoundedQuadraticProblem();
  const SolveResult result = IpoptSolver().Solve(problem);
  ASSERT_EQ(result.status, SolveStatus::kSolved) << result.message;
  EXPECT_NEAR(result.x[0], 2.0, 1e-6);
  EXPECT_NEAR(result.x[1], 0.0, 1e-6);
  EXPECT_NEAR(result.cost, 2.0, 1e-6);
}

TEST(IpoptSolverTest, InfeasibleProblemIsReportedInfeasible) {
  Problem problem = solvers_testing::MakeInfeasibleProblem();
  const SolveResult result = IpoptSolver().Solve(problem);
  EXPECT_EQ(result.status, SolveStatus::kInfeasible) << result.message;
  EXPECT_GT(result.max_violation, 0.1);
  // The message names a violated row.
  EXPECT_TRUE(result.message.find("disc") != std::string::npos ||
              result.message.find("far_half_plane") != std::string::npos)
      << result.message;
}

TEST(IpoptSolverTest, IterationLimit) {
  Problem problem = solvers_testing::MakeConstrainedRosenbrockProblem(20);
  IpoptOptions options;
  options.max_iterations = 3;
  const SolveResult result = IpoptSolver(options).Solve(problem);
  EXPECT_EQ(result.status, SolveStatus::kIterationLimit) << result.message;
  EXPECT_EQ(result.iterations, 3);
}

TEST(IpoptSolverTest, TimeLimit) {
  Problem problem = solvers_testing::MakeConstrainedRosenbrockProblem(20);
  IpoptOptions options;
  options.max_seconds = 1e-6;
  const SolveResult result = IpoptSolver(options).Solve(problem);
  EXPECT_EQ(result.status, SolveStatus::kTimeLimit) << result.message;
}

TEST(IpoptSolverTest, NanIsNumericalError) {
  Problem problem = solvers_testing::MakeNanProblem();
  const SolveResult result = IpoptSolver().Solve(problem);
  EXPECT_EQ(result.status, SolveStatus::kNumericalError) << result.message;
  EXPECT_NE(result.message.find("log_x"), std::string::npos) << result.message;
}

TEST(IpoptSolverTest, CallbackCancels) {
  Problem problem = solvers_testing::MakeConstrainedRosenbrockProblem(20);
  IpoptOptions options;
  int calls = 0;
  options.callback = [&calls](const IterationInfo& info) { return ++calls < 2; };
  const SolveResult result = IpoptSolver(options).Solve(problem);
  EXPECT_EQ(result.status, SolveStatus::kCancelled) << result.message;
  EXPECT_EQ(calls, 2);
}

TEST(IpoptSolverTest, WrongInitialSizeIsInvalid) {
  Problem problem = solvers_testing::MakeHs71Problem();
  const SolveResult result = IpoptSolver().Solve(problem, Eigen::VectorXd::Zero(3));
  EXPECT_EQ(result.status, SolveStatus::kInvalidProblem);
  EXPECT_NE(result.message.find("size 3"), std::string::npos) << result.message;
}

// A primal start at the answer flagged near_solution starts with the small barrier parameter:
// IPOPT then needs fewer iterations than from the same point with its default mu_init, and
// reaches the same optimum.
TEST(IpoptSolverTest, NearSolutionPrimalStartUsesSmallBarrierParameter) {
  Problem problem = solvers_testing::MakeHs71Problem(true);
  IpoptSolver solver;
  const SolveResult first = solver.Solve(problem);
  ASSERT_EQ(first.status, SolveStatus::kSolved) << first.message;
  WarmStart start;
  start.x = first.x;
  const SolveResult plain = solver.Solve(problem, start);
  start.near_solution = true;
  const SolveResult near = solver.Solve(problem, start);
  ASSERT_EQ(plain.status, SolveStatus::kSolved) << plain.message;
  ASSERT_EQ(near.status, SolveStatus::kSolved) << near.message;
  EXPECT_NE(near.message.find("primal warm start (mu_init 1e-05)"), std::string::npos)
      << near.message;
  EXPECT_EQ(plain.message.find("primal warm start"), std::string::npos) << plain.message;
  EXPECT_NEAR(near.cost, kHs71Optimum, 1e-6);
  EXPECT_LT(near.iterations, plain.iterations);
  // 0 turns it off: the same iterations as without the flag.
  IpoptOptions off;
  off.primal_warm_start_mu_init = 0.0;
  const SolveResult near_off = IpoptSolver(off).Solve(problem, start);
  EXPECT_EQ(near_off.iterations, plain.iterations);
}

// A rank-deficient Jacobian (the same sphere row twice, scaled): IPOPT regularises the
// constraint block with jacobian_regularization * mu^(1/4). With IPOPT's default and with a
// large value the solve reaches the exact answer (the regularisation changes the steps, not
// the solution). On this small problem the iteration counts happen to be equal; that the
// option reaches IPOPT is seen on the humanoid walk (docs/solvers.md).
// min |x - a|^2 on the sphere |x|^2 = 6, with the sphere's row given twice (scaled): a
// rank-deficient Jacobian. The answer is a scaled onto the sphere: SphereTwiceAnswer().
Problem MakeSphereTwiceProblem() {
  // min |x - a|^2 on the sphere |x|^2 = 6: the answer is a scaled onto the sphere.
  Problem problem;
  const BlockId x = problem.AddVariableBlock(
      VariableBlock::Bounded("x", Eigen::VectorXd::Constant(6, -5.0),
                             Eigen::VectorXd::Constant(6, 5.0), Eigen::VectorXd::Constant(6, 0.5)));
  const Eigen::VectorXd a = (Eigen::VectorXd(6) << 1, 2, 3, 0, -1, 0.5).finished();
  problem.AddCost(std::make_shared<solvers_testing::LambdaCost>(
                      "distance", 6,
                      [a](const Eigen::VectorXd& v, Eigen::VectorXd* grad) {
                        if (grad) *grad = 2.0 * (v - a);
                        return (v - a).squaredNorm();
                      },
                      [](const Eigen::VectorXd&, Eigen::MatrixXd* H) {
                        *H = 2.0 * Eigen::MatrixXd::Identity(6, 6);
                      }),
                  {x});
  problem.AddConstraint(
      std::make_shared<solvers_testing::LambdaConstraint>(
          "sphere_twice", 6, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(),
          [](const Eigen::VectorXd& v, Eigen::VectorXd* g, Eigen::MatrixXd* J) {
            const double r = v.squaredNorm() - 6.0;
            *g = Eigen::Vector2d(r, 2.0 * r);
            if (J) {
              J->row(0) = 2.0 * v.transpose();
              J->row(1) = 4.0 * v.transpose();
            }
          },
          [](const Eigen::VectorXd&, const Eigen::VectorXd& lambda, Eigen::MatrixXd* H) {
            *H = (2.0 * lambda[0] + 4.0 * lambda[1]) * Eigen::MatrixXd::Identity(6, 6);
          }),
      {x});
  return problem;
}

Eigen::VectorXd SphereTwiceAnswer() {
  const Eigen::VectorXd a = (Eigen::VectorXd(6) << 1, 2, 3, 0, -1, 0.5).finished();
  return a * std::sqrt(6.0) / a.norm();
}

// Runs HS071 in one thread and a constrained Rosenbrock in another, `per_thread` times each,
// with `options`; returns how many of each were solved to the right answer.
std::array<int, 2> SolvesInTwoThreads(const IpoptOptions& options, int per_thread) {
  std::array<int, 2> solved = {0, 0};
  std::thread threads[2];
  for (int t = 0; t < 2; ++t)
    threads[t] = std::thread([t, &solved, &options, per_thread] {
      for (int i = 0; i < per_thread; ++i) {
        Problem problem = t == 0 ? solvers_testing::MakeHs71Problem()
                                 : solvers_testing::MakeConstrainedRosenbrockProblem(20);
        const SolveResult result = IpoptSolver(options).Solve(problem);
        const bool right_answer =
            t == 0 ? std::abs(result.cost - kHs71Optimum) <= 1e-6 : result.max_violation <= 1e-6;
        if (result.status == SolveStatus::kSolved && right_answer) ++solved[t];
      }
    });
  for (std::thread& thread : threads) thread.join();
  return solved;
}

TEST(IpoptSolverTest, ARankDeficientJacobianSolvesWithAnyRegularization) {
  auto make = MakeSphereTwiceProblem;
  IpoptOptions small, large;
  small.hessian = large.hessian = "exact";
  large.jacobian_regularization = 10.0;
  Problem first = make(), second = make();
  const SolveResult with_small = IpoptSolver(small).Solve(first);
  const SolveResult with_large = IpoptSolver(large).Solve(second);
  ASSERT_EQ(with_small.status, SolveStatus::kSolved) << with_small.message;
  ASSERT_EQ(with_large.status, SolveStatus::kSolved) << with_large.message;
  EXPECT_NEAR(with_small.cost, with_large.cost, 1e-6);
  EXPECT_LT((with_large.x - SphereTwiceAnswer()).norm(), 1e-6);
  EXPECT_LT((with_small.x - SphereTwiceAnswer()).norm(), 1e-6);
  IpoptOptions negative;
  negative.jacobian_regularization = -1.0;
  std::string error;
  EXPECT_FALSE(negative.Validate(&error));
  EXPECT_NE(error.find("jacobian_regularization"), std::string::npos) << error;
}

// wbp's own LDL^T (ipopt_linear_solver "ldl") against MUMPS on problems with inequality
// rows, bounds, a unit quaternion and a rank-deficient Jacobian: the same answers.
TEST(IpoptSolverTest, TheLdlLinearSolverFindsWhatMumpsFinds) {
  struct Case {
    const char* name;
    Problem (*make)();
  };
  const Case cases[] = {
      {"hs71", [] { return solvers_testing::MakeHs71Problem(true); }},
      {"rosenbrock", [] { return solvers_testing::MakeConstrainedRosenbrockProblem(20); }},
      {"quaternion", [] { return solvers_testing::MakeQuaternionProblem(); }},
      {"bounded_quadratic", [] { return solvers_testing::MakeBoundedQuadraticProblem(); }},
  };
  for (const Case& c : cases) {
    IpoptOptions mumps, ldl;
    mumps.ipopt_linear_solver = "mumps";
    ldl.ipopt_linear_solver = "ldl";
    Problem a = c.make(), b = c.make();
    const SolveResult with_mumps = IpoptSolver(mumps).Solve(a);
    const SolveResult with_ldl = IpoptSolver(ldl).Solve(b);
    ASSERT_EQ(with_mumps.status, SolveStatus::kSolved) << c.name << ": " << with_mumps.message;
    ASSERT_EQ(with_ldl.status, SolveStatus::kSolved) << c.name << ": " << with_ldl.message;
    EXPECT_NEAR(with_ldl.cost, with_mumps.cost, 1e-6 * (1.0 + std::abs(with_mumps.cost))) << c.name;
    EXPECT_LT((with_ldl.x - with_mumps.x).lpNorm<Eigen::Infinity>(), 1e-4) << c.name;
    EXPECT_LE(with_ldl.max_violation, ldl.feasibility_tolerance) << c.name;
  }
}

TEST(IpoptSolverTest, TheLdlLinearSolverHandlesARankDeficientJacobian) {
  // The KKT matrix is singular until IPOPT regularises it, which the factorisation must report.
  Problem problem = MakeSphereTwiceProblem();
  IpoptOptions options;
  options.ipopt_linear_solver = "ldl";
  const SolveResult result = IpoptSolver(options).Solve(problem);
  ASSERT_EQ(result.status, SolveStatus::kSolved) << result.message;
  EXPECT_LT((result.x - SphereTwiceAnswer()).norm(), 1e-6);
}

// The LDL^T keeps its state in IPOPT's arrays, so solves in two threads need no lock.
TEST(IpoptSolverTest, TheLdlLinearSolverSolvesInTwoThreads) {
  IpoptOptions options;
  options.ipopt_linear_solver = "ldl";
  const std::array<int, 2> solved = SolvesInTwoThreads(options, 10);
  EXPECT_EQ(solved[0], 10);
  EXPECT_EQ(solved[1], 10);
}

TEST(IpoptSolverTest, AnUnknownLinearSolverIsAnInvalidProblem) {
  IpoptOptions options;
  options.ipopt_linear_solver = "no_such_solver";
  std::string error;
  EXPECT_FALSE(options.Validate(&error));
  EXPECT_NE(error.find("ipopt_linear_solver must be"), std::string::npos) << error;
  EXPECT_NE(error.find("no_such_solver"), std::string::npos) << error;
  Problem problem = solvers_testing::MakeHs71Problem();
  const SolveResult result = IpoptSolver(options).Solve(problem);
  EXPECT_EQ(result.status, SolveStatus::kInvalidProblem);
  EXPECT_NE(result.message.find("ipopt_linear_solver"), std::string::npos) << result.message;
}

TEST(IpoptSolverTest, OptionsValidate) {
  std::string error;
  IpoptOptions options;
  EXPECT_TRUE(options.Validate(&error)) << error;
  options.hessian = "newton";
  EXPECT_FALSE(options.Validate(&error));
  EXPECT_NE(error.find("hessian"), std::string::npos);
  options = IpoptOptions();
  options.print_level = 13;
  EXPECT_FALSE(options.Validate(&error));
  options = IpoptOptions();
  options.primal_warm_start_mu_init = -1e-3;
  EXPECT_FALSE(options.Validate(&error));
  EXPECT_NE(error.find("primal_warm_start_mu_init"), std::string::npos);
  options = IpoptOptions();
  options.bound_relax_factor = std::nan("");
  EXPECT_FALSE(options.Validate(&error));
  EXPECT_NE(error.find("bound_relax_factor"), std::string::npos);
  options = IpoptOptions();
  EXPECT_DOUBLE_EQ(options.EffectiveBoundRelaxFactor(), 1e-8);  // IPOPT's, at the default 1e-6
  options.feasibility_tolerance = 1e-8;
  EXPECT_DOUBLE_EQ(options.EffectiveBoundRelaxFactor(), 1e-10);  // 1e-2 x a tighter tolerance
  options.bound_relax_factor = 0.0;
  EXPECT_DOUBLE_EQ(options.EffectiveBoundRelaxFactor(), 0.0);
  options = IpoptOptions();
  options.max_iterations = 0;
  EXPECT_FALSE(options.Validate(&error));
  const SolveResult result = [&] {
    Problem problem = solvers_testing::MakeHs71Problem();
    return IpoptSolver(options).Solve(problem);
  }();
  EXPECT_EQ(result.status, SolveStatus::kInvalidProblem);
}

// min h subject to y = 300 h, h in [0.01, 0.02]: h ends at its lower bound, which IPOPT
// relaxes by bound_relax_factor. Projected back into the bound, the point would miss the row by
// 300 times the relaxation (3e-6 with IPOPT's 1e-8).
Problem MakeSensitiveRowAtABound() {
  Problem problem;
  const BlockId x = problem.AddVariableBlock(
      VariableBlock::Bounded("h_y", Eigen::Vector2d(0.01, -10.0), Eigen::Vector2d(0.02, 10.0),
                             Eigen::Vector2d(0.015, 1.0)));
  problem.AddCost(std::make_shared<solvers_testing::LambdaCost>(
                      "h", 2,
                      [](const Eigen::VectorXd& v, Eigen::VectorXd* grad) {
                        if (grad) *grad = Eigen::Vector2d(1.0, 0.0);
                        return v[0];
                      },
                      [](const Eigen::VectorXd&, Eigen::MatrixXd* H) { H->setZero(); }),
                  {x});
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(1);
  problem.AddConstraint(
      std::make_shared<solvers_testing::LambdaConstraint>(
          "y_is_300_h", 2, zero, zero,
          [](const Eigen::VectorXd& v, Eigen::VectorXd* g, Eigen::MatrixXd* J) {
            (*g)[0] = v[1] - 300.0 * v[0];
            if (J) *J << -300.0, 1.0;
          },
          [](const Eigen::VectorXd&, const Eigen::VectorXd&, Eigen::MatrixXd* H) { H->setZero(); }),
      {x});
  return problem;
}

TEST(IpoptSolverTest, TheFinalPointKeepsItsRowsRatherThanItsRelaxedBounds) {
  // IPOPT's point as it is: the row holds to IPOPT's precision, h is within the relaxation
  // (1e-8 x max(1, 0.01)) of its bound.
  Problem problem = MakeSensitiveRowAtABound();
  const SolveResult result = IpoptSolver().Solve(problem);
  ASSERT_EQ(result.status, SolveStatus::kSolved) << result.message;
  EXPECT_LT(std::abs(result.x[1] - 300.0 * result.x[0]), 1e-9);
  EXPECT_GT(result.x[0], 0.01 - 1.01e-8);
  EXPECT_LT(result.x[0], 0.01 + 1e-8);
  EXPECT_LE(result.max_violation, 1.01e-8);
  // A tighter tolerance relaxes the bounds less (1e-2 x 1e-9).
  Problem tight = MakeSensitiveRowAtABound();
  IpoptOptions options;
  options.feasibility_tolerance = 1e-9;
  const SolveResult tight_result = IpoptSolver(options).Solve(tight);
  ASSERT_EQ(tight_result.status, SolveStatus::kSolved) << tight_result.message;
  EXPECT_GT(tight_result.x[0], 0.01 - 1.01e-11);
  EXPECT_LE(tight_result.max_violation, 1e-9);
}

TEST(IpoptSolverTest, TwoSolvesInTwoThreads) {
  // Repeated solves in both threads so that they really overlap (without the MUMPS lock this
  // crashed within a few solves); each thread checks its own answers.
  IpoptOptions options;
  options.ipopt_linear_solver = "mumps";
  const std::array<int, 2> solved = SolvesInTwoThreads(options, 10);
  EXPECT_EQ(solved[0], 10);
  EXPECT_EQ(solved[1], 10);
}

// Linked normally (libwbp_solvers before IPOPT's dependencies), IPOPT calls wbp's dmumps_c
// override: the start-up check sees it called and says where it lives.
TEST(IpoptSolverTest, MumpsOverrideIsInUseWhenLinkedNormally) {
  const MumpsProtectionReport& report = IpoptMumpsProtection();
  EXPECT_EQ(report.protection, MumpsProtection::kInterposer) << report.reason;
  EXPECT_NE(report.reason.find("libwbp_solvers"), std::string::npos) << report.reason;
}

// The fallback, forced: every solve holds the process-wide lock, so solves in two threads
// never overlap and all succeed. (mumps_rtld_local_test reaches the fallback the real way.)
TEST(IpoptSolverTest, WholeSolveLockSerialisesSolves) {
  ForceIpoptWholeSolveLock(true);
  bool overlapped = true;
  const int solved = solvers_testing::ConcurrentHs71Solves(5, &overlapped);
  ForceIpoptWholeSolveLock(false);
  EXPECT_EQ(solved, 10);
  EXPECT_FALSE(overlapped);
}

}  // namespace
}  // namespace wbp
