// Derivative checks (Jacobians and Lagrangian Hessians against central finite differences, on
// the configuration manifold) of the contact and gait constraint types on trajectory knot sets
// of the bundled quadruped (point contacts, forces at some knots only) and humanoid (a 4-point
// foot with torque, a 1-point hand), at seeded random non-trivial points.

#include <gtest/gtest.h>

#include "constraints/constraint_registry.h"
#include "core/nlp/derivative_checker.h"
#include "tests/constraints/constraint_test_support.h"
#include "tests/constraints/trajectory/trajectory_test_support.h"

namespace wbp {
namespace {

using testing::BuildEntry;
using testing::Example;
using testing::Humanoid;
using testing::HumanoidLayout;
using testing::MakeFixture;
using testing::Quadruped;
using testing::QuadrupedLayout;
using testing::RandomTrajectoryPoint;

// Builds the entries on a fresh set and checks the problem's derivatives at 3 seeds.
void CheckEntries(std::shared_ptr<const Model> model, const TrajectoryLayout& layout,
                  const std::vector<std::string>& entries) {
  auto fixture = MakeFixture(model, layout);
  for (const std::string& entry : entries) BuildEntry(*fixture, entry);
  fixture->problem.Finalize();
  ASSERT_GT(fixture->problem.num_constraints(), 0);
  for (const auto& binding : fixture->problem.constraints()) {
    EXPECT_TRUE(binding.constraint->has_hessian()) << binding.constraint->name();
  }
  for (unsigned seed : {1u, 2u, 3u}) {
    const Eigen::VectorXd x = RandomTrajectoryPoint(*fixture, seed);
    DerivativeCheckOptions options;
    options.check_hessian = true;
    const DerivativeCheckResult result = CheckProblemDerivatives(fixture->problem, x, options);
    EXPECT_TRUE(result.hessian_checked);
    EXPECT_GT(result.num_checked, 0);
    EXPECT_TRUE(result.passed) << "seed " << seed << ":\n" << result.Report();
  }
}

#define REQUIRE_MODELS() \
  if (!Humanoid() || !Quadruped()) GTEST_SKIP() << "bundled models are missing"

TEST(TrajectoryTypeDerivatives, Contact) {
  REQUIRE_MODELS();
  CheckEntries(Quadruped(), QuadrupedLayout(),
               {R"(type: contact
contact: front_left
frame: front_left_foot_contact
points: [[0, 0, 0]]
surface: {type: plane, point: [0, 0, 0.01], normal: [0.1, 0, 1],
          region: [[-1, -1, 0.11], [1, -1, -0.09], [1, 1, -0.09], [-1, 1, 0.11]]}
clearance: 0.03
)",
                R"(type: contact
name: bar_contact
contact: front_right
frame: front_right_foot_contact
points: [[0.01, 0.02, 0]]
surface: {type: bar, end_a: [-0.3, 0, 0], end_b: [0.4, 0.1, 0], radius: 0.02}
clearance: 0.05
)",
                R"(type: contact
name: axis_contact
contact: hind_right
frame: hind_right_foot_contact
points: [[0.01, 0.02, 0]]
surface: {type: bar, end_a: [-0.3, 0, 0.1], end_b: [0.4, 0.1, 0.3], radius: 0}
clearance: 0.05
)",
                R"(type: contact
contact: hind_left
frame: hind_left_foot_contact
points: [[0, 0, 0]]
surface: {type: plane, point: [0, 0, 0], normal: [0, 0, 1]}
schedule: free
)"});
  CheckEntries(Humanoid(), HumanoidLayout(), {Example("contact"), R"(type: contact
name: hand_on_bar
contact: right_hand
frame: r_hand_grasp
points: [[0, 0, 0]]
surface: {type: bar, end_a: [0.3, -0.5, 0.0], end_b: [0.3, 0.5, 0.1], radius: 0.0}
)"});
}

TEST(TrajectoryTypeDerivatives, FrictionCone) {
  REQUIRE_MODELS();
  CheckEntries(Quadruped(), QuadrupedLayout(),
               {"{type: friction_cone, contact: front_left, mu: 0.8, cone: linear, edges: 5}",
                "{type: friction_cone, name: hr, contact: hind_right, mu: 0.6, cone: exact, "
                "normal: [0.2, 0.1, 1]}",
                "{type: friction_cone, name: hl, contact: hind_left, mu: 1.2, cone: exact, "
                "smoothing: 0.01, surface: {type: plane, point: [0, 0, 0], normal: [0, 0, 1]}}"});
  CheckEntries(Humanoid(), HumanoidLayout(),
               {Example("friction_cone"),
                "{type: friction_cone, name: linear_foot, contact: left_foot, mu: 0.5, cone: "
                "linear, edges: 6, normal: [0, 0.2, 1]}",
                "{type: friction_cone, name: hand, contact: right_hand, mu: 0.9}"});
}

TEST(TrajectoryTypeDerivatives, GraspLimits) {
  REQUIRE_MODELS();
  CheckEntries(Quadruped(), QuadrupedLayout(),
               {"{type: grasp_limits, contact: front_right, frame: front_right_foot_contact, "
                "force_max: 20, torque_max: [1, 1, 1]}"});
  CheckEntries(Humanoid(), HumanoidLayout(),
               {Example("grasp_limits"),
                "{type: grasp_limits, name: foot, contact: left_foot, frame: l_foot_sole, "
                "force_max: 2000, torque_max: [50, 80, 20]}"});
}

TEST(TrajectoryTypeDerivatives, Complementarity) {
  REQUIRE_MODELS();
  CheckEntries(Quadruped(), QuadrupedLayout(), {R"(type: complementarity
contact: hind_left
surface: {type: plane, point: [0, 0, 0.02], normal: [0, 0.1, 1],
          region: [[-1, -1, 0.12], [1, -1, 0.12], [1, 1, -0.08], [-1, 1, -0.08]]}
eps: 1.0e-3
)"});
  CheckEntries(Humanoid(), HumanoidLayout(),
               {Example("complementarity"),
                "{type: complementarity, name: foot, contact: left_foot, surface: {type: plane, "
                "point: [0, 0, 0], normal: [0, 0, 1]}}"});
}

TEST(TrajectoryTypeDerivatives, Periodic) {
  REQUIRE_MODELS();
  CheckEntries(Quadruped(), QuadrupedLayout(),
               {"{type: periodic, stride: [0.4, 0.05, 0]}",
                R"(type: periodic
name: trot
stride: [0.2, 0, 0]
knots: [1, 3]
mirror:
  joints: [[front_left_hip_roll, front_right_hip_roll, -1],
           [front_left_hip_pitch, front_right_hip_pitch, 1],
           [front_left_knee, front_right_knee, 1],
           [hind_left_hip_roll, hind_right_hip_roll, -1]]
)"});
  CheckEntries(Humanoid(), HumanoidLayout(), {Example("periodic")});
}

}  // namespace
}  // namespace wbp
