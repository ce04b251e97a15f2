// The real robot models in WBP_SHARED_DIR (unmodified example-robot-data URDFs): they load,
// package:// meshes resolve through a package path of symbolic links, masses match the
// Pinocchio reference to 1e-9 and the reference frames exist.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/model/urdf_loader.h"
#include "core/model/urdf_visuals.h"

namespace wbp {
namespace {

namespace fs = std::filesystem;
const fs::path kShared = WBP_SHARED_DIR;

class SharedModelsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::is_directory(kShared / "models")) {
      GTEST_SKIP() << "WBP_SHARED_DIR " << kShared << " has no models/; shared-model tests skipped";
    }
    // <tmp>/example-robot-data/robots/<name>_description -> shared/models/<folder>
    package_root_ = fs::temp_directory_path() / ("wbp_shared_pkg_" + std::to_string(::getpid()));
    fs::remove_all(package_root_);
    const fs::path robots = package_root_ / "example-robot-data" / "robots";
    fs::create_directories(robots);
    for (const auto& [description, folder] :
         {std::pair<std::string, std::string>{"solo_description", "solo12"},
          {"hyq_description", "hyq"},
          {"panda_description", "panda"}}) {
      fs::create_directory_symlink(fs::absolute(kShared / "models" / folder), robots / description);
    }
  }
  void TearDown() override {
    if (!package_root_.empty()) fs::remove_all(package_root_);
  }

  nlohmann::json Reference(const std::string& robot) {
    std::ifstream file(kShared / "reference" / (robot + "_kinematics.json"));
    return nlohmann::json::parse(file);
  }

  Model Load(const std::string& relative_path, bool floating_base,
             std::vector<std::string>& warnings, bool independent_mimic_joints = false) {
    UrdfLoadOptions options;
    options.floating_base = floating_base;
    options.independent_mimic_joints = independent_mimic_joints;
    options.package_path = {package_root_.string()};
    return LoadUrdfModel((kShared / "models" / relative_path).string(), options, &warnings);
  }

  void CheckAgainstReference(const Model& model, const std::string& robot) {
    const nlohmann::json reference = Reference(robot);
    EXPECT_NEAR(model.total_mass, reference["total_mass"].get<double>(), 1e-9);
    EXPECT_EQ(model.nq, reference["nq"].get<int>());
    EXPECT_EQ(model.nv, reference["nv"].get<int>());
    for (const auto& joint : reference["joint_names"]) {
      EXPECT_TRUE(model.FindJoint(joint.get<std::string>()).has_value()) << joint;
    }
    for (const auto& item : reference["configurations"][0]["frames"].items()) {
      EXPECT_TRUE(model.FindFrame(item.key()).has_value()) << item.key();
    }
    // Joint order: urdfdom's child order, which is Pinocchio's.
    int k = 0;
    for (const Body& body : model.bodies) {
      if (body.idx_q < 0 || body.joint_type == JointType::kFloating) continue;
      EXPECT_EQ(body.joint_name, reference["joint_names"][k++].get<std::string>());
    }
  }

  static void ExpectAllMeshesResolved(const Model& model) {
    int meshes = 0;
    for (const Body& body : model.bodies) {
      for (const CollisionGeometry& geometry : body.collisions) {
        if (geometry.type != CollisionGeometry::Type::kMesh) continue;
        ++meshes;
        EXPECT_TRUE(fs::is_regular_file(geometry.mesh_path)) << geometry.mesh_path;
      }
    }
    EXPECT_GT(meshes, 0);
  }

  // The visual model of a shared URDF: every visual mesh resolved, no warning.
  void ExpectVisualMeshesResolved(const Model& model, const std::string& relative_path) {
    std::vector<std::string> warnings;
    const VisualModel visuals = LoadUrdfVisualModel(
        model, (kShared / "models" / relative_path).string(), {package_root_.string()}, &warnings);
    EXPECT_TRUE(warnings.empty()) << ::testing::PrintToString(warnings);
    int meshes = 0;
    for (const VisualGeometry& visual : visuals.geometries) {
      EXPECT_GE(visual.body, 0);
      EXPECT_LT(visual.body, model.num_bodies());
      if (visual.shape.type != CollisionGeometry::Type::kMesh) continue;
      ++meshes;
      EXPECT_TRUE(fs::is_regular_file(visual.shape.mesh_path)) << visual.shape.mesh_path;
    }
    EXPECT_GT(meshes, 0);
  }

  fs::path package_root_;
};

TEST_F(SharedModelsTest, Solo12) {
  std::vector<std::string> warnings;
  const Model model = Load("solo12/robots/solo12.urdf", true, warnings);
  EXPECT_TRUE(warnings.empty()) << ::testing::PrintToString(warnings);
  CheckAgainstReference(model, "solo12");
  ExpectAllMeshesResolved(model);
  ExpectVisualMeshesResolved(model, "solo12/robots/solo12.urdf");
  EXPECT_EQ(model.bodies[0].name, "base_link");
  EXPECT_EQ(model.frames[model.GetFrame("FL_FOOT")].kind, Frame::Kind::kMergedLink);
}

TEST_F(SharedModelsTest, Solo12WithoutPackagePathWarnsPerMesh) {
  std::vector<std::string> warnings;
  const Model model =
      LoadUrdfModel((kShared / "models/solo12/robots/solo12.urdf").string(), {}, &warnings);
  ASSERT_FALSE(warnings.empty());
  EXPECT_NE(warnings[0].find("package://example-robot-data/robots/solo_description"),
            std::string::npos)
      << warnings[0];
  EXPECT_NE(warnings[0].find("link '"), std::string::npos) << warnings[0];
}

TEST_F(SharedModelsTest, HyqWarnsAboutPlaceholderBodies) {
  std::vector<std::string> warnings;
  const Model model = Load("hyq/robots/hyq_no_sensors.urdf", true, warnings);
  CheckAgainstReference(model, "hyq");
  ExpectAllMeshesResolved(model);
  ExpectVisualMeshesResolved(model, "hyq/robots/hyq_no_sensors.urdf");
  bool base_link_warned = false;
  for (const std::string& warning : warnings) {
    if (warning.find("link 'base_link'") != std::string::npos) base_link_warned = true;
  }
  EXPECT_TRUE(base_link_warned) << ::testing::PrintToString(warnings);
  // Kept as given: the 1e-6 kg body is still counted.
  EXPECT_EQ(model.bodies[0].name, "base_link");
}

TEST_F(SharedModelsTest, PandaFixedBase) {
  std::vector<std::string> warnings;
  // The reference (Pinocchio 4.1 with every joint independent) has both fingers as coordinates.
  const Model model = Load("panda/urdf/panda.urdf", false, warnings, true);
  EXPECT_FALSE(model.floating_base);
  EXPECT_EQ(model.bodies[0].name, "panda_link0");
  CheckAgainstReference(model, "panda");
  ExpectAllMeshesResolved(model);
  ExpectVisualMeshesResolved(model, "panda/urdf/panda.urdf");
  bool mimic_warned = false;
  for (const std::string& warning : warnings) {
    if (warning.find("mimic") != std::string::npos) mimic_warned = true;
  }
  EXPECT_TRUE(mimic_warned) << ::testing::PrintToString(warnings);
  const Body& finger = model.bodies[*model.FindJoint("panda_finger_joint1")];
  EXPECT_EQ(finger.joint_type, JointType::kPrismatic);
  EXPECT_EQ(finger.limits.upper, 0.04);
  // By default the second finger mimics the first and has no coordinate.
  warnings.clear();
  const Model mimic = Load("panda/urdf/panda.urdf", false, warnings);
  EXPECT_EQ(mimic.nq, model.nq - 1);
  ASSERT_TRUE(mimic.FindMimicJoint("panda_finger_joint2").has_value());
  const Body& finger2 = mimic.bodies[*mimic.FindMimicJoint("panda_finger_joint2")];
  EXPECT_EQ(mimic.bodies[finger2.mimic_source].joint_name, "panda_finger_joint1");
  EXPECT_EQ(finger2.mimic_multiplier, 1.0);
  EXPECT_EQ(finger2.mimic_offset, 0.0);
}

}  // namespace
}  // namespace wbp
