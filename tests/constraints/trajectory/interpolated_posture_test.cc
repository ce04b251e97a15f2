// InterpolatedPostureConstraint and `collision_avoidance_between_knots`: the interpolated
// posture is Integrate's, the type binds one block per time step and fraction, and its
// Jacobians and Lagrangian Hessians match central finite differences (on the configuration
// manifold) at seeded random postures of the bundled humanoid near obstacles, in flight.

#include <gtest/gtest.h>

#include <random>

#include "constraints/collision/collision_avoidance_constraint.h"
#include "constraints/trajectory/interpolated_posture_constraint.h"
#include "core/kinematics/configuration.h"
#include "core/nlp/derivative_checker.h"
#include "tests/constraints/constraint_test_support.h"
#include "tests/constraints/trajectory/trajectory_test_support.h"

namespace wbp {
namespace {

using testing::BuildEntry;
using testing::Humanoid;
using testing::HumanoidLayout;
using testing::MakeFixture;
using testing::SetBlock;

TEST(InterpolatedPosture, IsIntegrateOfTheScaledStep) {
  auto model = Humanoid();
  if (!model) GTEST_SKIP() << "models/humanoid/humanoid.urdf is missing";
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (unsigned seed : {1u, 2u, 3u}) {
    const Eigen::VectorXd q = RandomConfiguration(*model, seed);
    Eigen::VectorXd v(model->nv);
    for (int i = 0; i < model->nv; ++i) v[i] = 3.0 * u(rng);
    const double h = 0.17;
    for (double alpha : {0.25, 0.5, 1.0}) {
      Eigen::VectorXd expected(model->nq), actual(model->nq), d(model->nv);
      Integrate(*model, q, v, alpha * h, expected);
      InterpolatedPostureConstraint::Interpolate(*model, q, v, h, alpha, actual);
      Difference(*model, expected, actual, d);
      EXPECT_LT(d.cwiseAbs().maxCoeff(), 1e-12) << "seed " << seed << ", alpha " << alpha;
      EXPECT_NEAR(actual.segment<4>(3).norm(), 1.0, 1e-12);
    }
  }
}

// Every knot near its neighbours (a motion, not independent random postures), the hands and
// feet near two boxes, so that the pairs are inside the influence zone and separated.
Eigen::VectorXd NearObstaclesPoint(testing::TrajectoryFixture& fixture, unsigned seed) {
  const Model& model = *fixture.model;
  Eigen::VectorXd x = testing::RandomTrajectoryPoint(fixture, seed);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd q = model.NeutralConfiguration();
  q[2] = 1.0;
  q.segment<4>(3) = Eigen::Vector4d(1.0, 0.1 * u(rng), 0.1 * u(rng), 0.2 * u(rng)).normalized();
  for (int i = 7; i < model.nq; ++i) q[i] = 0.3 * u(rng);
  for (const Knot& knot : fixture.blocks.knots.knots) {
    const std::string k = std::to_string(knot.index);
    Eigen::VectorXd qk = q;
    for (int i = 0; i < model.nq; ++i) qk[i] += 0.05 * u(rng);
    Eigen::VectorXd v(model.nv);
    for (int i = 0; i < model.nv; ++i) v[i] = 2.0 * u(rng);
    SetBlock(fixture.problem, "q@" + k, qk, x);
    SetBlock(fixture.problem, "v@" + k, v, x);
    if (knot.index > 0) SetBlock(fixture.problem, "h@" + k, Eigen::VectorXd::Constant(1, 0.13), x);
  }
  return x;
}

TEST(CollisionAvoidanceBetweenKnots, BindsEveryStepAndFractionAndHasExactDerivatives) {
  auto model = Humanoid();
  if (!model) GTEST_SKIP() << "models/humanoid/humanoid.urdf is missing";
  auto fixture = MakeFixture(model, HumanoidLayout());
  // Box obstacles: box faces against the robot's shapes have smooth distances (exact Hessian).
  BuildEntry(*fixture, R"(type: collision_avoidance_between_knots
name: between
fractions: [0.3, 0.5]
self_collision: false
formulation: per_pair
min_distance: 0.01
influence_distance: 1.5
environment:
  - {name: floor, box: [10, 10, 0.1], xyz: [0, 0, -0.3]}
  - {name: wall, box: [0.1, 10, 10], xyz: [0.9, 0, 0], rpy_deg: [0, 10, 5]}
)");
  fixture->problem.Finalize();
  // 3 knots: steps 1 and 2, two fractions each.
  ASSERT_EQ(fixture->problem.constraints().size(), 4u);
  const auto* first = dynamic_cast<const InterpolatedPostureConstraint*>(
      fixture->problem.constraints()[0].constraint.get());
  ASSERT_NE(first, nullptr);
  EXPECT_EQ(first->name(), "between@1/0.3000");
  EXPECT_DOUBLE_EQ(first->alpha(), 0.3);
  EXPECT_EQ(
      fixture->problem.constraints()[0].blocks,
      (std::vector<BlockId>{fixture->problem.GetBlockId("q@0"), fixture->problem.GetBlockId("v@1"),
                            fixture->problem.GetBlockId("h@1")}));
  for (unsigned seed : {1u, 2u, 3u}) {
    const Eigen::VectorXd x = NearObstaclesPoint(*fixture, seed);
    // The pairs are active (inside the influence zone): non-zero rows to differentiate.
    Eigen::VectorXd g(fixture->problem.num_constraints());
    fixture->problem.EvaluateConstraints(x, g);
    EXPECT_GT(g.cwiseAbs().maxCoeff(), 1e-3) << "seed " << seed;
    DerivativeCheckOptions options;
    options.check_hessian = true;
    const DerivativeCheckResult result = CheckProblemDerivatives(fixture->problem, x, options);
    EXPECT_TRUE(result.hessian_checked);
    EXPECT_GT(result.num_checked, 0);
    EXPECT_TRUE(result.passed) << "seed " << seed << ":\n" << result.Report();
  }
}

// The rows at fraction alpha are those of collision_avoidance at Integrate(q[k-1], alpha h v).
TEST(CollisionAvoidanceBetweenKnots, RowsAreTheInnerRowsAtTheInterpolatedPosture) {
  auto model = Humanoid();
  if (!model) GTEST_SKIP() << "models/humanoid/humanoid.urdf is missing";
  auto fixture = MakeFixture(model, HumanoidLayout());
  const std::string fields = R"(self_collision: false
formulation: per_pair
min_distance: 0.01
influence_distance: 1.5
environment:
  - {name: floor, box: [10, 10, 0.1], xyz: [0, 0, -0.3]}
)";
  BuildEntry(*fixture,
             "type: collision_avoidance_between_knots\nname: between\nknots: [0, 1]\n" + fields);
  fixture->problem.Finalize();
  ASSERT_EQ(fixture->problem.constraints().size(), 1u);
  const Eigen::VectorXd x = NearObstaclesPoint(*fixture, 4);
  Eigen::VectorXd g(fixture->problem.num_constraints());
  fixture->problem.EvaluateConstraints(x, g);
  const Problem& p = fixture->problem;
  auto block = [&](const std::string& name) {
    const BlockId id = p.GetBlockId(name);
    return x.segment(p.block_offset(id), p.block(id).size()).eval();
  };
  Eigen::VectorXd q_half(model->nq);
  Integrate(*model, block("q@0"), block("v@1"), 0.5 * block("h@1")[0], q_half);
  const auto* between =
      dynamic_cast<const InterpolatedPostureConstraint*>(p.constraints()[0].constraint.get());
  ASSERT_NE(between, nullptr);
  const auto* inner = dynamic_cast<const CollisionAvoidanceConstraint*>(&between->inner());
  ASSERT_NE(inner, nullptr);
  PostureKinematics kinematics(model);
  kinematics.UpdateFromConfiguration(q_half);
  Eigen::VectorXd expected(inner->num_rows());
  inner->EvaluateAt(kinematics, expected);
  ASSERT_EQ(expected.size(), g.size());
  EXPECT_LT((expected - g).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_GT(g.cwiseAbs().maxCoeff(), 1e-3);
}

}  // namespace
}  // namespace wbp
