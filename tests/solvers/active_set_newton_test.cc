// The IPOPT backend's re-solve step (solvers/ipopt/active_set_newton.h): from a nearby
// problem's primal-dual answer, Newton's method on the KKT conditions with the active set
// following the iterates. It must reach the answer IPOPT reaches from a cold start, with the
// active set changed where the problem's change requires it, and hand over to IPOPT where it
// cannot (a start that is not a minimum).
#include "solvers/ipopt/active_set_newton.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "core/nlp/problem.h"
#include "solvers/ipopt/ipopt_solver.h"
#include "tests/solvers/lambda_terms.h"

namespace wbp {
namespace {

using solvers_testing::LambdaConstraint;
using solvers_testing::LambdaCost;

bool IpoptBuilt() {
  for (const std::string& name : AvailableSolvers())
    if (name == "ipopt") return true;
  return false;
}

// min |x - target|^2 + 0.1 x0 x1 over x in R^3 with x2 in [-0.2, 2], subject to the disc
// x0^2 + x1^2 <= 1 and the half-plane x1 - x0 >= -0.5. With the target (2, 0.3, -1) the disc,
// the half-plane and x2's lower bound are active; with (0.3, 2, 0.5) only the disc is.
Problem MakeDiscProblem(const Eigen::Vector3d& target) {
  Problem problem;
  Eigen::VectorXd lower(3), upper(3), initial(3);
  lower << -10, -10, -0.2;
  upper << 10, 10, 2;
  initial << 0, 0, 0;
  problem.AddVariableBlock(VariableBlock::Bounded("x", lower, upper, initial));
  const BlockId x = problem.GetBlockId("x");
  problem.AddCost(std::make_shared<LambdaCost>(
                      "distance", 3,
                      [target](const Eigen::VectorXd& v, Eigen::VectorXd* grad) {
                        if (grad) {
                          *grad = 2.0 * (v - target);
                          (*grad)[0] += 0.1 * v[1];
                          (*grad)[1] += 0.1 * v[0];
                        }
                        return (v - target).squaredNorm() + 0.1 * v[0] * v[1];
                      },
                      [](const Eigen::VectorXd&, Eigen::MatrixXd* H) {
                        *H = 2.0 * Eigen::MatrixXd::Identity(3, 3);
                        (*H)(0, 1) = (*H)(1, 0) = 0.1;
                      }),
                  {x});
  problem.AddConstraint(
      std::make_shared<LambdaConstraint>(
          "disc", 3, Eigen::VectorXd::Constant(1, -1e20), Eigen::VectorXd::Constant(1, 1.0),
          [](const Eigen::VectorXd& v, Eigen::VectorXd* g, Eigen::MatrixXd* J) {
            (*g)[0] = v[0] * v[0] + v[1] * v[1];
            if (J) *J << 2 * v[0], 2 * v[1], 0;
          },
          [](const Eigen::VectorXd&, const Eigen::VectorXd& l, Eigen::MatrixXd* H) {
            H->setZero();
            (*H)(0, 0) = (*H)(1, 1) = 2 * l[0];
          }),
      {x});
  problem.AddConstraint(
      std::make_shared<LambdaConstraint>(
          "half_plane", 3, Eigen::VectorXd::Constant(1, -0.5), Eigen::VectorXd::Constant(1, 1e20),
          [](const Eigen::VectorXd& v, Eigen::VectorXd* g, Eigen::MatrixXd* J) {
            (*g)[0] = v[1] - v[0];
            if (J) *J << -1, 1, 0;
          },
          [](const Eigen::VectorXd&, const Eigen::VectorXd&, Eigen::MatrixXd* H) { H->setZero(); }),
      {x});
  problem.Finalize();
  return problem;
}

IpoptOptions WithNewton(int iterations) {
  IpoptOptions options;
  options.warm_start_newton_iterations = iterations;
  return options;
}

// The disc problem solved for `first`, then for `moved` cold and warm (near_solution, from the
// first answer, with the Newton step on).
struct Resolve {
  SolveResult previous, cold, warm;
};
Resolve ResolveMoved(const Eigen::Vector3d& first, const Eigen::Vector3d& moved_target,
                     Problem* moved) {
  Resolve r;
  Problem problem = MakeDiscProblem(first);
  r.previous = IpoptSolver().Solve(problem);
  *moved = MakeDiscProblem(moved_target);
  r.cold = IpoptSolver().Solve(*moved);
  WarmStart start = WarmStart::FromResult(r.previous);
  start.near_solution = true;
  r.warm = IpoptSolver(WithNewton(20)).Solve(*moved, start);
  return r;
}

// The answer of the moved problem: Newton from the first problem's answer reaches IPOPT's cold
// answer (x and multipliers), with the half-plane and the bound leaving the active set; IPOPT
// does not run.
TEST(ActiveSetNewtonTest, ReachesTheMovedProblemsAnswerWithAnotherActiveSet) {
  if (!IpoptBuilt()) GTEST_SKIP() << "ipopt is not built";
  Problem moved;
  const auto [previous, cold, warm] =
      ResolveMoved(Eigen::Vector3d(2, 0.3, -1), Eigen::Vector3d(0.3, 2, 0.5), &moved);
  ASSERT_TRUE(previous.ok()) << previous.message;
  // All three active at the first answer.
  EXPECT_NEAR(previous.x.head<2>().squaredNorm(), 1.0, 1e-7);
  EXPECT_NEAR(previous.x[1] - previous.x[0], -0.5, 1e-7);
  EXPECT_NEAR(previous.x[2], -0.2, 1e-7);
  ASSERT_TRUE(cold.ok()) << cold.message;
  ASSERT_TRUE(warm.ok()) << warm.message;
  EXPECT_NE(warm.message.find("active-set Newton"), std::string::npos) << warm.message;
  EXPECT_NE(warm.message.find("IPOPT not run"), std::string::npos) << warm.message;
  EXPECT_NE(warm.message.find("dropped"), std::string::npos) << warm.message;
  EXPECT_LE(warm.iterations, 8);
  EXPECT_LE((warm.x - cold.x).lpNorm<Eigen::Infinity>(), 1e-7);
  // IPOPT's answer (tol 1e-8) is the reference's accuracy.
  EXPECT_NEAR(warm.cost, cold.cost, 1e-7);
  EXPECT_LE(warm.max_violation, 1e-9);
  ASSERT_EQ(warm.multiplier_source, MultiplierSource::kSolver);
  ASSERT_EQ(warm.constraint_multipliers.size(), 2);
  EXPECT_NEAR(warm.constraint_multipliers[0], cold.constraint_multipliers[0], 1e-6);
  EXPECT_EQ(warm.constraint_multipliers[1], 0.0);   // The half-plane left the active set.
  EXPECT_EQ(warm.lower_bound_multipliers[2], 0.0);  // So did x2's bound.
  // The stationarity holds with the returned multipliers (SolveResult's sign convention).
  Eigen::VectorXd gradient(3);
  moved.EvaluateCost(warm.x, &gradient);
  Eigen::VectorXd jacobian(static_cast<int>(moved.jacobian_rows().size()));
  moved.EvaluateJacobian(warm.x, jacobian);
  Eigen::VectorXd stationarity =
      gradient - warm.lower_bound_multipliers + warm.upper_bound_multipliers;
  for (size_t t = 0; t < moved.jacobian_rows().size(); ++t)
    stationarity[moved.jacobian_cols()[t]] +=
        jacobian[t] * warm.constraint_multipliers[moved.jacobian_rows()[t]];
  EXPECT_LE(stationarity.lpNorm<Eigen::Infinity>(), 1e-8);
}

// The other way: rows and a bound that were inactive join the active set.
TEST(ActiveSetNewtonTest, AddsTheRowsTheMovedProblemMakesActive) {
  if (!IpoptBuilt()) GTEST_SKIP() << "ipopt is not built";
  Problem moved;
  const auto [previous, cold, warm] =
      ResolveMoved(Eigen::Vector3d(0.3, 2, 0.5), Eigen::Vector3d(2, 0.3, -1), &moved);
  ASSERT_TRUE(previous.ok()) << previous.message;
  ASSERT_TRUE(cold.ok()) << cold.message;
  ASSERT_TRUE(warm.ok()) << warm.message;
  EXPECT_NE(warm.message.find("IPOPT not run"), std::string::npos) << warm.message;
  EXPECT_NE(warm.message.find("added"), std::string::npos) << warm.message;
  EXPECT_LE((warm.x - cold.x).lpNorm<Eigen::Infinity>(), 1e-7);
  EXPECT_NEAR(warm.x[2], -0.2, 1e-12);  // Pinned at its bound.
  EXPECT_GT(warm.lower_bound_multipliers[2], 0.0);
  EXPECT_LT(warm.constraint_multipliers[1], 0.0);  // Held at its lower bound: lambda <= 0.
}

// Newton's method on the KKT conditions finds stationary points of any kind; the step must
// not hand back a maximum. Next to the top of a hill (x = 0) the pure Newton step goes to the
// top; with the inertia corrected (delta_w = 1e2) it goes downhill, where |f'| grows, so the
// step stops at iteration 1 and IPOPT, from the original start, goes down the hill to a bound.
// At the top itself the KKT conditions hold at once, and the final inertia test refuses the
// point.
TEST(ActiveSetNewtonTest, NeverHandsBackAMaximum) {
  if (!IpoptBuilt()) GTEST_SKIP() << "ipopt is not built";
  Problem problem;
  problem.AddVariableBlock(VariableBlock::Bounded("x", Eigen::VectorXd::Constant(1, -1.0),
                                                  Eigen::VectorXd::Constant(1, 2.0),
                                                  Eigen::VectorXd::Constant(1, 0.0)));
  problem.AddCost(std::make_shared<LambdaCost>(
                      "hill", 1,
                      [](const Eigen::VectorXd& v, Eigen::VectorXd* grad) {
                        if (grad) (*grad)[0] = -2.0 * v[0];
                        return -v[0] * v[0];
                      },
                      [](const Eigen::VectorXd&, Eigen::MatrixXd* H) { (*H)(0, 0) = -2.0; }),
                  {problem.GetBlockId("x")});
  problem.Finalize();
  WarmStart start;
  start.lower_bound_multipliers = Eigen::VectorXd::Zero(1);
  start.upper_bound_multipliers = Eigen::VectorXd::Zero(1);
  start.near_solution = true;

  start.x = Eigen::VectorXd::Constant(1, 0.01);
  const SolveResult near_top = IpoptSolver(WithNewton(20)).Solve(problem, start);
  ASSERT_TRUE(near_top.ok()) << near_top.message;
  EXPECT_NE(near_top.message.find("did not decrease along the Newton step at iteration 1"),
            std::string::npos)
      << near_top.message;
  EXPECT_NE(near_top.message.find("then IPOPT"), std::string::npos) << near_top.message;
  EXPECT_GT(std::abs(near_top.x[0]), 0.99);  // At a bound, a minimum.

  start.x = Eigen::VectorXd::Constant(1, 0.0);
  const SolveResult top = IpoptSolver(WithNewton(20)).Solve(problem, start);
  EXPECT_NE(top.message.find("reduced Hessian is not positive definite"), std::string::npos)
      << top.message;
  EXPECT_NE(top.message.find("then IPOPT"), std::string::npos) << top.message;
}

// Off (0 iterations), without multipliers or without near_solution, IPOPT alone solves.
TEST(ActiveSetNewtonTest, RunsOnlyForANearPrimalDualStartAndWhenEnabled) {
  if (!IpoptBuilt()) GTEST_SKIP() << "ipopt is not built";
  Problem first = MakeDiscProblem(Eigen::Vector3d(2, 0.3, -1));
  const SolveResult previous = IpoptSolver().Solve(first);
  ASSERT_TRUE(previous.ok()) << previous.message;
  Problem moved = MakeDiscProblem(Eigen::Vector3d(0.3, 2, 0.5));
  WarmStart near = WarmStart::FromResult(previous);
  near.near_solution = true;
  WarmStart not_near = WarmStart::FromResult(previous);
  WarmStart primal;
  primal.x = previous.x;
  primal.near_solution = true;
  const SolveResult off = IpoptSolver(WithNewton(0)).Solve(moved, near);
  const SolveResult far = IpoptSolver(WithNewton(20)).Solve(moved, not_near);
  const SolveResult x_only = IpoptSolver(WithNewton(20)).Solve(moved, primal);
  for (const SolveResult* r : {&off, &far, &x_only}) {
    ASSERT_TRUE(r->ok()) << r->message;
    EXPECT_EQ(r->message.find("Newton"), std::string::npos) << r->message;
  }
  // Without IPOPT's Jacobian regularisation the step still has its delta_c and converges.
  IpoptOptions unregularized = WithNewton(20);
  unregularized.jacobian_regularization = 0.0;
  const SolveResult newton = IpoptSolver(unregularized).Solve(moved, near);
  ASSERT_TRUE(newton.ok()) << newton.message;
  EXPECT_NE(newton.message.find("IPOPT not run"), std::string::npos) << newton.message;
  CommonSolverOptions bad;
  bad.warm_start_newton_iterations = -1;
  std::string error;
  EXPECT_FALSE(bad.Validate(&error));
  EXPECT_NE(error.find("warm_start_newton_iterations"), std::string::npos) << error;
}

// Too few iterations to converge from a start far from the answer: the step says so and IPOPT
// solves from the original start; the Newton iterations count in the total, and every one of
// them reached the iteration callback.
TEST(ActiveSetNewtonTest, AnUnfinishedStepHandsOverAndCountsItsIterations) {
  if (!IpoptBuilt()) GTEST_SKIP() << "ipopt is not built";
  Problem first = MakeDiscProblem(Eigen::Vector3d(2, 0.3, -1));
  const SolveResult previous = IpoptSolver().Solve(first);
  ASSERT_TRUE(previous.ok()) << previous.message;
  Problem moved = MakeDiscProblem(Eigen::Vector3d(-3, -2.5, 1.5));
  const SolveResult cold = IpoptSolver().Solve(moved);
  ASSERT_TRUE(cold.ok()) << cold.message;
  WarmStart start = WarmStart::FromResult(previous);
  start.near_solution = true;
  IpoptOptions options = WithNewton(1);
  int calls = 0;
  options.callback = [&calls](const IterationInfo&) {
    ++calls;
    return true;
  };
  const SolveResult warm = IpoptSolver(options).Solve(moved, start);
  ASSERT_TRUE(warm.ok()) << warm.message;
  EXPECT_NE(warm.message.find("not converged in 1 iterations"), std::string::npos) << warm.message;
  EXPECT_NE(warm.message.find("then IPOPT"), std::string::npos) << warm.message;
  EXPECT_LE((warm.x - cold.x).lpNorm<Eigen::Infinity>(), 1e-6);
  EXPECT_GE(warm.iterations, 2);
  // One call per Newton iteration, and IPOPT's per iteration plus its iteration 0 (the start).
  EXPECT_EQ(calls, warm.iterations + 1);
}

}  // namespace
}  // namespace wbp
