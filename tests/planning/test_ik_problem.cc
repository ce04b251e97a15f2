// IkProblem: blocks, bounds, the posture cost's exact derivatives, constraints from entries, and
// fixed earlier postures in a sequence.

#include <gtest/gtest.h>

#include "constraints/constraint_registry.h"
#include "core/kinematics/configuration.h"
#include "core/model/urdf_loader.h"
#include "core/nlp/derivative_checker.h"
#include "planning/ik_problem.h"
#include "planning/posture_cost.h"

namespace wbp {
namespace {

std::shared_ptr<const Model> Humanoid() {
  return std::make_shared<const Model>(
      LoadUrdfModel(std::string(WBP_SOURCE_DIR) + "/models/humanoid/humanoid.urdf"));
}

IkProblemOptions Options(const Model& model) {
  IkProblemOptions options;
  options.cost.q_nominal = model.NeutralConfiguration();
  options.cost.weights = IkCost::UniformWeights(model, 10.0, 5.0, 1.0);
  return options;
}

TEST(IkProblem, PostureBlockHasJointLimitsAndUnitQuaternion) {
  auto model = Humanoid();
  IkProblem ik(model, Options(*model));
  const Problem& p = ik.problem();
  ASSERT_EQ(p.num_blocks(), 1);
  const VariableBlock& q = p.block(ik.q_block());
  EXPECT_EQ(q.name, "q");
  EXPECT_EQ(q.size(), model->nq);
  EXPECT_EQ(q.unit_quaternions, std::vector<int>{3});
  // Base position and quaternion coefficients free (the unit-norm row bounds the quaternion;
  // bounds of [-1, 1] would be active at the identity orientation).
  for (int i = 0; i < 7; ++i) EXPECT_TRUE(std::isinf(q.lower[i]) && std::isinf(q.upper[i])) << i;
  for (const Body& body : model->bodies) {
    if (body.joint_type != JointType::kRevolute) continue;
    EXPECT_EQ(q.lower[body.idx_q], body.limits.lower) << body.joint_name;
    EXPECT_EQ(q.upper[body.idx_q], body.limits.upper) << body.joint_name;
  }
  IkProblemOptions no_limits = Options(*model);
  no_limits.joint_limits = false;
  IkProblem free(model, no_limits);
  EXPECT_TRUE(std::isinf(free.problem().block(0).upper[10]));
}

TEST(IkProblem, PostureCostHasExactGradientAndHessian) {
  auto model = Humanoid();
  Eigen::VectorXd weights = Eigen::VectorXd::LinSpaced(model->nq, 0.5, 3.0);
  const Eigen::VectorXd q_nominal = RandomConfiguration(*model, 3);
  QuadraticPostureCost cost("cost", q_nominal, weights);
  for (unsigned seed = 1; seed <= 3; ++seed) {
    VariableBlock block = VariableBlock::Free("q", model->nq, RandomConfiguration(*model, seed));
    const DerivativeCheckResult result = CheckCostDerivatives(cost, {block});
    EXPECT_TRUE(result.passed) << result.Report();
    EXPECT_TRUE(result.hessian_checked);
    // The value itself.
    const Eigen::VectorXd e = block.initial - q_nominal;
    const int offsets[1] = {0}, sizes[1] = {model->nq};
    EXPECT_NEAR(
        cost.Evaluate(TermContext(BlockValues(block.initial.data(), offsets, sizes, 1)), nullptr),
        e.dot(weights.asDiagonal() * e), 1e-12);
  }
  EXPECT_THROW(QuadraticPostureCost("bad", q_nominal, -weights), std::invalid_argument);
  EXPECT_THROW(QuadraticPostureCost("bad", q_nominal, weights.head(3)), std::invalid_argument);
}

TEST(IkProblem, WrongSizesAreRejected) {
  auto model = Humanoid();
  IkProblemOptions options = Options(*model);
  options.seed = Eigen::VectorXd::Zero(5);
  EXPECT_THROW(IkProblem(model, options), std::invalid_argument);
  options = Options(*model);
  options.cost.weights.resize(3);
  EXPECT_THROW(IkProblem(model, options), std::invalid_argument);
}

TEST(IkProblem, FixedPosturesKeepOnlyTermsOnTheFreePosture) {
  auto model = Humanoid();
  ConstraintRegistry registry;
  RegisterBuiltinConstraints(registry);
  IkProblemOptions options = Options(*model);
  const Eigen::VectorXd q0 = model->NeutralConfiguration();
  options.fixed = {FixedPosture{q0, 0.0, 0}, FixedPosture{q0, 0.5, 1}};
  options.time = 1.0;
  options.knot = 2;
  IkProblem ik(model, options);
  ASSERT_EQ(ik.problem().num_blocks(), 3);
  EXPECT_EQ(ik.q_block(), 2);
  EXPECT_EQ(ik.problem().block(0).lower, q0);
  EXPECT_EQ(ik.problem().block(0).upper, q0);
  EXPECT_TRUE(ik.problem().block(0).unit_quaternions.empty());
  SpecContext context;
  context.model = model;
  context.file = "test.yaml";
  const YAML::Node entries = YAML::Load(R"(
- {type: com, name: com_low, upper: [null, null, 1.5]}
- {type: fixed_position, name: foot_stays, frame: l_foot_sole}
- {type: quasi_static, name: balance, contacts: [l_foot_sole, r_foot_sole]}
)");
  ik.AddConstraints(registry, entries, context);
  std::vector<std::string> names;
  for (const auto& binding : ik.problem().constraints()) {
    bool touches_free = false;
    for (BlockId id : binding.blocks) touches_free = touches_free || id == ik.q_block();
    EXPECT_TRUE(touches_free) << binding.constraint->name() << " is on fixed postures only";
    names.push_back(binding.constraint->name());
  }
  // com and quasi_static of posture 2 only; fixed_position relating posture 2 to the others.
  EXPECT_GE(names.size(), 3u);
  // The problem keeps the free posture, the fixed posture that fixed_position relates it to
  // (the first one) and the free posture's quasi-static weights (an auxiliary block); the
  // other fixed posture, read by no kept term, is dropped.
  EXPECT_EQ(ik.problem().num_blocks(), 3);
  ASSERT_GE(ik.q_block(), 0);
  EXPECT_EQ(ik.problem().block(ik.q_block()).size(), model->nq);
  int fixed_read = 0;
  for (BlockId id = 0; id < ik.problem().num_blocks(); ++id) {
    const auto& block = ik.problem().block(id);
    if (id != ik.q_block() && block.size() == model->nq && block.lower == q0) ++fixed_read;
  }
  EXPECT_EQ(fixed_read, 1);
}

}  // namespace
}  // namespace wbp
