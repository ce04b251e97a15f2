// The multipliers every backend returns (solvers/solver.h's sign convention): at the solution
// of each shared test problem with an optimum, the KKT stationarity built from them is small,
// their signs and complementarity hold, and they match the known values.
#include "solvers/multipliers.h"

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <map>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "solvers/solver.h"
#include "tests/nlp/test_problems.h"

namespace wbp {
namespace {

using testing::TestProblem;

const char* const kOptimumProblems[] = {
    "hs071", "hs006", "hs007", "hs021", "hs035", "disk_rosenbrock", "quaternion_alignment"};

/// Known multipliers at the optimum (empty: not checked).
struct KnownMultipliers {
  std::vector<double> lambda, z_lower, z_upper;
};

// HS071: IPOPT's documentation prints the multipliers of its hs071 example (the same problem,
// rows "product" then "sphere"): lambda = (-0.5522937, 0.1614686), z_L = (1.087871, 0, 0, 0).
// The others follow from the published optimum: with grad f + J' lambda - z_L + z_U = 0,
// HS006 at (1, 1): grad f = 0, so lambda = 0. HS007 at (0, sqrt 3): grad f = (0, -1),
// grad g = (0, 2 sqrt 3), so lambda = 1 / (2 sqrt 3). HS021 at (2, 0): the row is inactive,
// grad f = (0.04, 0) is held by the bound x0 >= 2, so z_L = (0.04, 0). HS035 at
// (4/3, 7/9, 4/9): grad f = (-2/9, -2/9, -4/9) = -lambda (1, 1, 2), so lambda = 2/9.
std::map<std::string, KnownMultipliers> Known() {
  return {
      {"hs071", {{-0.5522937, 0.1614686}, {1.087871, 0, 0, 0}, {0, 0, 0, 0}}},
      {"hs006", {{0.0}, {}, {}}},
      {"hs007", {{1.0 / (2.0 * std::sqrt(3.0))}, {}, {}}},
      {"hs021", {{0.0}, {0.04, 0.0}, {0.0, 0.0}}},
      {"hs035", {{2.0 / 9.0}, {0, 0, 0}, {}}},
  };
}

bool FiniteBound(double bound) { return std::isfinite(bound) && std::abs(bound) < 1e19; }

class MultiplierTest : public ::testing::TestWithParam<std::tuple<std::string, std::string>> {};

TEST_P(MultiplierTest, SatisfyStationarityAndMatchKnownValues) {
  const auto& [problem_name, solver_name] = GetParam();
  TestProblem test = testing::MakeTestProblem(problem_name);
  Problem& problem = test.problem;
  const SolveResult result = MakeSolver(solver_name)->Solve(problem);
  SCOPED_TRACE(solver_name + " on " + problem_name + ": " + result.message);
  ASSERT_EQ(result.status, SolveStatus::kSolved);
  const int n = problem.num_variables(), m = problem.num_constraints();

  if (solver_name == "ceres") {
    // A feasibility solver has no multipliers of the cost; it says so.
    EXPECT_EQ(result.multiplier_source, MultiplierSource::kNone);
    EXPECT_EQ(result.constraint_multipliers.size(), 0);
    return;
  }
  const bool ipopt = solver_name.find("ipopt") != std::string::npos;
  EXPECT_EQ(result.multiplier_source,
            ipopt ? MultiplierSource::kSolver : MultiplierSource::kLeastSquares);
  ASSERT_EQ(result.constraint_multipliers.size(), m);
  ASSERT_EQ(result.lower_bound_multipliers.size(), n);
  ASSERT_EQ(result.upper_bound_multipliers.size(), n);
  ASSERT_EQ(result.quaternion_multipliers.size(),
            static_cast<Eigen::Index>(problem.unit_quaternion_offsets().size()));

  // Stationarity, relative to the size of the cost gradient. IPOPT stops at a scaled dual
  // infeasibility of optimality_tolerance (1e-8); SLSQP stops on the relative change of the
  // cost (ftol_rel 1e-8), which leaves the gradient stationary to about its square root.
  Eigen::VectorXd cost_gradient(n);
  problem.EvaluateCost(result.x, &cost_gradient);
  const double scale = std::max(1.0, cost_gradient.lpNorm<Eigen::Infinity>());
  const double stationarity_tolerance = ipopt ? 1e-6 : 1e-4;
  const Eigen::VectorXd residual = LagrangianGradient(problem, result);
  EXPECT_LE(residual.lpNorm<Eigen::Infinity>(), stationarity_tolerance * scale)
      << "grad L = " << residual.transpose();

  // Signs and complementarity.
  Eigen::VectorXd g(m);
  problem.EvaluateConstraints(result.x, g);
  for (int r = 0; r < m; ++r) {
    const double lambda = result.constraint_multipliers[r];
    const double lower = problem.g_lower()[r], upper = problem.g_upper()[r];
    if (lower == upper) continue;
    const bool at_upper = FiniteBound(upper) && g[r] >= upper - 1e-5;
    const bool at_lower = FiniteBound(lower) && g[r] <= lower + 1e-5;
    if (!at_upper) {
      EXPECT_LE(lambda, 1e-6) << "row " << problem.constraint_row_name(r);
    }
    if (!at_lower) {
      EXPECT_GE(lambda, -1e-6) << "row " << problem.constraint_row_name(r);
    }
  }
  for (int i = 0; i < n; ++i) {
    EXPECT_GE(result.lower_bound_multipliers[i], -1e-8) << problem.variable_name(i);
    EXPECT_GE(result.upper_bound_multipliers[i], -1e-8) << problem.variable_name(i);
    if (!FiniteBound(problem.x_lower()[i]) || result.x[i] > problem.x_lower()[i] + 1e-5) {
      EXPECT_LE(result.lower_bound_multipliers[i], 1e-6) << problem.variable_name(i);
    }
    if (!FiniteBound(problem.x_upper()[i]) || result.x[i] < problem.x_upper()[i] - 1e-5) {
      EXPECT_LE(result.upper_bound_multipliers[i], 1e-6) << problem.variable_name(i);
    }
  }

  const auto known = Known();
  const auto it = known.find(problem_name);
  if (it == known.end()) return;
  const double value_tolerance = ipopt ? 1e-5 : 1e-3;
  for (size_t r = 0; r < it->second.lambda.size(); ++r)
    EXPECT_NEAR(result.constraint_multipliers[static_cast<int>(r)], it->second.lambda[r],
                value_tolerance)
        << "lambda[" << r << "]";
  for (size_t i = 0; i < it->second.z_lower.size(); ++i)
    EXPECT_NEAR(result.lower_bound_multipliers[static_cast<int>(i)], it->second.z_lower[i],
                value_tolerance)
        << "z_L[" << i << "]";
  for (size_t i = 0; i < it->second.z_upper.size(); ++i)
    EXPECT_NEAR(result.upper_bound_multipliers[static_cast<int>(i)], it->second.z_upper[i],
                value_tolerance)
        << "z_U[" << i << "]";
}

std::vector<std::tuple<std::string, std::string>> Pairs() {
  std::vector<std::tuple<std::string, std::string>> pairs;
  for (const char* problem : kOptimumProblems)
    for (const std::string& solver : AvailableSolvers()) pairs.emplace_back(problem, solver);
  return pairs;
}

std::string PairName(const ::testing::TestParamInfo<std::tuple<std::string, std::string>>& info) {
  std::string name = std::get<0>(info.param) + "_" + std::get<1>(info.param);
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(MultiplierTest);
INSTANTIATE_TEST_SUITE_P(AllBackends, MultiplierTest, ::testing::ValuesIn(Pairs()), PairName);

// LagrangianGradient is the exact gradient of L(x) = f + lambda' g + sum mu (|q|^2 - 1)
// - z_L' x + z_U' x: central differences at random points and multipliers.
TEST(LagrangianGradientTest, MatchesFiniteDifferences) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (const char* name : {"hs071", "quaternion_alignment", "disk_rosenbrock"}) {
    TestProblem test = testing::MakeTestProblem(name);
    Problem& problem = test.problem;
    problem.Finalize();
    const int n = problem.num_variables(), m = problem.num_constraints();
    const int num_q = static_cast<int>(problem.unit_quaternion_offsets().size());
    Eigen::VectorXd x(n), lambda(m), z_lower(n), z_upper(n), mu(num_q);
    for (int i = 0; i < n; ++i) x[i] = problem.x_initial()[i] + 0.3 * uniform(random);
    for (int r = 0; r < m; ++r) lambda[r] = uniform(random);
    for (int i = 0; i < n; ++i) z_lower[i] = 1.0 + uniform(random);
    for (int i = 0; i < n; ++i) z_upper[i] = 1.0 + uniform(random);
    for (int k = 0; k < num_q; ++k) mu[k] = uniform(random);
    auto lagrangian = [&](const Eigen::VectorXd& y) {
      Eigen::VectorXd g(m);
      problem.EvaluateConstraints(y, g);
      double value =
          problem.EvaluateCost(y, nullptr) + lambda.dot(g) - z_lower.dot(y) + z_upper.dot(y);
      for (int k = 0; k < num_q; ++k)
        value += mu[k] * (y.segment<4>(problem.unit_quaternion_offsets()[k]).squaredNorm() - 1.0);
      return value;
    };
    const Eigen::VectorXd analytic = LagrangianGradient(problem, x, lambda, z_lower, z_upper, mu);
    for (int i = 0; i < n; ++i) {
      const double h = 1e-6;
      Eigen::VectorXd plus = x, minus = x;
      plus[i] += h;
      minus[i] -= h;
      const double numeric = (lagrangian(plus) - lagrangian(minus)) / (2.0 * h);
      EXPECT_NEAR(analytic[i], numeric, 1e-6 * std::max(1.0, std::abs(numeric)))
          << name << " variable " << i;
    }
  }
}

}  // namespace
}  // namespace wbp
