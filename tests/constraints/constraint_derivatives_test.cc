// Derivative check of every registered constraint type: builds each type from its
// example_yaml on the bundled humanoid, with 1 and with 3 postures (types relating postures
// across a span need >= 2), and checks every Jacobian entry (and the structure) against
// central finite differences on the configuration manifold at seeded random configurations.

#include <gtest/gtest.h>

#include <random>

#include "constraints/constraint_registry.h"
#include "constraints/spec_error.h"
#include "core/kinematics/configuration.h"
#include "core/nlp/derivative_checker.h"
#include "tests/constraints/constraint_test_support.h"

#ifdef WBP_CHECK_NO_MALLOC
#include <Eigen/Core>
#endif

namespace wbp {
namespace {

using testing::AddPostures;
using testing::Humanoid;
using testing::TestContext;

// A random point: random configurations for the q blocks, random interior values elsewhere.
Eigen::VectorXd RandomPoint(const Problem& problem, const Model& model, const PostureSet& postures,
                            unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(0.05, 0.95);
  Eigen::VectorXd x = problem.x_initial();
  for (int i = 0; i < x.size(); ++i) {
    const double lo = problem.x_lower()[i], up = problem.x_upper()[i];
    if (std::isfinite(lo) && std::isfinite(up)) x[i] = lo + uniform(rng) * (up - lo);
  }
  for (int k = 0; k < postures.size(); ++k) {
    x.segment(problem.block_offset(postures.q_blocks[k]), model.nq) =
        RandomConfiguration(model, seed * 101 + static_cast<unsigned>(k));
  }
  return x;
}

// Builds `type` from its example with n postures; returns false (and the message) if the
// entry rejects that many postures.
bool BuildExample(const ConstraintRegistry& registry, const std::string& type, int n,
                  Problem& problem, PostureSet& postures, std::string* message) {
  auto model = Humanoid();
  postures =
      AddPostures(problem, model, std::vector<Eigen::VectorXd>(n, model->NeutralConfiguration()));
  try {
    registry.Build(YAML::Load(registry.Get(type).example_yaml), TestContext(model), postures,
                   problem);
  } catch (const SpecError& e) {
    *message = e.what();
    return false;
  }
  return true;
}

TEST(ConstraintDerivatives, EveryRegisteredTypeHasExactJacobians) {
  auto model = Humanoid();
  if (!model) GTEST_SKIP() << "models/humanoid/humanoid.urdf is missing";
  ConstraintRegistry registry;
  RegisterBuiltinConstraints(registry);
  ASSERT_GE(registry.type_names().size(), 11u);
  for (const std::string& type : registry.type_names()) {
    SCOPED_TRACE("constraint type '" + type + "'");
    ASSERT_FALSE(registry.Get(type).example_yaml.empty()) << type << " has no example_yaml";
    int built = 0;
    for (int n : {1, 3}) {
      Problem problem;
      PostureSet postures;
      std::string message;
      if (!BuildExample(registry, type, n, problem, postures, &message)) {
        // Only a 1-posture build may be refused (types relating postures across a span).
        EXPECT_EQ(n, 1) << message;
        EXPECT_NE(message.find("at least 2 postures"), std::string::npos) << message;
        continue;
      }
      ++built;
      problem.Finalize();
      ASSERT_GT(problem.num_constraints(), 0) << type << " added no rows with " << n << " postures";
      for (unsigned seed : {1u, 2u, 3u}) {
        const Eigen::VectorXd x = RandomPoint(problem, *model, postures, seed);
        DerivativeCheckOptions options;
        options.check_hessian = false;
        const DerivativeCheckResult result = CheckProblemDerivatives(problem, x, options);
        EXPECT_TRUE(result.passed) << type << ", " << n << " postures, seed " << seed << ":\n"
                                   << result.Report();
        EXPECT_GT(result.num_checked, 0);
      }
    }
    EXPECT_GE(built, 1) << type << " could not be built from its example";
  }
}

#ifdef WBP_CHECK_NO_MALLOC
// Constraint evaluation (values and Jacobian, kinematics already updated) must not allocate.
TEST(ConstraintDerivatives, EvaluationDoesNotAllocate) {
  auto model = Humanoid();
  if (!model) GTEST_SKIP() << "models/humanoid/humanoid.urdf is missing";
  ConstraintRegistry registry;
  RegisterBuiltinConstraints(registry);
  for (const std::string& type : registry.type_names()) {
    SCOPED_TRACE("constraint type '" + type + "'");
    Problem problem;
    PostureSet postures;
    std::string message;
    if (!BuildExample(registry, type, 1, problem, postures, &message)) {
      Problem multi;
      ASSERT_TRUE(BuildExample(registry, type, 3, multi, postures, &message)) << message;
      problem = std::move(multi);
    }
    problem.Finalize();
    const Eigen::VectorXd x = RandomPoint(problem, *model, postures, 7);
    Eigen::VectorXd g(problem.num_constraints());
    Eigen::VectorXd values(problem.jacobian_rows().size());
    problem.EvaluateConstraints(x, g);  // updates the kinematics
    for (const auto& binding : problem.constraints()) {
      const ConstraintBlock& c = *binding.constraint;
      std::vector<int> offsets, sizes, jac_offsets, jac_sizes;
      for (BlockId b : binding.blocks) {
        offsets.push_back(problem.block_offset(b));
        sizes.push_back(problem.block(b).size());
      }
      int total = 0;
      for (const SparsityPattern& p : c.jacobian_structure()) {
        jac_offsets.push_back(total);
        jac_sizes.push_back(p.nnz());
        total += p.nnz();
      }
      Eigen::VectorXd gc(c.num_rows()), jc(total);
      BlockValues xv(x.data(), offsets.data(), sizes.data(), static_cast<int>(offsets.size()));
      BlockOutputs jv(jc.data(), jac_offsets.data(), jac_sizes.data(),
                      static_cast<int>(jac_offsets.size()));
      Eigen::internal::set_is_malloc_allowed(false);
      c.Evaluate(xv, gc, &jv);
      c.Evaluate(xv, gc, nullptr);
      Eigen::internal::set_is_malloc_allowed(true);
      EXPECT_TRUE(gc.allFinite()) << c.name();
    }
  }
}
#endif

}  // namespace
}  // namespace wbp
