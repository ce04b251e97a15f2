// Spec errors of the contact and gait types: each names the file, the line and the field and
// says what was expected.

#include <gtest/gtest.h>

#include "constraints/spec_error.h"
#include "tests/constraints/constraint_test_support.h"
#include "tests/constraints/trajectory/trajectory_test_support.h"

namespace wbp {
namespace {

using testing::BuildEntry;
using testing::Humanoid;
using testing::HumanoidLayout;
using testing::MakeFixture;

// The SpecError of building `yaml` on the humanoid set (fails the test if none).
SpecError ErrorOf(const std::string& yaml) {
  auto fixture = MakeFixture(Humanoid(), HumanoidLayout());
  try {
    BuildEntry(*fixture, yaml);
  } catch (const SpecError& e) {
    return e;
  }
  ADD_FAILURE() << "no SpecError for:\n" << yaml;
  return SpecError("", 0, "", "");
}

void ExpectError(const std::string& yaml, const std::string& field, int line,
                 const std::vector<std::string>& parts) {
  const SpecError e = ErrorOf(yaml);
  EXPECT_EQ(e.file(), "test.yaml");
  EXPECT_EQ(e.field(), field) << e.what();
  EXPECT_EQ(e.line(), line) << e.what();
  for (const std::string& part : parts) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos)
        << "'" << part << "' not in: " << e.what();
  }
}

const char* kFoot =
    "type: contact\ncontact: left_foot\nframe: l_foot_sole\n"
    "points: [[0.1, 0.1, 0], [0.1, -0.1, 0], [-0.1, 0.1, 0], [-0.1, -0.1, 0]]\n";

#define REQUIRE_MODEL() \
  if (!Humanoid()) GTEST_SKIP() << "models/humanoid/humanoid.urdf is missing"

TEST(TrajectoryTypeSpecErrors, UnknownContactListsTheProblemsContacts) {
  REQUIRE_MODEL();
  ExpectError("type: friction_cone\ncontact: left_fot\nmu: 0.5\n", "contact", 2,
              {"unknown contact 'left_fot'", "left_foot, right_hand"});
  ExpectError(
      "type: contact\ncontact: nose\nframe: head\npoints: [[0, 0, 0]]\n"
      "surface: {type: plane, point: [0, 0, 0], normal: [0, 0, 1]}\n",
      "contact", 2, {"unknown contact 'nose'"});
}

TEST(TrajectoryTypeSpecErrors, PointsCountMismatch) {
  REQUIRE_MODEL();
  ExpectError(
      "type: contact\ncontact: left_foot\nframe: l_foot_sole\npoints: [[0, 0, 0]]\n"
      "surface: {type: plane, point: [0, 0, 0], normal: [0, 0, 1]}\n",
      "points", 4, {"1 points given", "'left_foot' has 4", "12 entries"});
  ExpectError(
      "type: contact\ncontact: right_hand\nframe: r_hand_grasp\n"
      "surface: {type: plane, point: [0, 0, 0], normal: [0, 0, 1]}\n",
      "points", 1, {"required list of the contact's points"});
}

TEST(TrajectoryTypeSpecErrors, BadSurfaces) {
  REQUIRE_MODEL();
  const std::string foot = kFoot;
  ExpectError(foot + "surface: {type: plane, point: [0, 0, 0], normal: [0, 0, 0]}\n",
              "surface.normal", 5, {"is zero"});
  ExpectError(foot + "surface: {type: box, point: [0, 0, 0]}\n", "surface.type", 5,
              {"expected 'plane' or 'bar', got 'box'"});
  ExpectError(foot + "surface: {type: plane, point: [0, 0, 0]}\n", "surface.normal", 5,
              {"required list of 3 numbers"});
  ExpectError(foot + "surface: {type: plane, point: [0, 0, 0], normal: [0, 0, 1], radius: 1}\n",
              "surface.radius", 5, {"unknown field", "accepted: normal, point, region, type"});
  ExpectError(foot +
                  "surface: {type: plane, point: [0, 0, 0], normal: [0, 0, 1],\n"
                  "          region: [[0, 0, 0], [0, 1, 0], [1, 1, 0], [1, 0, 0]]}\n",
              "surface.region", 6, {"counter-clockwise seen from the normal"});
  ExpectError(foot +
                  "surface: {type: plane, point: [0, 0, 0], normal: [0, 0, 1],\n"
                  "          region: [[0, 0, 0], [1, 0, 0.1], [1, 1, 0]]}\n",
              "surface.region[1]", 6, {"not on the plane"});
  ExpectError(foot + "surface: {type: bar, end_a: [0, 0, 1], end_b: [0, 0, 1]}\n", "surface.end_b",
              5, {"ends coincide"});
  ExpectError(foot + "surface: {type: bar, end_a: [0, 0, 1], end_b: [0, 1, 1], radius: -1}\n",
              "surface.radius", 5, {"must be >= 0"});
  ExpectError(foot + "surface: [0, 0, 1]\n", "surface", 5, {"expected a map"});
  ExpectError(
      "type: friction_cone\ncontact: left_foot\nmu: 0.5\n"
      "surface: {type: bar, end_a: [0, 0, 1], end_b: [0, 1, 1]}\n",
      "surface.type", 4, {"plane surfaces only"});
  ExpectError(foot +
                  "surface: {type: plane, point: [0, 0, 0], normal: [0, 0, 1]}\n"
                  "schedule: sometimes\n",
              "schedule", 6, {"expected 'free'"});
}

TEST(TrajectoryTypeSpecErrors, FrictionAndGraspNumbers) {
  REQUIRE_MODEL();
  ExpectError("type: friction_cone\ncontact: left_foot\nmu: 0\n", "mu", 3, {"must be > 0"});
  ExpectError("type: friction_cone\ncontact: left_foot\nmu: -0.5\n", "mu", 3, {"must be > 0"});
  ExpectError("type: friction_cone\ncontact: left_foot\n", "mu", 1, {"required number"});
  ExpectError("type: friction_cone\ncontact: left_foot\nmu: 0.5\ncone: round\n", "cone", 4,
              {"expected 'exact' or 'linear'"});
  ExpectError("type: friction_cone\ncontact: left_foot\nmu: 0.5\ncone: linear\nedges: 2\n", "edges",
              5, {"integer in [3, 15]"});
  ExpectError("type: friction_cone\ncontact: left_foot\nmu: 0.5\nedges: 4\n", "edges", 4,
              {"only a linear cone has edges"});
  ExpectError(
      "type: friction_cone\ncontact: left_foot\nmu: 0.5\nnormal: [0, 0, 1]\n"
      "surface: {type: plane, point: [0, 0, 0], normal: [0, 0, 1]}\n",
      "surface", 5, {"either 'normal' or 'surface'"});
  ExpectError(
      "type: grasp_limits\ncontact: right_hand\nframe: r_hand_grasp\nforce_max: 0\n"
      "torque_max: [1, 1, 1]\n",
      "force_max", 4, {"must be > 0"});
  ExpectError(
      "type: grasp_limits\ncontact: right_hand\nframe: r_hand_grasp\nforce_max: 10\n"
      "torque_max: [1, -1, 1]\n",
      "torque_max", 5, {">= 0"});
  ExpectError(
      "type: grasp_limits\ncontact: right_hand\nframe: r_hand_grip\nforce_max: 10\n"
      "torque_max: [1, 1, 1]\n",
      "frame", 3, {"r_hand_grip"});
}

TEST(TrajectoryTypeSpecErrors, ComplementarityNeedsAFreeSchedule) {
  REQUIRE_MODEL();
  ExpectError(
      "type: complementarity\ncontact: right_hand\n"
      "surface: {type: plane, point: [0, 0, 0], normal: [0, 0, 1]}\n",
      "contact", 2, {"no force block at knot 0", "free schedule"});
  ExpectError(
      "type: complementarity\ncontact: left_foot\neps: 0\n"
      "surface: {type: plane, point: [0, 0, 0], normal: [0, 0, 1]}\n",
      "eps", 3, {"must be > 0"});
}

TEST(TrajectoryTypeSpecErrors, PeriodicJointMap) {
  REQUIRE_MODEL();
  ExpectError("type: periodic\nmirror:\n  joints: [[l_leg_kny, r_leg_knee, 1]]\n",
              "mirror.joints[0][1]", 3, {"unknown joint 'r_leg_knee'", "r_leg_kny"});
  ExpectError("type: periodic\nmirror:\n  joints: [[l_leg_kny, r_leg_kny, 2]]\n",
              "mirror.joints[0][2]", 3, {"1 or -1"});
  ExpectError(
      "type: periodic\nmirror:\n  joints: [[l_leg_kny, r_leg_kny, 1], "
      "[r_leg_kny, l_leg_aky, 1]]\n",
      "mirror.joints[1]", 3, {"'r_leg_kny' is mapped twice"});
  ExpectError("type: periodic\nmirror:\n  pairs: []\n", "mirror.pairs", 3, {"accepted: joints"});
  ExpectError("type: periodic\nknots: [1, 1]\n", "knots", 1, {"at least 2 postures"});
  ExpectError("type: periodic\nstride: [0.3, 0]\n", "stride", 2, {"3 numbers"});
}

TEST(TrajectoryTypeSpecErrors, PostureKnotsAreNotATrajectory) {
  REQUIRE_MODEL();
  Problem problem;
  const testing::TestPostures postures = testing::AddPostures(
      problem, Humanoid(), std::vector<Eigen::VectorXd>(3, Humanoid()->NeutralConfiguration()));
  ConstraintRegistry registry;
  RegisterBuiltinConstraints(registry);
  for (const std::string type :
       {"contact", "friction_cone", "grasp_limits", "complementarity", "periodic"}) {
    try {
      registry.Build(YAML::Load(registry.Get(type).example_yaml), testing::TestContext(Humanoid()),
                     postures, problem);
      ADD_FAILURE() << type << " built on posture knots";
    } catch (const SpecError& e) {
      EXPECT_NE(std::string(e.what()).find("needs a trajectory problem"), std::string::npos)
          << e.what();
    }
  }
}

}  // namespace
}  // namespace wbp
