// One immutable constraint instance bound at every knot: each binding evaluates its own posture
// (no scratch shared between bindings), with exact Jacobians and Hessians.

#include <gtest/gtest.h>

#include "constraints/com_constraint.h"
#include "constraints/fixed_position_constraint.h"
#include "constraints/orientation_constraint.h"
#include "constraints/position_constraint.h"
#include "core/kinematics/configuration.h"
#include "core/kinematics/kinematics.h"
#include "core/nlp/derivative_checker.h"
#include "tests/constraints/constraint_test_support.h"

namespace wbp {
namespace {

TEST(SharedInstance, OneInstancePerTypeBoundAtEveryKnot) {
  auto model = testing::Humanoid();
  ASSERT_NE(model, nullptr);
  std::vector<Eigen::VectorXd> configurations;
  for (unsigned seed : {11u, 12u, 13u}) configurations.push_back(RandomConfiguration(*model, seed));
  Problem problem;
  const testing::TestPostures postures = testing::AddPostures(problem, model, configurations);
  const int hand = model->GetFrame("l_hand_grasp"), foot = model->GetFrame("l_foot_sole");
  const Eigen::Vector3d inf = Eigen::Vector3d::Constant(1e20);
  // Inputs with a workspace of their own (position relative to a frame), input scratch only
  // (orientation, CoM), and a two-posture type bound to consecutive pairs.
  auto position = std::make_shared<PositionConstraint>(
      "hand_in_foot", model, hand, std::vector<Eigen::Vector3d>{{0.01, 0.02, 0.03}}, foot, -inf,
      inf);
  auto orientation = std::make_shared<OrientationConstraint>(
      "hand_orientation", model, hand, Eigen::Matrix3d::Identity(), foot, 0.2);
  auto com = std::make_shared<ComConstraint>("com", model, -inf, inf);
  auto fixed = std::make_shared<FixedPositionConstraint>("foot_fixed", model, foot,
                                                         Eigen::Vector3d(0.05, 0, 0));
  for (int k = 0; k < postures.size(); ++k) {
    for (const auto& c :
         std::vector<std::shared_ptr<const ConstraintBlock>>{position, orientation, com}) {
      problem.AddConstraint(c, {postures.q_blocks[k]});
    }
    if (k > 0) problem.AddConstraint(fixed, {postures.q_blocks[k - 1], postures.q_blocks[k]});
  }
  problem.Finalize();
  Eigen::VectorXd x = problem.x_initial();
  Eigen::VectorXd g(problem.num_constraints());
  problem.EvaluateConstraints(x, g);
  // Each binding's rows equal the instance evaluated alone at that knot's kinematics.
  int row = 0;
  for (int k = 0; k < postures.size(); ++k) {
    PostureKinematics kinematics(model);
    kinematics.UpdateFromConfiguration(configurations[k]);
    for (const PostureConstraint* c :
         std::vector<const PostureConstraint*>{position.get(), orientation.get(), com.get()}) {
      Eigen::VectorXd alone(c->num_rows());
      c->EvaluateAt(kinematics, alone);
      EXPECT_TRUE(g.segment(row, c->num_rows()).isApprox(alone, 1e-12))
          << c->name() << " at knot " << k;
      EXPECT_GT(alone.norm(), 0.0);
      row += c->num_rows();
    }
    if (k > 0) {
      const Eigen::Vector3d p(0.05, 0, 0);
      KinematicsData a(*model), b(*model);
      ForwardKinematics(*model, a, configurations[k - 1]);
      ForwardKinematics(*model, b, configurations[k]);
      const Eigen::Vector3d expected =
          FramePose(*model, b, foot) * p - FramePose(*model, a, foot) * p;
      EXPECT_TRUE(g.segment<3>(row).isApprox(expected, 1e-12)) << "foot_fixed " << k;
      row += 3;
    }
  }
  EXPECT_EQ(row, g.size());
  DerivativeCheckOptions options;
  options.check_hessian = true;
  const DerivativeCheckResult result = CheckProblemDerivatives(problem, x, options);
  EXPECT_TRUE(result.passed) << result.Report();
  EXPECT_TRUE(result.hessian_checked);
}

}  // namespace
}  // namespace wbp
