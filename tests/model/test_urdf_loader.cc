// Tests of LoadUrdfModel on the merged_links.urdf fixture: tree, merged inertia (hand
// computation), joints, limits, collisions and frames.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/model/urdf_loader.h"

namespace wbp {
namespace {

const std::string kData = std::string(WBP_SOURCE_DIR) + "/tests/model/data/";
constexpr double kPi = 3.14159265358979323846;

Model LoadMergedLinks(std::vector<std::string>* warnings, bool floating_base = true) {
  UrdfLoadOptions options;
  options.floating_base = floating_base;
  std::vector<std::string> ignored;
  return LoadUrdfModel(kData + "merged_links.urdf", options, warnings ? warnings : &ignored);
}

const Body& BodyNamed(const Model& model, const std::string& name) {
  for (const Body& body : model.bodies) {
    if (body.name == name) return body;
  }
  throw std::runtime_error("no body " + name);
}

TEST(UrdfLoader, TreeAndCoordinates) {
  std::vector<std::string> warnings;
  const Model model = LoadMergedLinks(&warnings);
  EXPECT_EQ(model.name, "merged_links");
  ASSERT_EQ(model.num_bodies(), 4);  // base, arm, hand, carriage (sensor and tool merged)
  EXPECT_TRUE(model.floating_base);
  EXPECT_EQ(model.nq, 7 + 3);
  EXPECT_EQ(model.nv, 6 + 3);
  EXPECT_EQ(model.bodies[0].name, "base");
  EXPECT_EQ(model.bodies[0].joint_type, JointType::kFloating);
  for (int i = 1; i < model.num_bodies(); ++i) {
    EXPECT_LT(model.bodies[i].parent, i) << model.bodies[i].name;
  }
  // urdfdom lists a link's children by joint name: "sensor_mount" (-> arm) before "slider".
  EXPECT_EQ(model.bodies[1].name, "arm");
  EXPECT_EQ(model.bodies[2].name, "hand");
  EXPECT_EQ(model.bodies[3].name, "carriage");
  EXPECT_EQ(model.q_names[7], "shoulder");
  EXPECT_EQ(model.v_names[6], "shoulder");
  EXPECT_TRUE(model.FindJoint("wrist").has_value());
  EXPECT_FALSE(model.FindJoint("sensor_mount").has_value());
}

TEST(UrdfLoader, MergedFixedJointInertiaMatchesHandComputation) {
  const Model model = LoadMergedLinks(nullptr);
  const BodyInertia& inertia = model.bodies[0].inertia;
  // base: 2 kg at (0.1, 0, 0), diag(0.1, 0.2, 0.3). sensor (rotated 90 deg about z, at
  // (0, 0.2, 0)): 1 kg at (0, 0.3, 0) in base, inertia diag(0.02, 0.01, 0.03) in base axes.
  // CoM = (0.2/3, 0.1, 0). Parallel axis with d_base = (1/30, -0.1, 0), d_sensor =
  // (-1/15, 0.2, 0): Ixx = 0.1 + 0.02 + 0.02 + 0.04 = 0.18, Iyy = 0.2 + 1/450 + 0.01 + 1/225,
  // Izz = 0.3 + 1/45 + 0.03 + 2/45, Ixy = 2/300 + 1/75 = 0.02.
  EXPECT_NEAR(inertia.mass, 3.0, 1e-12);
  EXPECT_NEAR(inertia.p_BBcm.x(), 0.2 / 3.0, 1e-12);
  EXPECT_NEAR(inertia.p_BBcm.y(), 0.1, 1e-12);
  EXPECT_NEAR(inertia.p_BBcm.z(), 0.0, 1e-12);
  Eigen::Matrix3d expected;
  expected << 0.18, 0.02, 0.0,                        //
      0.02, 0.2 + 1.0 / 450 + 0.01 + 1.0 / 225, 0.0,  //
      0.0, 0.0, 0.3 + 1.0 / 45 + 0.03 + 2.0 / 45;
  EXPECT_TRUE(inertia.I_Bcm.isApprox(expected, 1e-12)) << inertia.I_Bcm;
  // Total mass: 3 + arm 0.5 + tool 0 + hand 0.25 + carriage 0.3.
  EXPECT_NEAR(model.total_mass, 4.05, 1e-12);
}

TEST(UrdfLoader, JointFramesAxesAndLimits) {
  const Model model = LoadMergedLinks(nullptr);
  const Body& arm = BodyNamed(model, "arm");
  // Hangs from the merged "sensor": X_PB0 = X_base_sensor * X_sensor_joint.
  EXPECT_EQ(arm.parent, 0);
  EXPECT_EQ(arm.joint_name, "shoulder");
  EXPECT_EQ(arm.joint_type, JointType::kRevolute);
  EXPECT_TRUE(arm.X_PB0.translation().isApprox(Eigen::Vector3d(0, 0.3, 0), 1e-12));
  EXPECT_TRUE(arm.X_PB0.linear().isApprox(
      Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix(), 1e-12));
  EXPECT_TRUE(arm.axis_B.isApprox(Eigen::Vector3d::UnitZ(), 1e-15));  // "0 0 2" normalised
  EXPECT_EQ(arm.limits.lower, -1.5);
  EXPECT_EQ(arm.limits.upper, 2.5);
  EXPECT_EQ(arm.limits.effort, 30.0);
  EXPECT_EQ(arm.limits.velocity, 4.0);

  const Body& hand = BodyNamed(model, "hand");  // continuous, from the merged "tool"
  EXPECT_EQ(hand.parent, 1);
  EXPECT_EQ(hand.joint_type, JointType::kRevolute);
  EXPECT_TRUE(hand.X_PB0.translation().isApprox(Eigen::Vector3d(0, 0, 0.4), 1e-12));
  EXPECT_EQ(hand.limits.lower, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(hand.limits.upper, std::numeric_limits<double>::infinity());
  EXPECT_EQ(hand.limits.effort, 5.0);
  EXPECT_EQ(hand.limits.velocity, 10.0);

  const Body& carriage = BodyNamed(model, "carriage");
  EXPECT_EQ(carriage.joint_type, JointType::kPrismatic);
  EXPECT_TRUE(carriage.axis_B.isApprox(Eigen::Vector3d::UnitY(), 1e-15));
  EXPECT_EQ(carriage.limits.lower, -0.1);
  EXPECT_EQ(carriage.limits.upper, 0.2);
}

TEST(UrdfLoader, MergedLinksAreFrames) {
  const Model model = LoadMergedLinks(nullptr);
  for (int i = 0; i < model.num_bodies(); ++i) {
    EXPECT_EQ(model.frames[i].name, model.bodies[i].name);
    EXPECT_EQ(model.frames[i].kind, Frame::Kind::kBody);
  }
  const Frame& sensor = model.frames[model.GetFrame("sensor")];
  EXPECT_EQ(sensor.kind, Frame::Kind::kMergedLink);
  EXPECT_EQ(sensor.body, 0);
  EXPECT_TRUE(sensor.X_BF.translation().isApprox(Eigen::Vector3d(0, 0.2, 0), 1e-12));
  const Frame& tool = model.frames[model.GetFrame("tool")];
  EXPECT_EQ(tool.kind, Frame::Kind::kMergedLink);
  EXPECT_EQ(model.bodies[tool.body].name, "arm");
  EXPECT_TRUE(tool.X_BF.translation().isApprox(Eigen::Vector3d(0, 0, 0.2), 1e-12));
}

TEST(UrdfLoader, FramesFileBesideTheUrdfIsRead) {
  const Model model = LoadMergedLinks(nullptr);
  const Frame& tip = model.frames[model.GetFrame("tool_tip")];
  EXPECT_EQ(tip.kind, Frame::Kind::kUser);
  EXPECT_EQ(model.bodies[tip.body].name, "arm");
  EXPECT_TRUE(tip.X_BF.translation().isApprox(Eigen::Vector3d(0, 0, 0.25), 1e-12));
  const Frame& offset = model.frames[model.GetFrame("tool_tip_offset")];
  // tool_tip is pitched by 90 deg: its x axis is the arm's -z axis.
  EXPECT_TRUE(offset.X_BF.translation().isApprox(Eigen::Vector3d(0, 0, 0.24), 1e-12))
      << offset.X_BF.translation().transpose();

  UrdfLoadOptions no_frames;
  no_frames.load_frames_file = false;
  std::vector<std::string> warnings;
  const Model bare = LoadUrdfModel(kData + "merged_links.urdf", no_frames, &warnings);
  EXPECT_FALSE(bare.FindFrame("tool_tip").has_value());
  EXPECT_TRUE(bare.FindFrame("tool").has_value());
}

TEST(UrdfLoader, CollisionGeometryMovedIntoBodies) {
  std::vector<std::string> warnings;
  const Model model = LoadMergedLinks(&warnings);
  const Body& base = model.bodies[0];
  ASSERT_EQ(base.collisions.size(), 2u);  // own box + the merged sensor's sphere
  EXPECT_EQ(base.collisions[0].name, "base_box");
  EXPECT_EQ(base.collisions[0].type, CollisionGeometry::Type::kBox);
  EXPECT_TRUE(base.collisions[0].box_size.isApprox(Eigen::Vector3d(0.4, 0.2, 0.1)));
  EXPECT_TRUE(base.collisions[0].X_BG.translation().isApprox(Eigen::Vector3d(0, 0, 0.05)));
  EXPECT_EQ(base.collisions[1].name, "sensor_collision_0");
  EXPECT_EQ(base.collisions[1].type, CollisionGeometry::Type::kSphere);
  EXPECT_EQ(base.collisions[1].radius, 0.05);
  EXPECT_TRUE(base.collisions[1].X_BG.translation().isApprox(Eigen::Vector3d(0, 0.3, 0), 1e-12));

  const Body& arm = BodyNamed(model, "arm");
  ASSERT_EQ(arm.collisions.size(), 1u);
  EXPECT_EQ(arm.collisions[0].type, CollisionGeometry::Type::kCylinder);
  EXPECT_EQ(arm.collisions[0].radius, 0.02);
  EXPECT_EQ(arm.collisions[0].length, 0.2);

  const Body& hand = BodyNamed(model, "hand");
  ASSERT_EQ(hand.collisions.size(), 1u);
  EXPECT_EQ(hand.collisions[0].type, CollisionGeometry::Type::kMesh);
  EXPECT_EQ(hand.collisions[0].mesh_path, kData + "meshes/cube.obj");
  EXPECT_TRUE(hand.collisions[0].mesh_scale.isApprox(Eigen::Vector3d(2, 2, 2)));

  const Body& carriage = BodyNamed(model, "carriage");
  ASSERT_EQ(carriage.collisions.size(), 1u);
  EXPECT_EQ(carriage.collisions[0].mesh_path, "package://wbp_missing_package/meshes/cube.obj");
  int mesh_warnings = 0;
  for (const std::string& warning : warnings) {
    if (warning.find("carriage") != std::string::npos &&
        warning.find("package://wbp_missing_package/meshes/cube.obj") != std::string::npos) {
      ++mesh_warnings;
    }
  }
  EXPECT_EQ(mesh_warnings, 1) << ::testing::PrintToString(warnings);
  EXPECT_EQ(warnings.size(), 1u) << ::testing::PrintToString(warnings);
}

TEST(UrdfLoader, WarningsGoToStderrWithoutASink) {
  ::testing::internal::CaptureStderr();
  LoadUrdfModel(kData + "merged_links.urdf", {}, nullptr);
  const std::string printed = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(printed.rfind("wbp: warning: " + kData + "merged_links.urdf: link 'carriage'", 0), 0u)
      << printed;
  EXPECT_EQ(std::count(printed.begin(), printed.end(), '\n'), 1) << printed;
}

TEST(UrdfLoader, FixedBaseWeldsRootAndLeavesItsMassOut) {
  const Model model = LoadMergedLinks(nullptr, /*floating_base=*/false);
  EXPECT_FALSE(model.floating_base);
  EXPECT_EQ(model.bodies[0].joint_type, JointType::kFixed);
  EXPECT_EQ(model.nq, 3);
  EXPECT_EQ(model.nv, 3);
  EXPECT_NEAR(model.total_mass, 4.05 - 3.0, 1e-12);  // base + merged sensor welded to world
}

}  // namespace
}  // namespace wbp
