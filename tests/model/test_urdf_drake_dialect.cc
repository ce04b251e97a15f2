// The Drake-dialect fixture (LittleDog-like) loads unmodified: default namespace, top-level
// <frame> elements, <capsule> collisions, <limit> without effort or velocity.
#include <gtest/gtest.h>

#include <limits>

#include "core/model/urdf_loader.h"

namespace wbp {
namespace {

const std::string kFixture = std::string(WBP_SOURCE_DIR) + "/tests/model/data/little_dog_like.urdf";
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(UrdfDrakeDialect, LoadsWithoutWarnings) {
  std::vector<std::string> warnings;
  const Model model = LoadUrdfModel(kFixture, {}, &warnings);
  EXPECT_TRUE(warnings.empty()) << ::testing::PrintToString(warnings);
  EXPECT_EQ(model.name, "little_dog_like");
  EXPECT_EQ(model.num_bodies(), 7);
  EXPECT_EQ(model.nq, 7 + 6);
  EXPECT_NEAR(model.total_mass, 1.8 + 2 * (0.05 + 0.1 + 0.05), 1e-12);
}

TEST(UrdfDrakeDialect, FramesElementsBecomeNamedFrames) {
  const Model model = LoadUrdfModel(kFixture);
  const Frame& foot = model.frames[model.GetFrame("front_left_foot_center")];
  EXPECT_EQ(foot.kind, Frame::Kind::kUrdfFrame);
  EXPECT_EQ(model.bodies[foot.body].name, "front_left_lower_leg");
  EXPECT_TRUE(foot.X_BF.translation().isApprox(Eigen::Vector3d(0, 0, -0.1)));
  EXPECT_TRUE(model.FindFrame("back_right_foot_center").has_value());
  // A frame on a merged link is re-expressed in the body that link was merged into.
  const Frame& imu = model.frames[model.GetFrame("imu_sensor")];
  EXPECT_EQ(imu.kind, Frame::Kind::kUrdfFrame);
  EXPECT_EQ(imu.body, 0);
  EXPECT_TRUE(imu.X_BF.translation().isApprox(Eigen::Vector3d(0.06, 0, 0.03), 1e-12));
  EXPECT_TRUE(imu.X_BF.linear().isApprox(
      Eigen::AngleAxisd(3.141592653589793, Eigen::Vector3d::UnitZ()).toRotationMatrix(), 1e-12));
  EXPECT_EQ(model.frames[model.GetFrame("imu")].kind, Frame::Kind::kMergedLink);
}

TEST(UrdfDrakeDialect, CapsulesStayCapsules) {
  const Model model = LoadUrdfModel(kFixture);
  const Body& lower = model.bodies[model.frames[model.GetFrame("front_left_lower_leg")].body];
  ASSERT_EQ(lower.collisions.size(), 2u);
  EXPECT_EQ(lower.collisions[0].type, CollisionGeometry::Type::kCapsule);
  EXPECT_EQ(lower.collisions[0].radius, 0.008);
  EXPECT_EQ(lower.collisions[0].length, 0.1);
  EXPECT_TRUE(lower.collisions[0].X_BG.translation().isApprox(Eigen::Vector3d(0, 0, -0.05)));
  EXPECT_EQ(lower.collisions[1].type, CollisionGeometry::Type::kSphere);  // index kept apart
  const Body& upper = model.bodies[model.frames[model.GetFrame("back_right_upper_leg")].body];
  ASSERT_EQ(upper.collisions.size(), 1u);
  EXPECT_EQ(upper.collisions[0].type, CollisionGeometry::Type::kCapsule);
  EXPECT_EQ(upper.collisions[0].radius, 0.01);
}

TEST(UrdfDrakeDialect, MissingEffortAndVelocityAreInfinite) {
  const Model model = LoadUrdfModel(kFixture);
  const Body& hip = model.bodies[*model.FindJoint("front_left_hip_roll")];
  EXPECT_EQ(hip.limits.lower, -0.6);
  EXPECT_EQ(hip.limits.upper, 0.6);
  EXPECT_EQ(hip.limits.effort, kInf);
  EXPECT_EQ(hip.limits.velocity, kInf);
  const Body& pitch = model.bodies[*model.FindJoint("front_left_hip_pitch")];
  EXPECT_EQ(pitch.limits.effort, 4.0);
  EXPECT_EQ(pitch.limits.velocity, kInf);
  const Body& back = model.bodies[*model.FindJoint("back_right_hip_pitch")];
  EXPECT_EQ(back.limits.effort, kInf);
  EXPECT_EQ(back.limits.velocity, 20.0);
}

TEST(UrdfDrakeDialect, DrakeCapsuleElementNameAlsoAccepted) {
  const std::string xml =
      "<robot xmlns=\"http://drake.mit.edu\" xmlns:drake=\"http://drake.mit.edu\" name=\"r\">"
      "<link name=\"a\"><collision><geometry><drake:capsule radius=\"0.1\" length=\"0.3\"/>"
      "</geometry></collision></link></robot>";
  const Model model = LoadUrdfModelFromString(xml, "inline.urdf", ".");
  ASSERT_EQ(model.bodies[0].collisions.size(), 1u);
  EXPECT_EQ(model.bodies[0].collisions[0].type, CollisionGeometry::Type::kCapsule);
  EXPECT_EQ(model.bodies[0].collisions[0].length, 0.3);
}

}  // namespace
}  // namespace wbp
